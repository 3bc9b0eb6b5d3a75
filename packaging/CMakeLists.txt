# CPack: `cpack -G DEB` in the build folder makes a .deb whose dependencies are Debian 12's runtime packages.
set(CPACK_PACKAGE_NAME "spectramap")
set(CPACK_PACKAGE_VENDOR "The Spectramap developers")
set(CPACK_PACKAGE_CONTACT "Spectramap developers <dev@spectramap.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# Named explicitly (dpkg-shlibdeps would need the package built in a Debian source tree).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libqt6core6, libqt6gui6, libqt6widgets6, libqt6charts6, libqt6svg6, libqt6concurrent6, libgdal32, libgeos-c1v5, libgeographiclib23, libmatio11, libopencv-core406, libopencv-imgproc406, qt6-qpa-plugins")
# Two packages from the install components: spectramap (the programs and plugins: "runtime") and
# spectramap-dev (the plugin SDK: headers and the CMake package, "dev"; see docs/plugins.md).
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME "spectramap")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME "spectramap-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION "libdevel")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "spectramap (= ${PROJECT_VERSION}), qt6-base-dev, libeigen3-dev, libgdal-dev, libopencv-core-dev, libopencv-imgproc-dev, cmake")
include(CPack)
cpack_add_component(runtime DISPLAY_NAME "Spectramap" DESCRIPTION "${PROJECT_DESCRIPTION}" REQUIRED)
cpack_add_component(dev DISPLAY_NAME "Spectramap plugin SDK"
                    DESCRIPTION "Headers and CMake package to build Spectramap classifier and source plugins"
                    DEPENDS runtime)
