#include "statusreadouts.h"

#include <QLabel>
#include <QStatusBar>

#include <cmath>

#include "mainwindow.h"

namespace spectramap::gui {

StatusReadouts::StatusReadouts(QStatusBar* bar)
    : QObject(bar), mapPosition_(new QLabel(bar)), wavelength_(new QLabel(bar)), pixel_(new QLabel(bar)) {
    bar->addPermanentWidget(mapPosition_);
    bar->addPermanentWidget(wavelength_);
    bar->addPermanentWidget(pixel_);
}

QString StatusReadouts::mapPositionText() const {
    return mapPosition_->text();
}

QString StatusReadouts::pixelText() const {
    return pixel_->text();
}

void StatusReadouts::showPixel(int x, int y) {
    pixel_->setText(x < 0 ? QString() : MainWindow::tr("x %1, y %2").arg(x).arg(y));
}

void StatusReadouts::showWavelength(double nm) {
    wavelength_->setText(std::isnan(nm) ? QString() : MainWindow::tr("%1 nm").arg(nm, 0, 'f', 1));
}

void StatusReadouts::clear() {
    pixel_->clear();
    mapPosition_->clear();
    wavelength_->clear();
}

}  // namespace spectramap::gui
