# Sanitizer and fuzzing builds (each in its own build tree; see packaging/sanitize.sh and packaging/fuzz.sh).
#   SPECTRAMAP_SANITIZE=address,undefined  instruments every target; UBSan findings abort (no recovery), so a
#                                          test that triggers one fails instead of printing and passing.
#   SPECTRAMAP_FUZZ=ON                     clang only: builds the libFuzzer targets of tests/fuzz; implies
#                                          address,undefined and adds coverage to every target, so the code
#                                          a fuzz target reaches in spectramap_core guides the fuzzer.
set(SPECTRAMAP_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(SPECTRAMAP_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

if(SPECTRAMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPECTRAMAP_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "(Debian: apt-get install clang libclang-rt-14-dev)")
  endif()
  if(SPECTRAMAP_SANITIZE STREQUAL "")
    set(SPECTRAMAP_SANITIZE "address,undefined" CACHE STRING "" FORCE)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(NOT SPECTRAMAP_SANITIZE STREQUAL "")
  message(STATUS "Sanitizers: ${SPECTRAMAP_SANITIZE}")
  add_compile_options(-fsanitize=${SPECTRAMAP_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=${SPECTRAMAP_SANITIZE} -fno-sanitize-recover=all)
  add_compile_definitions(SPECTRAMAP_SANITIZED=1)
endif()
