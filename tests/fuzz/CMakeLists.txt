# libFuzzer harnesses (RRR_BUILD_FUZZERS=ON, clang). Every library they call is built with
# -fsanitize=fuzzer-no-link,address,undefined by the top-level option; the harnesses add the
# libFuzzer runtime. Each fuzzer has its seed corpus in corpus/<name>/; `tests/fuzz/run
# BUILD_DIR SECONDS` runs every fuzzer listed in BUILD_DIR/tests/fuzz/fuzzers.txt on a copy.
#
# To add one (e.g. for the session reader): write fuzz_NAME.cpp
# beside these, add `rrr_add_fuzzer(fuzz_NAME LIBRARIES)` below and a few seed inputs in
# corpus/fuzz_NAME/. CI picks it up from fuzzers.txt.

add_custom_target(fuzzers)
set(_fuzzer_list "")

function(rrr_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES AUTOMOC OFF)
  rrr_target_warnings(${name})
  add_dependencies(fuzzers ${name})
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(NOT IS_DIRECTORY ${_corpus})
    message(FATAL_ERROR "${name}: no seed corpus in ${_corpus}")
  endif()
  set(_fuzzer_list "${_fuzzer_list}${name} $<TARGET_FILE:${name}> ${_corpus}\n" PARENT_SCOPE)
  # The seeds (and the crash inputs kept among them) replay as a test, without fuzzing; with
  # -runs=0 libFuzzer writes nothing into the corpus.
  if(RRR_BUILD_TESTS)
    add_test(NAME fuzz.${name} COMMAND ${name} -runs=0 ${_corpus})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endfunction()

rrr_add_fuzzer(fuzz_robot_file rrr::io)
rrr_add_fuzzer(fuzz_solvers rrr::kinematics)
rrr_add_fuzzer(fuzz_grbl_lines rrr::drive)
rrr_add_fuzzer(fuzz_machine_memory rrr::control)
rrr_add_fuzzer(fuzz_paths rrr::io rrr::motion)
rrr_add_fuzzer(fuzz_session_file rrr::io)
rrr_add_fuzzer(fuzz_camera_setup rrr::vision)
rrr_add_fuzzer(fuzz_svg rrr::io rrr::motion)

file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fuzzers.txt CONTENT "${_fuzzer_list}")
