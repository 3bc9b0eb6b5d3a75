#include "mapcanvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace spectramap::gui {

namespace {
constexpr double kMargin = 12;
constexpr double kDragThresholdPx = 4;
const QColor kPatternOutline(200, 0, 160);
}  // namespace

double niceScaleLength(double maxMetres) {
    if (!(maxMetres > 0)) return 0;
    const double power = std::pow(10.0, std::floor(std::log10(maxMetres)));
    for (double step : {5.0, 2.0, 1.0})
        if (step * power <= maxMetres) return step * power;
    return power;
}

MapCanvas::MapCanvas(QWidget* parent) : QWidget(parent) {
    setObjectName("MapCanvas");
    setMouseTracking(true);
    setMinimumSize(200, 150);
    setAutoFillBackground(false);
    placeholder_ = tr("Process a flight to build the map (Map > Process Flight)");
}

void MapCanvas::setPlaceholderText(const QString& text) {
    placeholder_ = text;
    update();
}

void MapCanvas::setScene(MapScene scene) {
    scene_ = std::move(scene);
    if (selected_ && !scene_.feature(*selected_)) selected_.reset();
    if (following_ && !scene_.empty()) zoomToFit();
    update();
}

void MapCanvas::clear() {
    scene_ = MapScene{};
    selected_.reset();
    following_ = true;
    update();
}

void MapCanvas::zoomToFit() {
    if (scene_.bounds.isEmpty()) return;
    centre_ = scene_.bounds.center();
    const double w = std::max(1, width() - 2 * static_cast<int>(kMargin));
    const double h = std::max(1, height() - 2 * static_cast<int>(kMargin));
    metresPerPixel_ = std::max(scene_.bounds.width() / w, scene_.bounds.height() / h) * 1.05;
    if (!(metresPerPixel_ > 0)) metresPerPixel_ = 1;
    update();
}

void MapCanvas::zoomBy(double factor, const QPointF& about) {
    const QPointF before = toMap(about);
    metresPerPixel_ = std::clamp(metresPerPixel_ / factor, 1e-4, 1e5);
    const QPointF after = toMap(about);
    centre_ += before - after;  // keep the point under the cursor fixed
    update();
}

QTransform MapCanvas::mapToWidget() const {
    QTransform t;
    t.translate(width() / 2.0, height() / 2.0);
    t.scale(1.0 / metresPerPixel_, -1.0 / metresPerPixel_);  // northing grows upwards
    t.translate(-centre_.x(), -centre_.y());
    return t;
}

QPointF MapCanvas::toMap(const QPointF& widgetPoint) const {
    return mapToWidget().inverted().map(widgetPoint);
}

QPointF MapCanvas::toWidget(const QPointF& mapPoint) const {
    return mapToWidget().map(mapPoint);
}

void MapCanvas::selectAt(const QPointF& widgetPoint) {
    const MapSceneFeature* f = scene_.featureAt(toMap(widgetPoint));
    if (f)
        selected_ = f->id;
    else
        selected_.reset();
    emit featureSelected(f ? f->id : -1);
    update();
}

double MapCanvas::scaleBarMetres() const {
    return niceScaleLength(std::min(160.0, width() / 3.0) * metresPerPixel_);
}

double MapCanvas::gridConvergenceDeg() const {
    if (scene_.zone.zone == 0) return 0;
    double lat = 0, lon = 0, gamma = 0;
    scene_.zone.reverse({centre_.x(), centre_.y()}, lat, lon);
    scene_.zone.forward(lat, lon, &gamma);
    return gamma;
}

