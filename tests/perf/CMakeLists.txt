# Performance tests (OpenCV's perf/ beside test/): timings run by hand, not by CTest, on a quiet machine.
#   build/bin/spectramap_perf_tests                the segmentation benchmark (bench --segmentation's figures)
#   tests/perf/live_rate.sh BUILD_DIR              the sustained live-mapping rate on the demo flight
#   tests/perf/live_fullsize.sh BUILD_DIR          live mapping of full-size camera frames
# Built with the tests so that they keep compiling.
add_executable(spectramap_perf_tests perf_segmentation.cpp)
target_link_libraries(spectramap_perf_tests PRIVATE spectramap_bench GTest::gtest GTest::gtest_main)
