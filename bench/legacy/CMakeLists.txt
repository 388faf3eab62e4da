# The thesis's VB6 brute-force search, ported as the baseline of the benchmarks.
add_library(rrr_legacy STATIC legacy_vb6.cpp)
target_include_directories(rrr_legacy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(rrr_legacy PUBLIC cxx_std_20)
rrr_target_warnings(rrr_legacy)
