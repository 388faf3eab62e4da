# Robot files (JSON) and the presets from resources/robots, compiled in so that every
# program finds them without an install step.
set(RRR_PRESET_DIR ${PROJECT_SOURCE_DIR}/resources/robots)
set(RRR_PRESETS thesis prototype)
set(_preset_entries "")
foreach(preset IN LISTS RRR_PRESETS)
  file(READ ${RRR_PRESET_DIR}/${preset}.json _json)
  string(APPEND _preset_entries "    {\"${preset}\", R\"rrrjson(${_json})rrrjson\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RRR_PRESET_DIR}/${preset}.json)
endforeach()
configure_file(presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/presets.cpp @ONLY)

# The checked JSON field readers shared by the robot, session and camera setup files: a library
# of its own so that core/vision uses them without linking the rest of io.
add_library(rrr_json_fields STATIC json_fields.cpp)
add_library(rrr::json_fields ALIAS rrr_json_fields)
target_include_directories(rrr_json_fields PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(rrr_json_fields PUBLIC rrr::kinematics nlohmann_json::nlohmann_json)
set_target_properties(rrr_json_fields PROPERTIES POSITION_INDEPENDENT_CODE ON)
rrr_target_warnings(rrr_json_fields)

add_library(rrr_io STATIC robot_file.cpp path_file.cpp svg_file.cpp map_csv.cpp session_file.cpp text_file.cpp samples_file.cpp ${CMAKE_CURRENT_BINARY_DIR}/presets.cpp)
add_library(rrr::io ALIAS rrr_io)
target_include_directories(rrr_io PUBLIC ${PROJECT_SOURCE_DIR}/core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# SVG drawings are read with expat (Qt-free, packaged with Debian as libexpat1-dev).
find_package(EXPAT REQUIRED)
target_link_libraries(rrr_io PUBLIC rrr::kinematics rrr::analysis rrr::motion PRIVATE rrr::json_fields nlohmann_json::nlohmann_json EXPAT::EXPAT)
set_target_properties(rrr_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
rrr_target_warnings(rrr_io)