void MapCanvas::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(246, 246, 242));
    if (scene_.empty()) {
        painter.setPen(QColor(110, 110, 110));
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, placeholder_);
        return;
    }
    painter.setRenderHint(QPainter::Antialiasing);
    const QTransform t = mapToWidget();
    // Footprints under the features: light fill, dashed outline, frame id at the centre.
    for (const MapSceneFootprint& fp : scene_.footprints) {
        const QPolygonF screen = t.map(fp.polygon);
        painter.setPen(QPen(QColor(120, 120, 130), 1, Qt::DashLine));
        painter.setBrush(QColor(225, 228, 235, 120));
        painter.drawPolygon(screen);
    }
    drawTrack(painter, t);
    for (const MapSceneFeature& f : scene_.features) {
        QColor fill = f.colour;
        fill.setAlpha(200);
        const bool solid = f.fill == Qt::SolidPattern;
        // A patterned feature (a change between flights) stands out from the solid ones under it.
        painter.setPen(solid ? QPen(f.colour.darker(160), 0.8) : QPen(kPatternOutline, 2));
        painter.setBrush(solid ? QBrush(fill) : QBrush(f.colour.darker(150), f.fill));
        painter.drawPath(t.map(f.path));
    }
    if (selected_) {
        if (const MapSceneFeature* f = scene_.feature(*selected_)) {
            painter.setBrush(Qt::NoBrush);
            painter.setPen(QPen(QColor(255, 255, 255), 4));
            painter.drawPath(t.map(f->path));
            painter.setPen(QPen(QColor(230, 30, 30), 2));
            painter.drawPath(t.map(f->path));
        }
    }
    // Frame labels decluttered, newest first: a looped replay or overlapping frames put labels on top of
    // each other, and text drawn many times over itself turns into a smudge.
    // Labels are 60 x 18 px: two can only overlap when their centres are in the same or a neighbouring cell
    // of a 60 x 18 px grid, so each paint stays linear in the footprints (a long looped live run has
    // thousands), and labels off the screen are not considered at all.
    painter.setPen(QColor(60, 60, 70));
    constexpr double kLabelW = 60, kLabelH = 18;
    std::unordered_map<std::int64_t, std::vector<QRectF>> labelled;
    const auto cellKey = [](std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); };
    const QRectF visible = QRectF(rect()).adjusted(-kLabelW, -kLabelH, kLabelW, kLabelH);
    int drawn = 0;
    for (auto it = scene_.footprints.rbegin(); it != scene_.footprints.rend(); ++it) {
        const QPointF c = t.map(it->polygon.boundingRect().center());
        if (!visible.contains(c)) continue;
        const QRectF box(c.x() - kLabelW / 2, c.y() - kLabelH / 2, kLabelW, kLabelH);
        const auto cx = static_cast<std::int64_t>(std::floor(c.x() / kLabelW));
        const auto cy = static_cast<std::int64_t>(std::floor(c.y() / kLabelH));
        bool overlaps = false;
        for (std::int64_t dx = -1; dx <= 1 && !overlaps; ++dx)
            for (std::int64_t dy = -1; dy <= 1 && !overlaps; ++dy) {
                const auto cell = labelled.find(cellKey(cx + dx, cy + dy));
                if (cell != labelled.end())
                    overlaps = std::any_of(cell->second.begin(), cell->second.end(),
                                           [&](const QRectF& r) { return r.intersects(box); });
            }
        if (overlaps) continue;
        labelled[cellKey(cx, cy)].push_back(box);
        painter.drawText(box, Qt::AlignCenter, tr("frame %1").arg(it->frameId));
        ++drawn;
    }
    labelsDrawn_ = drawn;
    drawLegend(painter);
    drawNorthArrow(painter);
    drawScaleBar(painter);
    drawCrs(painter);
}

