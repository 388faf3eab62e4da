# The legacy VB6 search (the baseline of the kinematics benchmarks; also tested).
add_subdirectory(legacy)
add_subdirectory(kinematics)
add_subdirectory(drive)
add_subdirectory(widgets)
