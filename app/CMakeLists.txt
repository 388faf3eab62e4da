add_subdirectory(rrr)
add_subdirectory(studio)
