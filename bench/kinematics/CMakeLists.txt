# Position solvers against the VB6 search (bench/legacy), on the thesis robot.
add_executable(bench_kinematics bench_kinematics.cpp bench_maps.cpp)
target_include_directories(bench_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(bench_kinematics PRIVATE rrr::kinematics rrr::analysis rrr_legacy benchmark::benchmark)
rrr_target_warnings(bench_kinematics)
