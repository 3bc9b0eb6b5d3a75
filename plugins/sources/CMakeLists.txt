# Camera-source plugins (spectramap_add_plugin, like the classifiers).
spectramap_add_plugin(spectramap_source_replay SOURCES replay/replayplugin.cpp replay/replay.json)
install(TARGETS spectramap_source_replay LIBRARY DESTINATION ${SPECTRAMAP_PLUGIN_INSTALL_DIR})

add_subdirectory(cuvis)
