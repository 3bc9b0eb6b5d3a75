# An out-of-tree Spectramap classifier plugin, built against an installed Spectramap SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/usr   (or wherever `cmake --install` put Spectramap)
#   cmake --build build
#   SPECTRAMAP_PLUGIN_PATH=$PWD/build spectramap-cli classify --classifier classifiers.chebyshev ...
# `cmake --install build` puts it beside the built-in plugins of that prefix, where every program finds it.
cmake_minimum_required(VERSION 3.25)
project(SpectramapChebyshevPlugin VERSION 1.0.0 LANGUAGES CXX)

find_package(Spectramap 0.1 REQUIRED)

# A Qt plugin MODULE linked to Spectramap::core, with AUTOMOC for Q_PLUGIN_METADATA (see SpectramapConfig.cmake).
spectramap_add_plugin(spectramap_classifier_chebyshev
    SOURCES chebyshevplugin.cpp chebyshevclassifier.cpp chebyshevclassifier.h chebyshev.json)
install(TARGETS spectramap_classifier_chebyshev LIBRARY DESTINATION ${Spectramap_PLUGIN_INSTALL_DIR})
