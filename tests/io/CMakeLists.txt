# Robot, session and samples files (core/io): every tests/io/test_*.cpp joins one binary.
file(GLOB RRR_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_io ${RRR_IO_TESTS})
target_link_libraries(test_io PRIVATE rrr::io rrr::json_fields rrr::kinematics GTest::gtest_main)
rrr_target_warnings(test_io)
gtest_discover_tests(test_io DISCOVERY_TIMEOUT 60)
