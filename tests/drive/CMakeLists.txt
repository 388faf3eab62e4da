# Drive module tests: GRBL against a pty emulator, parallel port against a recording port.
add_library(rrr_drive_testkit STATIC grbl_emulator.cpp recording_output.cpp)
target_include_directories(rrr_drive_testkit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr_drive_testkit PUBLIC rrr::drive PRIVATE util)
rrr_target_warnings(rrr_drive_testkit)

add_executable(test_drive test_main.cpp test_motion.cpp test_grbl.cpp test_parport.cpp)
target_link_libraries(test_drive PRIVATE rrr_drive_testkit rrr::drive Qt6::Test GTest::gtest)
rrr_target_warnings(test_drive)
gtest_discover_tests(test_drive DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)

# The jog panel offscreen (needs the widgets library, which holds the panel).
if(TARGET rrr_widgets)
  add_executable(test_jog_panel test_jog_panel.cpp)
  target_link_libraries(test_jog_panel PRIVATE rrr_drive_testkit rrr::widgets Qt6::Test)
  set_target_properties(test_jog_panel PROPERTIES AUTOMOC ON)
  rrr_target_warnings(test_jog_panel)
  add_test(NAME jog_panel COMMAND test_jog_panel)
  set_tests_properties(jog_panel PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endif()
