# The studio's services on QtCore alone: the camera feed (frames grabbed and measured on a
# worker thread), Set zero from the camera, the camera calibration job, the camera as the
# robot calibration's PoseCamera and the robot calibrator, the camera layer of one picture, and
# a path run that halts at the program's pauses (M0/M1) until resumed, and the ink such a run
# draws where the machine reports it went.
add_library(rrr_services STATIC
  camera_worker.cpp
  camera_run.cpp
  camera_feed.cpp
  camera_zero.cpp
  camera_snapshot.cpp
  camera_calibration_job.cpp
  feed_pose_camera.cpp
  robot_calibrator.cpp
  paused_run.cpp
  run_ink.cpp
)
add_library(rrr::services ALIAS rrr_services)
target_include_directories(rrr_services PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr_services PUBLIC rrr::document rrr::vision rrr::drive rrr::control rrr::io rrr::motion Qt6::Core)
target_compile_features(rrr_services PUBLIC cxx_std_20)
set_target_properties(rrr_services PROPERTIES AUTOMOC ON)
rrr_target_warnings(rrr_services)
