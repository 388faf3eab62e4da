# Every tests/kinematics/test_*.cpp joins one GoogleTest binary.
file(GLOB RRR_KINEMATICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_kinematics ${RRR_KINEMATICS_TESTS})
target_include_directories(test_kinematics PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(test_kinematics PRIVATE rrr::kinematics rrr::io rrr_legacy GTest::gtest_main)
rrr_target_warnings(test_kinematics)
gtest_discover_tests(test_kinematics DISCOVERY_TIMEOUT 60)

# The command-line tool, checked from outside.
add_test(NAME rrr_cli COMMAND ${CMAKE_COMMAND} -DRRR=$<TARGET_FILE:rrr> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
