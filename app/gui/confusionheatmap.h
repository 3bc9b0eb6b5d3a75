#pragma once
// The confusion matrix as a heat map: rows are truth classes, columns predicted classes then "unknown"; each
// cell is coloured by its share of the truth row (a sequential white-to-blue ramp, legend on the right) and
// shows its count. Hovering a cell tells truth, predicted, count and the share of the row.
#include <QColor>
#include <QStringList>
#include <QWidget>

#include <cstddef>
#include <vector>

namespace spectramap {
class ConfusionMatrix;
}

namespace spectramap::gui {

class ConfusionHeatMap : public QWidget {
    Q_OBJECT
  public:
    explicit ConfusionHeatMap(QWidget* parent = nullptr);

    void setMatrix(const ConfusionMatrix& matrix);

    int rowCount() const { return rowNames_.size(); }
    int columnCount() const { return columnNames_.size(); }  // the classes, then "unknown"
    QStringList rowNames() const { return rowNames_; }
    QStringList columnNames() const { return columnNames_; }
    std::size_t count(int row, int column) const { return counts_[index(row, column)]; }
    double rowShare(int row, int column) const;  // 0..1; 0 for an empty row
    QString toolTipFor(int row, int column) const;
    QRect cellRect(int row, int column) const;  // in widget coordinates, for the current size

    // The ramp: 0 = white, 1 = dark blue; text on a cell is white where the ramp is dark.
    static QColor rampColour(double share);
    static QColor textColourOn(const QColor& background);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

  protected:
    void paintEvent(QPaintEvent* event) override;
    bool event(QEvent* event) override;

  private:
    struct Layout {
        int cell = 0;
        QRect grid;
        QRect legend;
    };
    Layout layout() const;
    std::size_t index(int row, int column) const {
        return static_cast<std::size_t>(row) * columnNames_.size() + column;
    }
    int labelWidth(const QStringList& names) const;
    QSize sizeFor(int cell) const;

    QStringList rowNames_;
    QStringList columnNames_;
    std::vector<std::size_t> counts_;
    std::vector<std::size_t> rowTotals_;
};

}  // namespace spectramap::gui
