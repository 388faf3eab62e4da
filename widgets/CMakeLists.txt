# The studio's widgets, by feature: the robot view (view/), the pose, geometry, poses and map
# panels (panels/), the machine panel and its dialogs (machine/), the Path dock and its plots
# (path/), the Camera dock and its dialogs (camera/), the export dialogs (export/). Layout
# and wiring over the document, the renderer, the services and the controller.
set(_widget_folders view panels machine path camera export)
add_library(rrr_widgets STATIC
  view/robot_view.cpp
  view/base_joint_drag.cpp
  view/view_hint.cpp
  view/undo_shortcut_router.cpp
  panels/panel_util.cpp
  panels/inverse_panel.cpp
  panels/direct_panel.cpp
  panels/geometry_panel.cpp
  panels/geometry_field.cpp
  panels/named_poses_panel.cpp
  panels/map_panel.cpp
  panels/help_window.cpp
  machine/emergency_stop.cpp
  machine/machine_panel.cpp
  machine/machine_console.cpp
  machine/machine_motor_dialog.cpp
  machine/machine_parport_dialog.cpp
  path/path_panel.cpp
  path/path_timeline.cpp
  path/path_plots.cpp
  path/path_run_panel.cpp
  camera/camera_panel.cpp
  camera/camera_image.cpp
  camera/camera_calibration_dialog.cpp
  camera/charuco_board_fields.cpp
  camera/marker_sheet_dialog.cpp
  camera/robot_calibration_dialog.cpp
  export/export_dialog.cpp
  export/video_export_dialog.cpp
  export/video_export_job.cpp
)
add_library(rrr::widgets ALIAS rrr_widgets)
list(TRANSFORM _widget_folders PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE _widget_dirs)
target_include_directories(rrr_widgets PUBLIC ${_widget_dirs} ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rrr_widgets PUBLIC rrr::render rrr::services rrr::document rrr::history rrr::kinematics rrr::io
  rrr::drive rrr::control rrr::vision Qt6::Widgets Qt6::Svg Qt6::Charts)
target_compile_features(rrr_widgets PUBLIC cxx_std_20)
set_target_properties(rrr_widgets PROPERTIES AUTOMOC ON)
rrr_target_warnings(rrr_widgets)
if(RRR_PRECOMPILED_HEADERS)
  # The headers most of its files include (RRR_PRECOMPILED_HEADERS in the top CMakeLists).
  target_precompile_headers(rrr_widgets PRIVATE
    <QCheckBox> <QComboBox> <QDialog> <QDialogButtonBox> <QDoubleSpinBox> <QFileDialog> <QFormLayout>
    <QGridLayout> <QGroupBox> <QHBoxLayout> <QLabel> <QLineEdit> <QPushButton> <QSpinBox> <QVBoxLayout>
    <QWidget> <Eigen/Dense>)
endif()

# Toolbar and window icons, :/icons/<name>.svg.
set(_icons rrr-studio open export home fit ghosts trace workspace)
list(TRANSFORM _icons PREPEND ${PROJECT_SOURCE_DIR}/resources/icons/)
list(TRANSFORM _icons APPEND .svg)
qt_add_resources(rrr_widgets icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/resources/icons FILES ${_icons})
# The user manual, :/manual/manual_<lang>.html.
qt_add_resources(rrr_widgets manual PREFIX /manual BASE ${PROJECT_SOURCE_DIR}/resources/manual
  FILES ${PROJECT_SOURCE_DIR}/resources/manual/manual_en.html ${PROJECT_SOURCE_DIR}/resources/manual/manual_es.html)

# English and Spanish (the thesis's language); compiled into the library's resources as
# :/i18n/rrr_studio_<lang>.qm, so the program and the tests both have them.
# The drive module's messages (states, GRBL alarms and errors) show in the machine panel,
# so they are translated here too, and so are the robot file problems (RRR_TRANSLATE_NOOP).
file(GLOB _tr_sources ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/*.h
     ${PROJECT_SOURCE_DIR}/document/*.cpp ${PROJECT_SOURCE_DIR}/document/*.h
     ${PROJECT_SOURCE_DIR}/render/*.cpp ${PROJECT_SOURCE_DIR}/render/*.h
     ${PROJECT_SOURCE_DIR}/services/*.cpp ${PROJECT_SOURCE_DIR}/services/*.h
     ${PROJECT_SOURCE_DIR}/app/studio/*.cpp ${PROJECT_SOURCE_DIR}/app/studio/*.h
     ${PROJECT_SOURCE_DIR}/core/drive/*.cpp ${PROJECT_SOURCE_DIR}/core/drive/*.h
     ${PROJECT_SOURCE_DIR}/core/control/*.cpp ${PROJECT_SOURCE_DIR}/core/control/*.h
     ${PROJECT_SOURCE_DIR}/core/kinematics/robot.cpp ${PROJECT_SOURCE_DIR}/core/io/json_fields.cpp ${PROJECT_SOURCE_DIR}/core/io/robot_file.cpp
     ${PROJECT_SOURCE_DIR}/core/io/session_file.cpp ${PROJECT_SOURCE_DIR}/core/io/text_file.cpp)
qt_add_translations(rrr_widgets
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/rrr_studio_en.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/rrr_studio_es.ts
  SOURCES ${_tr_sources}
  LUPDATE_OPTIONS -no-obsolete -locations none -tr-function-alias QT_TRANSLATE_NOOP+=RRR_TRANSLATE_NOOP)
