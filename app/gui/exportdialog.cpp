#include "exportdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "formrow.h"

namespace spectramap::gui {

ExportDialog::ExportDialog(const QString& directory, const QString& baseName, QWidget* parent)
    : QDialog(parent), directory_(directory), baseName_(baseName) {
    setWindowTitle(tr("Export Map"));
    format_ = new QComboBox(this);
    for (const MapExportFormatInfo& info : mapExportFormats())
        format_->addItem(QString::fromStdString(info.displayName), static_cast<int>(info.format));
    path_ = new QLineEdit(this);
    path_->setMinimumWidth(360);
    auto* browse = new QPushButton(tr("Browse..."), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_);
    pathRow->addWidget(browse);
    cell_ = new QDoubleSpinBox(this);
    cell_->setRange(0.01, 100.0);
    cell_->setDecimals(2);
    cell_->setValue(0.1);
    cell_->setSuffix(tr(" m"));
    cell_->setToolTip(tr("Ground size of one mosaic cell"));
    auto* note =
        new QLabel(tr("GeoPackage and Shapefile are in the map's UTM zone; GeoJSON and KML in WGS 84 "
                      "longitude/latitude. Files are written to a temporary name and renamed, so an "
                      "existing file is only replaced by a complete one."),
                   this);
    note->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("&Format:"), format_);
    addFormRow(form, tr("&Path:"), pathRow, path_);
    form->addRow(tr("Mosaic &cell:"), cell_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    ok_->setText(tr("Export"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(note);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChanged);
    connect(path_, &QLineEdit::textChanged, this,
            [this] { ok_->setEnabled(!path_->text().trimmed().isEmpty()); });
    formatChanged();
}

ExportChoice ExportDialog::choice() const {
    ExportChoice c;
    c.format = static_cast<MapExportFormat>(format_->currentData().toInt());
    c.path = path_->text().trimmed();
    c.options.mosaicCellM = cell_->value();
    return c;
}

void ExportDialog::setFormat(MapExportFormat format) {
    format_->setCurrentIndex(format_->findData(static_cast<int>(format)));
}

void ExportDialog::formatChanged() {
    const MapExportFormatInfo& info = mapExportFormatInfo(choice().format);
    cell_->setEnabled(info.format == MapExportFormat::ClassMosaic);
    // Keep the folder and name the user chose; swap only the extension.
    const QFileInfo current(path_->text().trimmed());
    const QString dir = path_->text().trimmed().isEmpty() ? directory_ : current.absolutePath();
    QString base = path_->text().trimmed().isEmpty() ? baseName_ : current.completeBaseName();
    if (base.endsWith("_shp")) base.chop(4);
    const QString name = info.isFolder ? base + "_shp" : base + QString::fromStdString(info.extension);
    path_->setText(QDir(dir).filePath(name));
}

void ExportDialog::browse() {
    const MapExportFormatInfo& info = mapExportFormatInfo(choice().format);
    QString path;
    if (info.isFolder) {
        path = QFileDialog::getExistingDirectory(this, tr("Export folder"), directory_);
    } else {
        const QString filter =
            tr("%1 (*%2)")
                .arg(QString::fromStdString(info.displayName), QString::fromStdString(info.extension));
        path = QFileDialog::getSaveFileName(this, tr("Export map"), path_->text(), filter);
    }
    if (!path.isEmpty()) path_->setText(path);
}

std::optional<ExportChoice> ExportDialog::ask(const QString& directory, const QString& baseName,
                                              QWidget* parent) {
    ExportDialog dialog(directory, baseName, parent);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.choice();
}

}  // namespace spectramap::gui
