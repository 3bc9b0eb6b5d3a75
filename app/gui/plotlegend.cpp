#include "plotlegend.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPixmap>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spectramap::gui {

namespace {

QPainterPath polygon(const QPointF& centre, double radius, int corners, double startDeg, bool star = false) {
    QPolygonF points;
    const int n = star ? corners * 2 : corners;
    for (int i = 0; i < n; ++i) {
        const double r = star && i % 2 == 1 ? radius * 0.45 : radius;
        const double a = (startDeg + 360.0 * i / n) * std::numbers::pi / 180.0;
        points << centre + QPointF(r * std::cos(a), r * std::sin(a));
    }
    QPainterPath path;
    path.addPolygon(points);
    path.closeSubpath();
    return path;
}

}  // namespace

QPainterPath markerPath(int shape, const QPointF& centre, double size) {
    const double r = size / 2.0;
    QPainterPath path;
    switch (shape) {
        case 0:
            path.addEllipse(centre, r, r);
            return path;
        case 1:
            path.addRect(QRectF(centre.x() - r, centre.y() - r, size, size));
            return path;
        case 2:
            return polygon(centre, r, 3, -90);
        case 3:
            return polygon(centre, r, 4, -90);
        case 4:
            return polygon(centre, r, 5, -90, true);
        case 5:
            return polygon(centre, r, 5, -90);
        default:
            return path;
    }
}

void drawSwatch(QPainter& painter, const QRectF& rect, const LegendEntry& entry) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    QPen pen = entry.pen;
    pen.setWidthF(std::min(pen.widthF(), rect.height() / 4.0));
    painter.setPen(pen);
    const double y = rect.center().y();
    painter.drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    if (entry.marker >= 0) {
        painter.setPen(QPen(entry.pen.color().darker(150), 1.0));
        painter.setBrush(entry.pen.color());
        painter.drawPath(markerPath(entry.marker, rect.center(), rect.height() * 0.8));
    }
    painter.restore();
}

QIcon swatchIcon(const LegendEntry& entry, const QSize& size) {
    QPixmap pixmap(size * 2);  // sharp on high-density screens
    pixmap.setDevicePixelRatio(2.0);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    drawSwatch(painter, QRectF(QPointF(1, 1), QSizeF(size) - QSizeF(2, 2)), entry);
    return QIcon(pixmap);
}

double layoutLegend(QPainter* painter, const QRectF& rect, double maxWidth,
                    const std::vector<LegendEntry>& entries, const QFont& font) {
    if (entries.empty()) return 0.0;
    const QFontMetricsF metrics(font);
    const double rowHeight = metrics.height() * 1.35;
    const double swatchWidth = metrics.height() * 2.2;
    const double gap = metrics.height() * 0.5;
    const int rows = std::max(1, static_cast<int>(std::floor(rect.height() / rowHeight)));
    const int columns = static_cast<int>((entries.size() + rows - 1) / rows);
    double textWidth = 0.0;
    for (const LegendEntry& e : entries) textWidth = std::max(textWidth, metrics.horizontalAdvance(e.name));
    const double columnWidth =
        std::min(swatchWidth + gap + textWidth + gap, std::max(swatchWidth * 2, maxWidth / columns));
    if (painter) {
        painter->save();
        painter->setFont(font);
        painter->setPen(Qt::black);
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const double x = rect.left() + columnWidth * static_cast<double>(i / rows);
            const double y = rect.top() + rowHeight * static_cast<double>(i % rows);
            drawSwatch(*painter, QRectF(x, y + rowHeight * 0.2, swatchWidth, rowHeight * 0.6), entries[i]);
            const double available = columnWidth - swatchWidth - 2 * gap;
            painter->drawText(QRectF(x + swatchWidth + gap, y, available, rowHeight),
                              Qt::AlignLeft | Qt::AlignVCenter,
                              metrics.elidedText(entries[i].name, Qt::ElideRight, available));
        }
        painter->restore();
    }
    return columnWidth * columns;
}

}  // namespace spectramap::gui
