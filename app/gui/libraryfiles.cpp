#include "libraryfiles.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

#include "fileopener.h"
#include "librarydocument.h"
#include "spectral/export/envispeclibwriter.h"
#include "spectral/import/libraryimport.h"
#include "spectral/libraryjson.h"
#include "workspace.h"

namespace spectramap::gui {

LibraryFiles::LibraryFiles(Workspace* workspace, FileOpener* opener, QWidget* window, ErrorSink errors,
                           std::function<bool()> dialogsEnabled)
    : QObject(window),
      workspace_(workspace),
      opener_(opener),
      window_(window),
      errors_(std::move(errors)),
      dialogsEnabled_(std::move(dialogsEnabled)) {}

LibraryDocument* LibraryFiles::document() const {
    return workspace_->libraryDocument();
}

bool LibraryFiles::newLibrary() {
    if (!maybeSave()) return false;
    document()->reset(SpectralLibrary{}, QString());
    emit statusMessage(tr("New, empty library: pick pixels to add classes"));
    return true;
}

bool LibraryFiles::offerFlightLibrary(const QString& flightLibrary) {
    if (workspace_->library().empty()) return true;
    if (dialogsEnabled_()) {
        const auto answer = QMessageBox::question(
            window_, tr("Open flight"),
            tr("The flight comes with its library %1. Open it in place of the current library?")
                .arg(QDir::toNativeSeparators(flightLibrary)),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer != QMessageBox::Yes) return false;
    }
    return maybeSave();
}

bool LibraryFiles::open(const QString& path) {
    return opener_->open<SpectralLibrary>(
        opener_->libraryJob(), path, tr("Cannot open library"), [](const std::string& p) { return loadLibraryJson(p); },
        [this, path](SpectralLibrary library) {
            document()->reset(std::move(library), QFileInfo(path).absoluteFilePath());
            emit fileUsed(path);
            return true;
        });
}

bool LibraryFiles::save(const QString& path) {
    try {
        saveLibraryJson(workspace_->library(), path.toStdString());
        document()->markSaved(QFileInfo(path).absoluteFilePath());
        emit statusMessage(tr("Library saved to %1").arg(path));
        emit fileUsed(path);
        return true;
    } catch (const std::exception& e) {
        errors_(tr("Cannot save library"), QString::fromStdString(e.what()));
        return false;
    }
}

void LibraryFiles::importWithDialog() {
    const QString path = QFileDialog::getOpenFileName(
        window_, tr("Import library"), {},
        tr("Spectral libraries (*.json *.sli *.hdr *.txt *.csv);;All files (*)"));
    if (!path.isEmpty()) importFile(path);
}

void LibraryFiles::exportWithDialog() {
    const QString path =
        QFileDialog::getSaveFileName(window_, tr("Export library"), QStringLiteral("library.json"),
                                     tr("Spectramap library (*.json);;ENVI spectral library (*.sli)"));
    if (!path.isEmpty()) exportTo(path);
}

bool LibraryFiles::importFile(const QString& path) {
    return opener_->open<SpectralLibrary>(
        opener_->libraryJob(), path, tr("Cannot import library"),
        [](const std::string& p) { return spectramap::importLibrary(p); },
        [this, path](SpectralLibrary imported) {
            const int added = document()->addImported(imported, QFileInfo(path).fileName());
            emit statusMessage(tr("Imported %n class(es) from %1", nullptr, added).arg(path));
            emit fileUsed(path);
            return added > 0;
        });
}

bool LibraryFiles::exportTo(const QString& path) {
    try {
        if (path.endsWith(".sli", Qt::CaseInsensitive)) {
            EnviLibraryExportOptions options;
            if (const std::shared_ptr<const Cube> cube = workspace_->cube()) {
                options.wavelengthsNm = cube->metadata().wavelengthsNm;
                if (cube->metadata().fwhmNm.size() == options.wavelengthsNm.size())
                    options.fwhmNm = cube->metadata().fwhmNm;
            }
            writeEnviSpectralLibrary(workspace_->library(), path.toStdString(), options);
        } else {
            saveLibraryJson(workspace_->library(), path.toStdString());
        }
        emit statusMessage(tr("Library exported to %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        errors_(tr("Cannot export library"), QString::fromStdString(e.what()));
        return false;
    }
}

bool LibraryFiles::saveWithDialog(bool askForPath) {
    QString path = document()->path();
    if (askForPath || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(window_, tr("Save library"),
                                            path.isEmpty() ? QStringLiteral("library.json") : path,
                                            tr("Library (*.json)"));
        if (path.isEmpty()) return false;
    }
    return save(path);
}

bool LibraryFiles::maybeSave() {
    if (!document()->isModified() || !dialogsEnabled_()) return true;
    const auto answer = QMessageBox::warning(
        window_, tr("Unsaved library"), tr("The spectral library has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) return saveWithDialog(false);
    return true;
}

}  // namespace spectramap::gui
