# rrr-studio: thin main + main window over the widgets library.
qt_add_executable(rrr-studio
  main.cpp
  main_window.cpp
  studio_args.cpp
)
target_include_directories(rrr-studio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr-studio PRIVATE rrr::widgets rrr::io Qt6::Widgets)
set_target_properties(rrr-studio PROPERTIES AUTOMOC ON WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)
set(_icons rrr-studio open export home fit ghosts trace workspace)
list(TRANSFORM _icons PREPEND ${PROJECT_SOURCE_DIR}/resources/icons/)
list(TRANSFORM _icons APPEND .svg)
qt_add_resources(rrr-studio icons PREFIX /icons BASE ${PROJECT_SOURCE_DIR}/resources/icons FILES ${_icons})
rrr_target_warnings(rrr-studio)
