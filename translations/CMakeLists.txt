# Translations of the workstation (German and Spanish). `cmake --build build --target update_translations`
# refreshes the .ts files from the GUI library's sources (where every tr() string lives); the .qm files are
# built and embedded at /i18n in the spectramap binary.
set(SPECTRAMAP_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/spectramap_de.ts ${CMAKE_CURRENT_SOURCE_DIR}/spectramap_es.ts)
qt_add_lupdate(spectramap_gui TS_FILES ${SPECTRAMAP_TS_FILES} OPTIONS -no-obsolete -locations none)
qt_add_lrelease(spectramap TS_FILES ${SPECTRAMAP_TS_FILES} QM_FILES_OUTPUT_VARIABLE SPECTRAMAP_QM_FILES)
qt_add_resources(spectramap spectramap_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${SPECTRAMAP_QM_FILES})
