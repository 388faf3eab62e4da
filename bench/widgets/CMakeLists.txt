# Frame cost of the live view: solve + paint at 1920×1080, offscreen; video export at 1280×720.
add_executable(bench_widgets bench_widgets.cpp)
target_link_libraries(bench_widgets PRIVATE rrr::widgets benchmark::benchmark)
rrr_target_warnings(bench_widgets)

# A waypoint move in a drag: the path model's rebuild, timing, sampling and check.
add_executable(bench_path_edit bench_path_edit.cpp)
target_link_libraries(bench_path_edit PRIVATE rrr::document benchmark::benchmark)
rrr_target_warnings(bench_path_edit)
