#pragma once
// Asks where and in which format to export the stitched map (every format of core/export).
#include <QDialog>

#include <optional>

#include "export/mapexportformat.h"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;

namespace spectramap::gui {

struct ExportChoice {
    MapExportFormat format = MapExportFormat::GeoPackage;
    QString path;
    MapExportOptions options;
};

class ExportDialog : public QDialog {
    Q_OBJECT
  public:
    // baseName: the file name (no extension) suggested in `directory`.
    ExportDialog(const QString& directory, const QString& baseName, QWidget* parent = nullptr);
    ExportChoice choice() const;
    void setFormat(MapExportFormat format);

    QComboBox* formatCombo() const { return format_; }
    QLineEdit* pathEdit() const { return path_; }

    static std::optional<ExportChoice> ask(const QString& directory, const QString& baseName,
                                           QWidget* parent);

  private:
    void formatChanged();
    void browse();

    QString directory_;
    QString baseName_;
    QComboBox* format_ = nullptr;
    QLineEdit* path_ = nullptr;
    QDoubleSpinBox* cell_ = nullptr;
    QPushButton* ok_ = nullptr;
};

}  // namespace spectramap::gui
