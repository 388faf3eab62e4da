# Maps over the task plane on top of the kinematics: pure C++ + Eigen (no Qt, no I/O).
add_library(rrr_analysis STATIC
  map_grid.cpp
  parallel.cpp
  orientation_workspace.cpp
  maps.cpp
  contour.cpp
  colour_map.cpp
)
add_library(rrr::analysis ALIAS rrr_analysis)
target_include_directories(rrr_analysis PUBLIC ${PROJECT_SOURCE_DIR}/core)
find_package(Threads REQUIRED)
target_link_libraries(rrr_analysis PUBLIC rrr::kinematics Threads::Threads)
target_compile_features(rrr_analysis PUBLIC cxx_std_20)
set_target_properties(rrr_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(rrr_analysis PRIVATE -fno-math-errno)
rrr_target_warnings(rrr_analysis)
