#include "classfrompixel.h"

#include <QMainWindow>
#include <QStatusBar>

#include "labeloverlay.h"
#include "librarydocument.h"
#include "mainwindow.h"
#include "util/colour.h"
#include "workspace.h"

namespace spectramap::gui {

ClassFromPixel::ClassFromPixel(Workspace* workspace, QMainWindow* window, ErrorSink errors)
    : workspace_(workspace), window_(window), errors_(std::move(errors)) {}

bool ClassFromPixel::checkPicked() {
    if (workspace_->cube() && workspace_->pickedPixel()) return true;
    errors_(MainWindow::tr("Add class"), MainWindow::tr("Click a pixel first"));
    return false;
}

bool ClassFromPixel::ask(const Prompt& prompt) {
    if (!checkPicked()) return false;
    const SpectralLibrary& library = workspace_->library();
    NewClassInfo suggestion{MainWindow::tr("Class %1").arg(library.size() + 1),
                            toQColor(paletteColour(static_cast<int>(library.size()))), QString(),
                            lastWindowPx_};
    const std::optional<NewClassInfo> info =
        prompt ? prompt(suggestion) : AddClassDialog::ask(suggestion, window_);
    if (!info) return false;
    return add(*info);
}

bool ClassFromPixel::add(const NewClassInfo& info) {
    if (!checkPicked()) return false;
    const QPoint picked = *workspace_->pickedPixel();
    const QString name = info.name.trimmed();
    try {
        // Throws for a frame its calibration cannot take, and a window without data.
        SpectralClass cls = workspace_->pickedPixelClass(info.windowPx);
        lastWindowPx_ = info.windowPx;
        cls.name = name.toStdString();
        const QColor colour =
            info.colour.isValid() ? info.colour : toQColor(paletteColour(int(workspace_->library().size())));
        cls.colour = toRgb8(colour);
        cls.instanceLabel = info.instanceLabel.trimmed().toStdString();
        workspace_->libraryDocument()->addClass(std::move(cls), MainWindow::tr("Add class \"%1\"").arg(name));
        window_->statusBar()->showMessage(MainWindow::tr("Added class \"%1\" from pixel (%2, %3)")
                                              .arg(name)
                                              .arg(picked.x())
                                              .arg(picked.y()));
    } catch (const std::exception& e) {
        errors_(MainWindow::tr("Cannot add class"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

}  // namespace spectramap::gui
