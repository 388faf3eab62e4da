# Widget tests: QtTest with real widgets and QTest mouse/keyboard events, offscreen.
function(rrr_widget_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE rrr::studio_window rrr::widgets rrr::io Qt6::Svg Qt6::Test)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  rrr_target_warnings(${name})
  add_test(NAME widgets.${name} COMMAND ${name})
  # A home of its own: the tests keep their settings in QStandardPaths' test mode (~/.qttest),
  # which tests running at the same time would otherwise share and overwrite.
  set_tests_properties(widgets.${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;HOME=${CMAKE_CURRENT_BINARY_DIR}/home/${name}" TIMEOUT 120 LABELS widgets)
endfunction()

rrr_widget_test(test_panels)
rrr_widget_test(test_path_dock)
rrr_widget_test(test_drawing_placement)
rrr_widget_test(test_robot_view)
rrr_widget_test(test_export)
rrr_widget_test(test_ink)
rrr_widget_test(test_tool_pen)
# The video export, read back with OpenCV's VideoCapture.
rrr_widget_test(test_video_export)
target_include_directories(test_video_export SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_video_export PRIVATE opencv_core opencv_videoio)
rrr_widget_test(test_workspace_overlay)
rrr_widget_test(test_map_panel)
# The headless command line runs the real program.
rrr_widget_test(test_studio_cli)
target_compile_definitions(test_studio_cli PRIVATE RRR_STUDIO_EXE="$<TARGET_FILE:rrr-studio>" RRR_VERSION="${PROJECT_VERSION}")
target_include_directories(test_studio_cli SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_studio_cli PRIVATE opencv_core opencv_videoio)
add_dependencies(test_studio_cli rrr-studio)
# rrr-studio --screenshot with the camera layer measured in a rendered frame, run as a program.
rrr_widget_test(test_studio_camera)
target_compile_definitions(test_studio_camera PRIVATE RRR_STUDIO_EXE="$<TARGET_FILE:rrr-studio>")
target_include_directories(test_studio_camera PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)
add_dependencies(test_studio_camera rrr-studio)
# The ink in the headless video and screenshot of a path, read back.
rrr_widget_test(test_headless_ink)
target_compile_definitions(test_headless_ink PRIVATE RRR_STUDIO_EXE="$<TARGET_FILE:rrr-studio>")
target_include_directories(test_headless_ink SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_headless_ink PRIVATE opencv_core opencv_videoio)
add_dependencies(test_headless_ink rrr-studio)
# It starts rrr-studio some forty times (screenshots, videos, refusals), each a Qt start-up;
# under the sanitizers that is several minutes.
set_tests_properties(widgets.test_studio_cli PROPERTIES TIMEOUT 600)
# The window tests link the program's own window library (rrr::studio_window).
rrr_widget_test(test_main_window)
# The window's fit in every language, its place on screen, its title.
rrr_widget_test(test_window_fit)
# On a desktop-sized screen (the offscreen default is 800×800, smaller than the window).
set_tests_properties(widgets.test_window_fit PROPERTIES ENVIRONMENT
  "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/offscreen_1920x1080.json;HOME=${CMAKE_CURRENT_BINARY_DIR}/home/test_window_fit")
# The designer: geometry, base joint drags, named poses, sessions, undo, help, in the window.
rrr_widget_test(test_designer)
target_compile_definitions(test_designer PRIVATE RRR_VERSION="${PROJECT_VERSION}")
# Edits a user can trust: geometry fields, undo keys, unsaved work, stale paths, in the window.
rrr_widget_test(test_edits)

# rrr-studio FILE.rrr, run as a program.
rrr_widget_test(test_studio_session_cli)
target_compile_definitions(test_studio_session_cli PRIVATE RRR_STUDIO_EXE="$<TARGET_FILE:rrr-studio>")
add_dependencies(test_studio_session_cli rrr-studio)

# The Camera dock in the window, on videos of rendered frames (tests/vision/scene_video.h).
rrr_widget_test(test_camera_dock)
target_include_directories(test_camera_dock PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)

# The camera feed's Stop against reads that block (a named pipe nobody writes to).
rrr_widget_test(test_camera_stop)
target_include_directories(test_camera_stop PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)

# The Camera dock's calibration and marker sheet dialogs, on ChArUco pictures rendered by the
# test (tests/vision/charuco_images.h).
rrr_widget_test(test_camera_tools)
target_include_directories(test_camera_tools PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)
target_link_libraries(test_camera_tools PRIVATE nlohmann_json::nlohmann_json)
set_tests_properties(widgets.test_camera_tools PROPERTIES TIMEOUT 300)

# Robot calibration: the dialog on the simulated machine with a synthetic camera, and the
# Camera dock's feed as the collector's camera on videos of rendered frames.
rrr_widget_test(test_robot_calibration)
target_include_directories(test_robot_calibration PRIVATE ${PROJECT_SOURCE_DIR}/tests/vision)
set_tests_properties(widgets.test_robot_calibration PROPERTIES TIMEOUT 600)

# The studio's E-stop from every state of the window: panels in view or not, floating docks,
# modal dialogs, the collection dialog, menus and editors, on the simulated machine.
rrr_widget_test(test_estop_everywhere)
# The same situations with real key presses: Xvfb, the xcb platform and xdotool.
add_test(NAME widgets.estop_under_xvfb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/estop_under_xvfb.sh $<TARGET_FILE:test_estop_everywhere>)
set_tests_properties(widgets.estop_under_xvfb PROPERTIES TIMEOUT 300 LABELS widgets)
# What follows the language: the history's steps, the safety chapter's labels.
rrr_widget_test(test_language_switch)

# The machine panel offscreen over a MachineController, on the simulated machine and the GRBL
# emulator (rrr_drive_testkit, tests/support).
if(TARGET rrr_widgets)
  add_executable(test_machine_panel test_machine_panel.cpp)
  target_link_libraries(test_machine_panel PRIVATE rrr_drive_testkit rrr::widgets Qt6::Test)
  set_target_properties(test_machine_panel PROPERTIES AUTOMOC ON)
  rrr_target_warnings(test_machine_panel)
  add_test(NAME machine_panel COMMAND test_machine_panel)
  set_tests_properties(machine_panel PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 180)
  # The panel's Console tab over the machine log, and Start afresh.
  add_executable(test_machine_console test_machine_console.cpp)
  target_link_libraries(test_machine_console PRIVATE rrr::widgets rrr::control Qt6::Test)
  set_target_properties(test_machine_console PROPERTIES AUTOMOC ON)
  rrr_target_warnings(test_machine_console)
  add_test(NAME machine_console COMMAND test_machine_console)
  set_tests_properties(machine_console PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
  # Run on machine from the Path dock, on the simulated machine and the emulator.
  add_executable(test_path_run_panel test_path_run_panel.cpp)
  target_link_libraries(test_path_run_panel PRIVATE rrr_drive_testkit rrr::widgets Qt6::Test)
  set_target_properties(test_path_run_panel PROPERTIES AUTOMOC ON)
  rrr_target_warnings(test_path_run_panel)
  add_test(NAME path_run_panel COMMAND test_path_run_panel)
  set_tests_properties(path_run_panel PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 180)
endif()
