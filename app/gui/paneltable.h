#pragma once
// The Calibration dialog's table of reference panels in the flight's frames, one row each: name, frame id,
// the rectangle in pixels (x, y, width, height) and the panel's reflectance, as a constant or a spectrum
// file: what panels.json holds (calibrate/panelsfile.h). Cells are edited in place; a drawn rectangle adds a
// row.
#include <QTableWidget>

#include <filesystem>
#include <vector>

#include "calibrate/panelsfile.h"
#include "imageview.h"

namespace spectramap::gui {

class PanelTable : public QTableWidget {
    Q_OBJECT
  public:
    enum Column { Name, Frame, X, Y, Width, Height, Reflectance, SpectrumFile, ColumnCount };

    explicit PanelTable(QWidget* parent = nullptr);

    // A row for the panel (a spectrum file as given: relative ones are the caller's to resolve first).
    void addPanel(const PanelSpec& panel);
    // The file's panels in place of the rows; relative spectrum files are shown resolved against the file.
    void setPanels(const PanelsFile& file);
    // The rows as panels; spectrum files relative to `file`'s folder where they lie under it. Throws Error
    // naming the row and the column for a cell that is not a number, and for a row with neither a
    // reflectance nor a spectrum file.
    PanelsFile panels(const std::filesystem::path& file = {}) const;
    // The rectangles of the rows on this frame that read (for the frame view), with their names.
    std::vector<ImageView::Outline> outlinesOn(int frameId) const;
    // "panel 3": a name no row has yet.
    QString freshName() const;

  signals:
    void panelsChanged();

  private:
    PanelSpec rowPanel(int row) const;  // throws as panels()
};

}  // namespace spectramap::gui
