#pragma once
// Asks for the size of an exported plot image: width and height in pixels and the print resolution (dpi),
// showing the printed size they make.
#include <QDialog>
#include <QSize>

#include <optional>

class QLabel;
class QSpinBox;

namespace spectramap::gui {

struct PlotImageSize {
    QSize pixels;
    double dpi = 300.0;
};

class PlotExportDialog : public QDialog {
    Q_OBJECT
  public:
    explicit PlotExportDialog(QWidget* parent = nullptr);
    PlotImageSize imageSize() const;
    QSpinBox* widthSpin() const { return width_; }
    QSpinBox* heightSpin() const { return height_; }
    QSpinBox* dpiSpin() const { return dpi_; }
    QLabel* printSizeLabel() const { return printSize_; }

    static std::optional<PlotImageSize> ask(QWidget* parent);

  private:
    void updatePrintSize();

    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QSpinBox* dpi_ = nullptr;
    QLabel* printSize_ = nullptr;
};

}  // namespace spectramap::gui
