cmake_minimum_required(VERSION 3.25)
project(RRRStudio VERSION 0.1.0 DESCRIPTION "Planar 3-RRR parallel robot studio" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RRR_BUILD_TESTS "Build the test suite" ON)
option(RRR_BUILD_BENCH "Build the benchmarks" ON)
option(RRR_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RRR_BUILD_FUZZERS "Build the libFuzzer harnesses in tests/fuzz (clang; implies RRR_SANITIZE)" OFF)
# The core alone: kinematics, analysis, motion and io, the `rrr` program (its kinematics, path
# and batch commands) and their tests, with neither Qt nor OpenCV installed.
option(RRR_CORE_ONLY "Build only the Qt-free and OpenCV-free core, rrr and their tests" OFF)
# The widget library's Qt Widgets and Eigen headers precompiled: about half the CPU time of its
# compiles (measured over its 30 files). ccache cannot cache a compile that uses one without
# further settings, so they are off by default when ccache launches the compiler (.ci/setup).
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(_rrr_pch_default OFF)
else()
  set(_rrr_pch_default ON)
endif()
option(RRR_PRECOMPILED_HEADERS "Precompile the widget library's Qt Widgets and Eigen headers" ${_rrr_pch_default})

if(RRR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RRR_BUILD_FUZZERS needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(RRR_SANITIZE ON)
  # Coverage feedback for libFuzzer from every library the harnesses call, not only from the
  # harnesses themselves; the runtime (main, the mutator) is linked into the fuzzers alone.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(RRR_SANITIZE)
  # Set before any target: every library, program and test is instrumented alike. An
  # undefined-behaviour report ends the program, so that a test or fuzzer fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
if(NOT RRR_CORE_ONLY)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Svg SerialPort Charts LinguistTools Test)
  qt_standard_project_setup()
  # Video export of a path's animation (VideoWriter, and VideoCapture to read it back).
  find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
endif()

# Warnings as errors on our own targets only.
function(rrr_target_warnings target)
  # -Wno-psabi: the solvers pass 32-byte vectors between their own inline functions; the note
  # is about calls across libraries built with and without AVX, which never happens here.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wno-psabi)
endfunction()

add_subdirectory(core/kinematics)
add_subdirectory(core/analysis)
add_subdirectory(core/motion)
add_subdirectory(core/io)
# The legacy VB6 search: baseline of the benchmarks, and tested like the rest.
add_subdirectory(bench/legacy)
if(RRR_CORE_ONLY)
  add_subdirectory(app/rrr)
else()
  add_subdirectory(core/drive)
  add_subdirectory(core/control)
  add_subdirectory(core/vision)
  add_subdirectory(document)
  add_subdirectory(render)
  add_subdirectory(services)
  add_subdirectory(widgets)
  add_subdirectory(app)
  include(cmake/install.cmake)
endif()

if(RRR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RRR_BUILD_BENCH AND NOT RRR_CORE_ONLY)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(RRR_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
