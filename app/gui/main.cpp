// spectramap: the workstation. Options open a flight, a cube or a library at start; a plain path (what a file
// manager passes through the .desktop file's %F) is opened by what it is.
#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QTranslator>

#include "cube/userraster.h"
#include "mainwindow.h"
#include "util/memorytuning.h"
#include "util/stagingregistry.h"

int main(int argc, char** argv) {
    spectramap::keepFreedMemoryForReuse();
    // Closed from its terminal or killed while saving: no partial files left beside the user's.
    spectramap::installStagedOutputCleanupOnSignals();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Spectramap");
    QApplication::setApplicationName("Spectramap");
    QApplication::setApplicationVersion(SPECTRAMAP_VERSION);
    QApplication::setWindowIcon(QIcon(":/spectramap/icons/spectramap.svg"));

    QTranslator translator;
    if (translator.load(QLocale(), "spectramap", "_", ":/i18n")) QApplication::installTranslator(&translator);

    QCommandLineParser parser;
    parser.setApplicationDescription("Spectramap workstation");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({"flight", "Open a flight (folder or flight.json).", "path"});
    parser.addOption({"cube", "Open a cube.", "file"});
    parser.addOption({"library", "Open a spectral library.", "file"});
    parser.addOption({"allow-vrt",
                      "Read GDAL virtual rasters (VRT) of local cubes on purpose (as SPECTRAMAP_ALLOW_VRT=1; "
                      "each file a VRT names is checked like a cube)."});
    parser.addPositionalArgument("path", "A flight folder or flight.json, a cube, or a spectral library.",
                                 "[path...]");
    parser.process(app);
    if (parser.isSet("allow-vrt")) spectramap::setUserVrtAllowed(true);

    spectramap::gui::MainWindow window;
    window.show();
    if (window.offerRecovery()) return app.exec();  // the recovered session instead of the command line's
    if (parser.isSet("library")) window.openLibrary(parser.value("library"));
    if (parser.isSet("flight")) window.openFlight(parser.value("flight"));
    if (parser.isSet("cube")) window.openCube(parser.value("cube"));
    for (const QString& path : parser.positionalArguments()) window.openPath(path);
    return app.exec();
}
