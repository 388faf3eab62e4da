# Camera measurement of the platform: OpenCV + Eigen, no Qt.
find_package(OpenCV 4.5 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco videoio)
add_library(rrr_vision STATIC
  camera_setup.cpp
  camera_file.cpp
  marker_geometry.cpp
  markers.cpp
  projection.cpp
  base_plane.cpp
  platform_pose.cpp
  measure.cpp
  synthetic.cpp
  sheet.cpp
  sheet_check.cpp
  camera_calibration.cpp
  frame_source.cpp
  view_check.cpp
  frame_quality.cpp
  joint_pose.cpp
  pose_average.cpp
  image.cpp
)
add_library(rrr::vision ALIAS rrr_vision)
target_include_directories(rrr_vision PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(rrr_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rrr_vision PUBLIC rrr::kinematics Eigen3::Eigen ${OpenCV_LIBS} PRIVATE rrr::json_fields nlohmann_json::nlohmann_json)
target_compile_features(rrr_vision PUBLIC cxx_std_20)
set_target_properties(rrr_vision PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
rrr_target_warnings(rrr_vision)
