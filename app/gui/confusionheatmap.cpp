#include "confusionheatmap.h"

#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <array>
#include <cmath>

#include "evaluate/confusionmatrix.h"

namespace spectramap::gui {

namespace {
constexpr int kMinCell = 26, kMaxCell = 64, kGap = 6, kLegendBar = 14;

// ColorBrewer "Blues": sequential, light for small shares so counts stay readable.
constexpr std::array<std::array<int, 3>, 9> kBlues{{{247, 251, 255},
                                                    {222, 235, 247},
                                                    {198, 219, 239},
                                                    {158, 202, 225},
                                                    {107, 174, 214},
                                                    {66, 146, 198},
                                                    {33, 113, 181},
                                                    {8, 81, 156},
                                                    {8, 48, 107}}};

QString compactCount(std::size_t n) {
    if (n < 10000) return QString::number(n);
    if (n < 1000000)
        return QStringLiteral("%1k").arg(static_cast<double>(n) / 1e3, 0, 'f', n < 100000 ? 1 : 0);
    return QStringLiteral("%1M").arg(static_cast<double>(n) / 1e6, 0, 'f', 1);
}
}  // namespace

ConfusionHeatMap::ConfusionHeatMap(QWidget* parent) : QWidget(parent) {
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void ConfusionHeatMap::setMatrix(const ConfusionMatrix& matrix) {
    rowNames_.clear();
    columnNames_.clear();
    for (const EvaluationClass& c : matrix.classes()) rowNames_ << QString::fromStdString(c.name);
    columnNames_ = rowNames_;
    columnNames_ << tr("unknown");
    counts_.assign(static_cast<std::size_t>(rowCount()) * columnCount(), 0);
    rowTotals_.assign(rowCount(), 0);
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c) {
            counts_[index(r, c)] = matrix.count(r, c);
            rowTotals_[r] += matrix.count(r, c);
        }
    updateGeometry();
    update();
}

double ConfusionHeatMap::rowShare(int row, int column) const {
    return rowTotals_[row] ? static_cast<double>(count(row, column)) / rowTotals_[row] : 0.0;
}

QString ConfusionHeatMap::toolTipFor(int row, int column) const {
    return tr("Truth: %1\nPredicted: %2\nPixels: %3\n%4 % of the truth row")
        .arg(rowNames_[row], columnNames_[column])
        .arg(count(row, column))
        .arg(100.0 * rowShare(row, column), 0, 'f', 1);
}

QColor ConfusionHeatMap::rampColour(double share) {
    const double t = std::clamp(std::isfinite(share) ? share : 0.0, 0.0, 1.0) * (kBlues.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(t), kBlues.size() - 2);
    const double f = t - static_cast<double>(i);
    const auto mix = [&](int k) {
        return static_cast<int>(std::lround(kBlues[i][k] + f * (kBlues[i + 1][k] - kBlues[i][k])));
    };
    return QColor(mix(0), mix(1), mix(2));
}

QColor ConfusionHeatMap::textColourOn(const QColor& background) {
    // Relative luminance (sRGB weights); the ramp's middle blue takes white text.
    const double luminance =
        0.2126 * background.redF() + 0.7152 * background.greenF() + 0.0722 * background.blueF();
    return luminance < 0.55 ? QColor(Qt::white) : QColor(20, 20, 20);
}

int ConfusionHeatMap::labelWidth(const QStringList& names) const {
    int width = 0;
    for (const QString& name : names) width = std::max(width, fontMetrics().horizontalAdvance(name));
    return width;
}

ConfusionHeatMap::Layout ConfusionHeatMap::layout() const {
    Layout l;
    if (rowNames_.isEmpty()) return l;
    const QFontMetrics fm = fontMetrics();
    const int axisTitle = fm.height() + kGap;
    const int left = axisTitle + labelWidth(rowNames_) + kGap;
    const int top = axisTitle + labelWidth(columnNames_) + kGap;
    const int legendWidth =
        kGap * 5 + kLegendBar + fm.horizontalAdvance(QStringLiteral("100 %")) + fm.height();
    const int availableW = width() - left - legendWidth - kGap;
    const int availableH = height() - top - kGap;
    l.cell = std::clamp(std::min(availableW / columnCount(), availableH / rowCount()), kMinCell, kMaxCell);
    l.grid = QRect(left, top, l.cell * columnCount(), l.cell * rowCount());
    l.legend = QRect(l.grid.right() + 3 * kGap, l.grid.top(), kLegendBar, l.grid.height());
    return l;
}

QRect ConfusionHeatMap::cellRect(int row, int column) const {
    const Layout l = layout();
    return QRect(l.grid.left() + column * l.cell, l.grid.top() + row * l.cell, l.cell, l.cell);
}

// Room for the axis titles, the class names, the legend and `cell`-sized cells.
QSize ConfusionHeatMap::sizeFor(int cell) const {
    const QFontMetrics fm = fontMetrics();
    const int axisTitle = fm.height() + kGap;
    const int legendWidth =
        kGap * 5 + kLegendBar + fm.horizontalAdvance(QStringLiteral("100 %")) + fm.height();
    const int columns = std::max(columnCount(), 3), rows = std::max(rowCount(), 2);
    return QSize(axisTitle + labelWidth(rowNames_) + kGap + cell * columns + legendWidth + kGap,
                 axisTitle + labelWidth(columnNames_) + kGap + cell * rows + kGap);
}

QSize ConfusionHeatMap::sizeHint() const {
    return sizeFor(48);
}

QSize ConfusionHeatMap::minimumSizeHint() const {
    return sizeFor(kMinCell);
}

void ConfusionHeatMap::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, false);
    if (rowNames_.isEmpty()) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(rect(), Qt::AlignCenter, tr("Evaluate to see the confusion matrix"));
        return;
    }
    const Layout l = layout();
    const QFontMetrics fm = fontMetrics();
    const QColor textColour = palette().color(QPalette::WindowText);

    // Axis titles.
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(textColour);
    p.drawText(QRect(l.grid.left(), 0, l.grid.width(), fm.height()), Qt::AlignCenter, tr("Predicted class"));
    p.save();
    p.translate(0, l.grid.center().y());
    p.rotate(-90);
    p.drawText(QRect(-l.grid.height() / 2, 0, l.grid.height(), fm.height()), Qt::AlignCenter,
               tr("Truth class"));
    p.restore();
    p.setFont(font());

    // Class names: rows left of the grid, columns above it reading upwards.
    for (int r = 0; r < rowCount(); ++r) {
        const QRect cell = cellRect(r, 0);
        p.drawText(QRect(0, cell.top(), l.grid.left() - kGap, l.cell), Qt::AlignRight | Qt::AlignVCenter,
                   rowNames_[r]);
    }
    for (int c = 0; c < columnCount(); ++c) {
        const QRect cell = cellRect(0, c);
        p.save();
        p.translate(cell.center().x(), l.grid.top() - kGap);
        p.rotate(-90);
        p.setPen(c == columnCount() - 1 ? palette().color(QPalette::PlaceholderText) : textColour);
        p.drawText(QRect(0, -fm.height() / 2, l.grid.top(), fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
                   columnNames_[c]);
        p.restore();
    }

    // Cells, with the counts in a size that fits.
    QFont countFont = font();
    countFont.setPointSizeF(std::min(font().pointSizeF(), l.cell / 3.0));
    QString widest;
    for (std::size_t n : counts_)
        if (compactCount(n).size() > widest.size()) widest = compactCount(n);
    while (countFont.pointSizeF() > 6.0 && QFontMetrics(countFont).horizontalAdvance(widest) > l.cell - 4)
        countFont.setPointSizeF(countFont.pointSizeF() - 0.5);
    p.setFont(countFont);
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c) {
            const QRect cell = cellRect(r, c);
            const QColor fill = rampColour(rowShare(r, c));
            p.fillRect(cell, fill);
            const std::size_t n = count(r, c);
            p.setPen(n ? textColourOn(fill) : QColor(170, 170, 170));
            p.drawText(cell, Qt::AlignCenter, compactCount(n));
        }
    // White cell borders, a dark outline round the diagonal (the correct pixels) and round the grid.
    p.setPen(QPen(Qt::white, 1));
    for (int c = 1; c < columnCount(); ++c)
        p.drawLine(l.grid.left() + c * l.cell, l.grid.top(), l.grid.left() + c * l.cell, l.grid.bottom());
    for (int r = 1; r < rowCount(); ++r)
        p.drawLine(l.grid.left(), l.grid.top() + r * l.cell, l.grid.right(), l.grid.top() + r * l.cell);
    p.setPen(QPen(QColor(40, 40, 40), 1.5));
    p.setBrush(Qt::NoBrush);
    for (int d = 0; d < rowCount(); ++d) p.drawRect(cellRect(d, d).adjusted(1, 1, -1, -1));
    p.setPen(QPen(QColor(120, 120, 120), 1));
    p.drawRect(l.grid.adjusted(0, 0, -1, -1));
    // The unknown column is an error column: set apart by a dashed line.
    p.setPen(QPen(QColor(90, 90, 90), 1, Qt::DashLine));
    const int unknownX = l.grid.left() + (columnCount() - 1) * l.cell;
    p.drawLine(unknownX, l.grid.top(), unknownX, l.grid.bottom());

    // Legend: the ramp from 0 % (bottom) to 100 % (top) with ticks, titled.
    p.setFont(font());
    const QRect bar = l.legend;
    for (int y = 0; y < bar.height(); ++y)
        p.fillRect(QRect(bar.left(), bar.bottom() - y, bar.width(), 1),
                   rampColour(static_cast<double>(y) / std::max(bar.height() - 1, 1)));
    p.setPen(QColor(120, 120, 120));
    p.drawRect(bar.adjusted(0, 0, -1, -1));
    p.setPen(textColour);
    for (int k = 0; k <= 4; ++k) {
        const int y = bar.bottom() - k * (bar.height() - 1) / 4;
        p.drawLine(bar.right(), y, bar.right() + 3, y);
        p.drawText(QRect(bar.right() + 5, y - fm.height() / 2, 60, fm.height()),
                   Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("%1 %").arg(25 * k));
    }
    p.save();
    const int titleX = bar.right() + 8 + fm.horizontalAdvance(QStringLiteral("100 %"));
    p.translate(titleX, bar.center().y());
    p.rotate(90);
    p.drawText(QRect(-bar.height() / 2 - 40, -fm.height(), bar.height() + 80, fm.height()), Qt::AlignCenter,
               tr("Share of truth row"));
    p.restore();
}

bool ConfusionHeatMap::event(QEvent* event) {
    if (event->type() == QEvent::ToolTip) {
        const auto* help = static_cast<QHelpEvent*>(event);
        for (int r = 0; r < rowCount(); ++r)
            for (int c = 0; c < columnCount(); ++c)
                if (cellRect(r, c).contains(help->pos())) {
                    QToolTip::showText(help->globalPos(), toolTipFor(r, c), this, cellRect(r, c));
                    return true;
                }
        QToolTip::hideText();
        event->ignore();
        return true;
    }
    return QWidget::event(event);
}

}  // namespace spectramap::gui
