#pragma once
// The spectral plot's legend, drawn by us rather than by Qt Charts (whose legend drops the entries that do
// not fit): a swatch per curve (its pen, and its marker where it has one) and the curve's name.
#include <QIcon>
#include <QPainterPath>
#include <QPen>
#include <QRectF>
#include <QString>

#include <vector>

class QPainter;

namespace spectramap::gui {

struct LegendEntry {
    QString name;
    QPen pen;
    int marker = -1;  // 0..5: circle, square, triangle, diamond, star, pentagon; -1 none
};

// A marker shape of the given size (its bounding box side) centred on centre.
QPainterPath markerPath(int shape, const QPointF& centre, double size);
void drawSwatch(QPainter& painter, const QRectF& rect, const LegendEntry& entry);
QIcon swatchIcon(const LegendEntry& entry, const QSize& size);
// Lays the entries out top to bottom in as many columns as they need within rect.height(), no wider than
// maxWidth (names are elided when even that is too narrow), and returns the width used; draws them when
// painter is given.
double layoutLegend(QPainter* painter, const QRectF& rect, double maxWidth,
                    const std::vector<LegendEntry>& entries, const QFont& font);

}  // namespace spectramap::gui
