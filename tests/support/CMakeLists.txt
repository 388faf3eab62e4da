# Fixtures shared by the drive, control and widget tests: the GRBL emulator on a pty and the
# recording parallel-port output (rrr_drive_testkit), and a GoogleTest main with a Qt event
# loop (rrr_qt_gtest_main). The header-only helpers here (controller bench, skipped time,
# status polls) are on the testkit's include path.
add_library(rrr_drive_testkit STATIC grbl_emulator.cpp recording_output.cpp)
target_include_directories(rrr_drive_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr_drive_testkit PUBLIC rrr::drive PRIVATE util)
rrr_target_warnings(rrr_drive_testkit)

add_library(rrr_qt_gtest_main STATIC qt_gtest_main.cpp)
target_link_libraries(rrr_qt_gtest_main PUBLIC Qt6::Core GTest::gtest)
rrr_target_warnings(rrr_qt_gtest_main)
