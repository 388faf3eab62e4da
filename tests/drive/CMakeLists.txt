# Drive module tests: GRBL against a pty emulator, parallel port against a recording port
# (the emulator and the port are in tests/support). Runs go through the controller, as the
# studio's and `rrr`'s do.
add_executable(test_drive test_motion.cpp test_clock_timer.cpp test_grbl.cpp test_parport.cpp test_grbl_link.cpp test_run.cpp
               test_pen_runs.cpp test_clean_runs.cpp test_simulated.cpp)
target_link_libraries(test_drive PRIVATE rrr_qt_gtest_main rrr_drive_testkit rrr::drive rrr::control rrr::io Qt6::Test GTest::gtest)
rrr_target_warnings(test_drive)
# Runs in real time (trajectories streamed to the emulator, step pulses timed, pen dwells)
# measure deadlines and an emulator planner that must never run dry: they get the machine to
# themselves, as a real run would, and the rest run in parallel.
set(_rrr_real_time "GrblRun.*:ParportRun.*:PenRun.*:*/PenRunApproach.*:StepGenerator.*")
gtest_discover_tests(test_drive DISCOVERY_TIMEOUT 60 TEST_FILTER "-${_rrr_real_time}"
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
gtest_discover_tests(test_drive DISCOVERY_TIMEOUT 60 TEST_FILTER "${_rrr_real_time}"
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120 RUN_SERIAL TRUE)

# The emulator's misbehaving modes at the raw pty level (no driver involved).
add_executable(test_emulator test_emulator.cpp)
target_link_libraries(test_emulator PRIVATE rrr_drive_testkit GTest::gtest GTest::gtest_main)
rrr_target_warnings(test_emulator)
gtest_discover_tests(test_emulator DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

# `rrr machine` / `rrr jog` in process against the emulator (the CLI's own sources).
set(_rrr_cli ${PROJECT_SOURCE_DIR}/app/rrr)
if(EXISTS ${_rrr_cli}/args.cpp AND EXISTS ${_rrr_cli}/machine_commands.cpp)
  add_executable(test_cli_machine test_cli_machine.cpp ${_rrr_cli}/args.cpp ${_rrr_cli}/machine_link.cpp
                 ${_rrr_cli}/machine_commands.cpp ${_rrr_cli}/path_timing.cpp ${_rrr_cli}/run_commands.cpp)
  target_include_directories(test_cli_machine PRIVATE ${_rrr_cli})
  target_link_libraries(test_cli_machine PRIVATE rrr_drive_testkit rrr::drive rrr::control rrr::io rrr::motion rrr::kinematics
                        nlohmann_json::nlohmann_json GTest::gtest)
  rrr_target_warnings(test_cli_machine)
  gtest_discover_tests(test_cli_machine DISCOVERY_TIMEOUT 60 TEST_FILTER "-CliRun.*" PROPERTIES TIMEOUT 120)
  gtest_discover_tests(test_cli_machine DISCOVERY_TIMEOUT 60 TEST_FILTER "CliRun.*"
    PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# The simulated machine's state and the machine log across `rrr` processes.
if(TARGET rrr)
  add_test(NAME rrr_machine_cli COMMAND ${CMAKE_COMMAND} -DRRR=$<TARGET_FILE:rrr> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/machine_cli
                                       -P ${CMAKE_CURRENT_SOURCE_DIR}/machine_cli_test.cmake)
  set_tests_properties(rrr_machine_cli PROPERTIES TIMEOUT 300)
endif()
