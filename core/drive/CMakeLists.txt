# Motor drives: GRBL over serial, PC parallel port (Linux ppdev), simulation.
# The only place under core/ where Qt is allowed (QtCore + QtSerialPort, no widgets).
find_package(Threads REQUIRED)
add_library(rrr_drive STATIC
  clock.cpp
  clock_timer.cpp
  motor_settings.cpp
  profile.cpp
  run_clock.cpp
  crank_run.cpp
  machine.cpp
  simulated_machine.cpp
  grbl_protocol.cpp
  grbl_link.cpp
  grbl_machine.cpp
  grbl_handshake.cpp
  grbl_answers.cpp
  grbl_supervision.cpp
  grbl_run_stream.cpp
  grbl_estop.cpp
  parport.cpp
  step_generator.cpp
  parport_machine.cpp
  parport_settings.cpp
  grbl_settings.cpp
  path_limits.cpp
)
add_library(rrr::drive ALIAS rrr_drive)
target_include_directories(rrr_drive PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rrr_drive PUBLIC Qt6::Core Qt6::SerialPort rrr::kinematics rrr::motion PRIVATE Threads::Threads)
target_compile_features(rrr_drive PUBLIC cxx_std_20)
set_target_properties(rrr_drive PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
rrr_target_warnings(rrr_drive)
