add_subdirectory(similarity)

# Classifier plugins: one Qt MODULE each (a thin factory around the shared similarity kernel library plus its
# metadata JSON), written to the build tree's plugin folder so the registry finds them without installing.
function(spectramap_add_classifier_plugin name)
  set(target spectramap_classifier_${name})
  spectramap_add_plugin(${target} SOURCES ${name}/${name}plugin.cpp ${name}/${name}.json
                        LIBRARIES spectramap_similarity)
  install(TARGETS ${target} LIBRARY DESTINATION ${SPECTRAMAP_PLUGIN_INSTALL_DIR})
endfunction()

foreach(name sam sid scm euclidean)
  spectramap_add_classifier_plugin(${name})
endforeach()
