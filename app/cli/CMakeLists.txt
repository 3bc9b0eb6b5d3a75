# spectramap-cli: the headless front end (QtCore only), one file per subcommand.
# The benchmark `bench --segmentation` runs (a generated label image through the segmentation stages): part of
# the program, not of core, since nothing else in the product needs it; the tests link it for the generator.
add_library(spectramap_bench STATIC bench/segmentationbench.cpp bench/segmentationbench.h
            bench/syntheticlabels.cpp bench/syntheticlabels.h bench/calibratedbench.cpp
            bench/calibratedbench.h)
target_include_directories(spectramap_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spectramap_bench PUBLIC spectramap_core OpenCV::imgproc)

file(GLOB SPECTRAMAP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_executable(spectramap-cli ${SPECTRAMAP_CLI_SOURCES})
target_link_libraries(spectramap-cli PRIVATE spectramap_core spectramap_bench GDAL::GDAL)
install(TARGETS spectramap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
