#include "sessionrecovery.h"

#include <QFile>
#include <QLocale>
#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

#include <utility>

#include "classificationpanel.h"
#include "export/mapimport.h"
#include "fileopener.h"
#include "librarydocument.h"
#include "mainwindow.h"
#include "spectral/libraryjson.h"
#include "workspace.h"

namespace spectramap::gui {

SessionRecovery::SessionRecovery(Workspace* workspace, FileOpener* opener, ClassificationPanel* panel,
                                 SessionAutosave* autosave, QMainWindow* window, Routes routes)
    : workspace_(workspace),
      opener_(opener),
      panel_(panel),
      autosave_(autosave),
      window_(window),
      routes_(std::move(routes)) {}

std::optional<RecoverableSession> SessionRecovery::find() {
    return SessionAutosave::findRecoverable(SessionAutosave::defaultRoot());
}

bool SessionRecovery::recover(const RecoverableSession& session) {
    const SessionFile file = SessionFile::fromJson(session.session, panel_->settings());
    bool ok = true;
    if (!file.flightPath.isEmpty())
        ok = routes_.openFlight(file.flightPath) && ok;
    else if (!file.cubePath.isEmpty())
        ok = routes_.openCube(file.cubePath) && ok;
    workspace_->setCalibrationInputs(file.calibrationInputs);  // the flight file has the calibration itself
    if (!session.libraryFile.isEmpty()) ok = recoverLibrary(session.libraryFile, file) && ok;
    panel_->setSettings(file.settings);
    if (file.frameId) ok = routes_.showFrame(*file.frameId) && ok;
    if (!session.mapFile.isEmpty()) ok = recoverMap(session.mapFile, file.settings.pipeline.classify.classifierId) && ok;
    SessionAutosave::discard(session);
    autosave_->markDirty(true);
    autosave_->saveNow();  // the recovered state is this process's session now
    window_->statusBar()->showMessage(MainWindow::tr("Recovered the session saved %1")
                                          .arg(QLocale().toString(session.savedUtc.toLocalTime())));
    return ok;
}

// The autosaved library and the file it was opened from are read off the GUI thread too.
bool SessionRecovery::recoverLibrary(const QString& autosaved, const SessionFile& file) {
    const QString path = file.libraryPath;
    const bool modified = file.libraryModified;
    LibraryDocument* document = workspace_->libraryDocument();
    return opener_->open<std::pair<SpectralLibrary, SpectralLibrary>>(
        opener_->libraryJob(), autosaved, MainWindow::tr("Cannot recover the library"),
        [path](const std::string& autosavedFile) {
            SpectralLibrary recovered = loadLibraryJson(autosavedFile);
            SpectralLibrary onDisk = recovered;
            if (!path.isEmpty() && QFile::exists(path)) onDisk = loadLibraryJson(path.toStdString());
            return std::make_pair(std::move(onDisk), std::move(recovered));
        },
        [document, path, modified](std::pair<SpectralLibrary, SpectralLibrary> libraries) {
            if (modified || !(libraries.first == libraries.second))
                document->resetRecovered(std::move(libraries.first), std::move(libraries.second), path);
            else
                document->reset(std::move(libraries.second), path);
            return true;
        });
}

bool SessionRecovery::recoverMap(const QString& mapFile, const std::string& classifierId) {
    return opener_->open<std::shared_ptr<const ProcessResult>>(
        opener_->libraryJob(), mapFile, MainWindow::tr("Cannot recover the map"),
        [](const std::string& map) {
            return std::make_shared<const ProcessResult>(
                ProcessResult{readMapGeoPackage(map)});
        },
        [this, classifierId](std::shared_ptr<const ProcessResult> result) {
            workspace_->setMap(result, classifierId);  // recovered, not yet exported by anyone
            routes_.showMap(*result);
            return true;
        });
}

bool SessionRecovery::offer() {
    const std::optional<RecoverableSession> session = find();
    if (!session) return false;
    const QString what = session->session.contains("flight") ? session->session.value("flight").toString()
                                                             : session->session.value("cube").toString();
    const auto answer = QMessageBox::question(
        window_, MainWindow::tr("Recover session"),
        MainWindow::tr("Spectramap did not close properly. Recover the session saved %1?\n\n%2%3")
            .arg(QLocale().toString(session->savedUtc.toLocalTime()), what,
                 session->mapFile.isEmpty() ? QString() : MainWindow::tr("\nwith its processed map")),
        QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
    if (answer != QMessageBox::Yes) {
        SessionAutosave::discard(*session);
        return false;
    }
    return recover(*session);
}

}  // namespace spectramap::gui
