# The procedures above the drives, for the studio and `rrr` alike: the machine session (which
# backend), the controller (E-stop latch, commanded positions, jogs, moves, runs), the memory
# of commanded positions between runs, calibration plans and collections, and the machine log.
# QtCore only (no widgets, no serial port of its own: the drives hold the transports).
add_library(rrr_control STATIC
  machine_session.cpp
  machine_memory.cpp
  machine_controller.cpp
  calibration_collector.cpp
  calibration_plan.cpp
  machine_log.cpp
)
add_library(rrr::control ALIAS rrr_control)
target_include_directories(rrr_control PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rrr_control PUBLIC Qt6::Core rrr::drive)
target_compile_features(rrr_control PUBLIC cxx_std_20)
set_target_properties(rrr_control PROPERTIES AUTOMOC ON POSITION_INDEPENDENT_CODE ON)
rrr_target_warnings(rrr_control)
