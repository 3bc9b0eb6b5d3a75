# libFuzzer targets, one per parser of user files (SPECTRAMAP_FUZZ=ON, clang). Seeds: corpus/<target>/.
# packaging/fuzz.sh builds them and runs each for a bounded time.
set(SPECTRAMAP_FUZZ_TARGETS envi_header envi_speclib library_json usgs_record ecostress csv_library
    flight_json plugin_metadata ulog dataflash csv_flight_log)
foreach(name ${SPECTRAMAP_FUZZ_TARGETS})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE spectramap_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
add_custom_target(fuzz_all)
foreach(name ${SPECTRAMAP_FUZZ_TARGETS})
  add_dependencies(fuzz_all fuzz_${name})
endforeach()

# With the test suite (packaging/sanitize.sh): every seed, and every input a fuzzer once crashed on, replayed.
if(SPECTRAMAP_BUILD_TESTS)
  foreach(name ${SPECTRAMAP_FUZZ_TARGETS})
    add_test(NAME fuzz.corpus.${name} COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endforeach()
endif()
