# Camera measurement on synthetic frames, setup files, camera and robot calibration.
file(GLOB RRR_VISION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_vision ${RRR_VISION_TESTS})
target_link_libraries(test_vision PRIVATE rrr::vision rrr::io GTest::gtest_main)
set_target_properties(test_vision PROPERTIES AUTOMOC OFF)
rrr_target_warnings(test_vision)
gtest_discover_tests(test_vision DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
