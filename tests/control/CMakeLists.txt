# Control tests: the controller, the memory of commanded positions, calibration collections
# (on the simulated machine and on the GRBL emulator) and the machine log.
add_executable(test_control test_controller.cpp test_run_plan.cpp test_collector.cpp test_machine_log.cpp)
target_link_libraries(test_control PRIVATE rrr_qt_gtest_main rrr_drive_testkit rrr::control rrr::drive rrr::io Qt6::Test GTest::gtest)
rrr_target_warnings(test_control)
# A collection against a misbehaving controller runs in real time on the emulator: it gets
# the machine to itself, as the drive tests' real-time runs do.
set(_rrr_real_time "*/CollectorHostile.*")
gtest_discover_tests(test_control DISCOVERY_TIMEOUT 60 TEST_FILTER "-${_rrr_real_time}"
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
gtest_discover_tests(test_control DISCOVERY_TIMEOUT 60 TEST_FILTER "${_rrr_real_time}"
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120 RUN_SERIAL TRUE)