// The flight log's track over the footprints: a line with the take-off (filled) and the end (hollow) marked.
void MapCanvas::drawTrack(QPainter& painter, const QTransform& t) const {
    if (scene_.track.isEmpty()) return;
    const QPolygonF screen = t.map(scene_.track);
    const QColor colour(30, 90, 200);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(255, 255, 255, 200), 4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(screen);
    painter.setPen(QPen(colour, 2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPolyline(screen);
    painter.setBrush(colour);
    painter.drawEllipse(screen.front(), 5, 5);
    painter.setBrush(Qt::white);
    painter.drawEllipse(screen.back(), 4, 4);
}

void MapCanvas::drawScaleBar(QPainter& painter) const {
    const double metres = scaleBarMetres();
    if (!(metres > 0)) return;
    const double px = metres / metresPerPixel_;
    const QPointF origin(kMargin + 6, height() - kMargin - 8);
    painter.setBrush(QColor(255, 255, 255, 210));
    painter.setPen(Qt::NoPen);
    painter.drawRoundedRect(QRectF(origin.x() - 6, origin.y() - 24, px + 12, 32), 4, 4);
    painter.setPen(QPen(Qt::black, 1));
    // Two-tone bar in halves, as on printed maps.
    painter.setBrush(Qt::black);
    painter.drawRect(QRectF(origin.x(), origin.y() - 5, px / 2, 5));
    painter.setBrush(Qt::white);
    painter.drawRect(QRectF(origin.x() + px / 2, origin.y() - 5, px / 2, 5));
    const QString label = metres >= 1000 ? tr("%1 km").arg(metres / 1000) : tr("%1 m").arg(metres);
    painter.drawText(QRectF(origin.x(), origin.y() - 24, px, 16), Qt::AlignCenter, label);
}

void MapCanvas::drawNorthArrow(QPainter& painter) const {
    // Grid north is straight up; true north is turned by the convergence (grid north is gamma clockwise of
    // true north, so true north lies gamma anticlockwise of up).
    const double gammaDeg = gridConvergenceDeg();
    const QPointF centre(width() - kMargin - 22, kMargin + 30);
    painter.save();
    painter.setBrush(QColor(255, 255, 255, 210));
    painter.setPen(Qt::NoPen);
    painter.drawEllipse(centre, 24, 24);
    painter.translate(centre);
    painter.rotate(-gammaDeg);
    QPainterPath arrow;
    arrow.moveTo(0, -18);
    arrow.lineTo(7, 10);
    arrow.lineTo(0, 5);
    arrow.lineTo(-7, 10);
    arrow.closeSubpath();
    painter.setPen(QPen(Qt::black, 1));
    painter.setBrush(QColor(40, 40, 40));
    painter.drawPath(arrow);
    painter.restore();
    painter.setPen(Qt::black);
    QFont bold = painter.font();
    bold.setBold(true);
    painter.setFont(bold);
    painter.drawText(QRectF(centre.x() - 20, centre.y() + 22, 40, 16), Qt::AlignCenter, tr("N"));
    painter.setFont(font());
}

void MapCanvas::drawLegend(QPainter& painter) const {
    if (scene_.classes.empty()) return;
    const QFontMetrics metrics(font());
    const int row = metrics.height() + 4;
    int textWidth = metrics.horizontalAdvance(tr("Classes"));
    QStringList texts;
    for (const MapSceneClass& c : scene_.classes) {
        const QString text = tr("%1  (%2 m²)").arg(c.name).arg(c.areaM2, 0, 'f', 1);
        texts << text;
        textWidth = std::max(textWidth, metrics.horizontalAdvance(text));
    }
    const QRectF box(kMargin, kMargin, textWidth + 36, row * (texts.size() + 1) + 8);
    painter.setPen(QColor(180, 180, 180));
    painter.setBrush(QColor(255, 255, 255, 225));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(Qt::black);
    QFont bold = painter.font();
    bold.setBold(true);
    painter.setFont(bold);
    painter.drawText(QRectF(box.x() + 8, box.y() + 4, textWidth, row), Qt::AlignVCenter, tr("Classes"));
    painter.setFont(font());
    for (int i = 0; i < texts.size(); ++i) {
        const double y = box.y() + 4 + row * (i + 1);
        const bool solid = scene_.classes[i].fill == Qt::SolidPattern;
        painter.setPen(solid ? QPen(scene_.classes[i].colour.darker(160)) : QPen(kPatternOutline, 2));
        painter.setBrush(solid ? QBrush(scene_.classes[i].colour)
                               : QBrush(scene_.classes[i].colour.darker(150), scene_.classes[i].fill));
        painter.drawRect(QRectF(box.x() + 8, y + 3, 14, row - 8));
        painter.setPen(Qt::black);
        painter.drawText(QRectF(box.x() + 28, y, textWidth + 4, row), Qt::AlignVCenter, texts[i]);
    }
}

void MapCanvas::drawCrs(QPainter& painter) const {
    const QString text = tr("WGS 84 / UTM zone %1%2 (EPSG:%3)")
                             .arg(scene_.zone.zone)
                             .arg(scene_.zone.northernHemisphere ? "N" : "S")
                             .arg(scene_.zone.epsg());
    const QFontMetrics metrics(font());
    const QRectF box(width() - kMargin - metrics.horizontalAdvance(text) - 12,
                     height() - kMargin - metrics.height() - 6, metrics.horizontalAdvance(text) + 12,
                     metrics.height() + 6);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 210));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(QColor(50, 50, 50));
    painter.drawText(box, Qt::AlignCenter, text);
}

void MapCanvas::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0) {
        following_ = false;
        zoomBy(std::pow(1.25, steps), event->position());
    }
    event->accept();
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    pressAt_ = event->position();
    lastDrag_ = event->position();
    dragged_ = false;
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event) {
    const QPointF map = toMap(event->position());
    emit mapPointHovered(map, !scene_.empty());
    if (!pressAt_) return;
    if (!dragged_ && QLineF(*pressAt_, event->position()).length() < kDragThresholdPx) return;
    dragged_ = true;
    following_ = false;
    const QPointF delta = event->position() - lastDrag_;
    centre_ -= QPointF(delta.x() * metresPerPixel_, -delta.y() * metresPerPixel_);
    lastDrag_ = event->position();
    update();
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !pressAt_) return;
    if (!dragged_) selectAt(event->position());
    pressAt_.reset();
}

void MapCanvas::mouseDoubleClickEvent(QMouseEvent*) {
    following_ = true;
    zoomToFit();
}

void MapCanvas::leaveEvent(QEvent*) {
    emit mapPointHovered({}, false);
}

void MapCanvas::resizeEvent(QResizeEvent*) {
    if (following_) zoomToFit();
}

}  // namespace spectramap::gui
