#include "plotexportdialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

namespace spectramap::gui {

namespace {
QSpinBox* spin(int min, int max, int value, const QString& suffix, QWidget* parent) {
    auto* box = new QSpinBox(parent);
    box->setRange(min, max);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}
}  // namespace

PlotExportDialog::PlotExportDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Plot Image Size"));
    // 10 x 6 inches at 300 dpi: a print-quality figure.
    width_ = spin(200, 20000, 3000, tr(" px"), this);
    height_ = spin(150, 20000, 1800, tr(" px"), this);
    dpi_ = spin(72, 1200, 300, tr(" dpi"), this);
    printSize_ = new QLabel(this);
    auto* form = new QFormLayout;
    form->addRow(tr("&Width:"), width_);  // a widget field becomes the label's buddy
    form->addRow(tr("&Height:"), height_);
    form->addRow(tr("&Resolution:"), dpi_);
    form->addRow(tr("Print size:"), printSize_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    for (QSpinBox* box : {width_, height_, dpi_})
        connect(box, &QSpinBox::valueChanged, this, &PlotExportDialog::updatePrintSize);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    updatePrintSize();
}

PlotImageSize PlotExportDialog::imageSize() const {
    return {QSize(width_->value(), height_->value()), static_cast<double>(dpi_->value())};
}

void PlotExportDialog::updatePrintSize() {
    constexpr double kCmPerInch = 2.54;
    const double dpi = dpi_->value();
    printSize_->setText(tr("%1 x %2 cm")
                            .arg(width_->value() / dpi * kCmPerInch, 0, 'f', 1)
                            .arg(height_->value() / dpi * kCmPerInch, 0, 'f', 1));
}

std::optional<PlotImageSize> PlotExportDialog::ask(QWidget* parent) {
    PlotExportDialog dialog(parent);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.imageSize();
}

}  // namespace spectramap::gui
