// A workstation that does real work and is then killed by its parent test (test_workstation.cpp,
// recoversAfterTheWorkstationIsKilled): it opens a flight, adds a class from a pixel (unsaved), processes
// the flight, and when the autosave has the processed map it writes READY_FILE and keeps running.
// Usage: spectramap_crash_child FLIGHT_DIR READY_FILE
#include <QApplication>
#include <QFile>
#include <QTimer>

#include "mainwindow.h"

using spectramap::gui::MainWindow;

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName("SpectramapCrashChild");
    if (argc != 3) return 2;
    const QString flight = QString::fromLocal8Bit(argv[1]);
    const QString ready = QString::fromLocal8Bit(argv[2]);
    MainWindow window;
    window.setDialogsEnabled(false);
    window.show();
    if (!window.openFlight(flight)) return 3;
    QObject::connect(
        &window, &MainWindow::processingFinished, &window, [&](bool canceled, const QString& error) {
            if (canceled || !error.isEmpty()) QApplication::exit(4);
            QFile out(ready);
            if (!out.open(QIODevice::WriteOnly)) QApplication::exit(5);
            out.write(QByteArray::number(static_cast<qint64>(window.processResult()->map.features().size())));
            out.close();  // and now wait to be killed
        });
    QTimer::singleShot(0, &window, [&] {
        window.pickPixel(12, 14);
        if (!window.addClassFromPickedPixel({"crash tarp", QColor(255, 0, 255), "landscape/artificial/tarp"}))
            QApplication::exit(6);
        if (!window.processFlight()) QApplication::exit(7);
    });
    return app.exec();
}
