# The workstation: a library of widgets (tested with QTest) and a tiny main.
find_package(Qt6 REQUIRED COMPONENTS Concurrent)
file(GLOB SPECTRAMAP_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(REMOVE_ITEM SPECTRAMAP_GUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(spectramap_gui STATIC ${SPECTRAMAP_GUI_SOURCES})
target_include_directories(spectramap_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spectramap_gui PUBLIC spectramap_core Qt6::Widgets Qt6::Charts Qt6::Svg Qt6::Concurrent)
# The classification view lists the classifier plugins the registry finds in the build tree.
spectramap_depends_on_product_plugins(spectramap_gui)

add_executable(spectramap main.cpp)
target_link_libraries(spectramap PRIVATE spectramap_gui spectramap_resources)
install(TARGETS spectramap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
