# bench_drive: step generator jitter at 5 kHz (three motors, 10 s) and GRBL jog latency
# (key press → bytes on the pty), printed as counters.
add_executable(bench_drive bench_drive.cpp ${PROJECT_SOURCE_DIR}/tests/support/grbl_emulator.cpp)
target_include_directories(bench_drive PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bench_drive PRIVATE rrr::drive benchmark::benchmark util)
rrr_target_warnings(bench_drive)
