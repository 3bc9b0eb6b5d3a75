#pragma once
// The classification dock's Bands tab: the user's band selection (wavelength ranges to leave out, band
// numbers to use: what --exclude-nm and --bands are on the command line) and, for the shown cube, every band
// left out of the comparison and why (its bbl, no data in any pixel, the selection). A range that does not
// parse is shown in red with the reason, and the last good selection stays in force.
#include <QWidget>

#include <memory>
#include <optional>

#include "spectral/bandmask.h"

class QLabel;
class QLineEdit;
class QTableWidget;

namespace spectramap {
class Cube;
}

namespace spectramap::gui {

class BandSelectionForm : public QWidget {
    Q_OBJECT
  public:
    explicit BandSelectionForm(QWidget* parent = nullptr);

    BandSelection selection() const { return selection_; }
    void setSelection(const BandSelection& selection);
    // The cube whose bands are listed (null: none shown), with its own mask (cubeDataBands: its bbl and empty
    // bands, found once by the caller) or the reason it has none; the selection is applied to that mask.
    void setCube(std::shared_ptr<const Cube> cube, std::optional<BandMask> dataBands, const QString& problem);

    // What the tab says: "218 of 224 bands compared", or the reason no band is left.
    QString summary() const;
    QTableWidget* leftOutTable() const { return leftOut_; }
    QLineEdit* excludeNmEdit() const { return excludeNmEdit_; }
    QLineEdit* bandsEdit() const { return bandsEdit_; }

  signals:
    void selectionChanged();

  private:
    void readEdits();
    void refresh();

    BandSelection selection_;
    std::shared_ptr<const Cube> cube_;
    std::optional<BandMask> dataBands_;
    QString dataProblem_;
    QLineEdit* excludeNmEdit_ = nullptr;
    QLineEdit* bandsEdit_ = nullptr;
    QLabel* summary_ = nullptr;
    QTableWidget* leftOut_ = nullptr;
};

}  // namespace spectramap::gui
