# rrr-studio: thin main + main window over the widgets library.
qt_add_executable(rrr-studio
  main.cpp
  main_window.cpp
  main_window_documents.cpp
  recent_files.cpp
  session_settings.cpp
  studio_args.cpp
)
target_include_directories(rrr-studio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr-studio PRIVATE rrr::widgets rrr::io Qt6::Widgets)
set_target_properties(rrr-studio PROPERTIES AUTOMOC ON WIN32_EXECUTABLE ON MACOSX_BUNDLE ON)
target_compile_definitions(rrr-studio PRIVATE RRR_VERSION="${PROJECT_VERSION}")
rrr_target_warnings(rrr-studio)
