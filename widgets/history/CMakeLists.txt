# Undo and redo of the document: QUndoStack and its commands over the document models. Qt 6
# keeps QUndoStack in QtGui (only QUndoView is a widget), so this library needs QtGui and not
# QtWidgets, and is tested without a display.
add_library(rrr_history STATIC document_history.cpp)
add_library(rrr::history ALIAS rrr_history)
target_include_directories(rrr_history PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rrr_history PUBLIC rrr::document Qt6::Gui)
target_compile_features(rrr_history PUBLIC cxx_std_20)
set_target_properties(rrr_history PROPERTIES AUTOMOC ON)
rrr_target_warnings(rrr_history)
