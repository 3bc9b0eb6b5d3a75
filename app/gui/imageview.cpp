#include "imageview.h"

#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace spectramap::gui {

ImageView::ImageView(QWidget* parent) : QGraphicsView(parent) {
    setScene(new QGraphicsScene(this));
    setDragMode(QGraphicsView::ScrollHandDrag);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setMouseTracking(true);
    setBackgroundBrush(QColor(40, 40, 40));
    pixmapItem_ = scene()->addPixmap(QPixmap());
    pixmapItem_->setTransformationMode(Qt::FastTransformation);  // keep pixels crisp when zoomed in
    overlayItem_ = scene()->addPixmap(QPixmap());
    overlayItem_->setTransformationMode(Qt::FastTransformation);
    overlayItem_->setOpacity(0.5);
    overlayItem_->setZValue(1);
    edgeItem_ = scene()->addPixmap(QPixmap());
    edgeItem_->setTransformationMode(Qt::FastTransformation);
    edgeItem_->setZValue(2);
    edgeItem_->setVisible(false);
    QPen exactPen(QColor(255, 255, 255, 220), 1);
    exactPen.setCosmetic(true);  // one screen pixel wide at any zoom
    exactItem_ = scene()->addPath(QPainterPath(), exactPen);
    exactItem_->setZValue(3);
    exactItem_->setVisible(false);
    QPen approxPen(QColor(255, 215, 0), 1.5);
    approxPen.setCosmetic(true);
    approxItem_ = scene()->addPath(QPainterPath(), approxPen);
    approxItem_->setZValue(4);
    // Dark under light: the marker shows on bright and dark pixels alike.
    QPainterPath ring;
    ring.addEllipse(QPointF(0, 0), 7, 7);
    ring.moveTo(-12, 0);
    ring.lineTo(-3, 0);
    ring.moveTo(3, 0);
    ring.lineTo(12, 0);
    ring.moveTo(0, -12);
    ring.lineTo(0, -3);
    ring.moveTo(0, 3);
    ring.lineTo(0, 12);
    auto* marker = scene()->addPath(ring, QPen(QColor(0, 0, 0, 200), 4));
    auto* light = new QGraphicsPathItem(ring, marker);
    light->setPen(QPen(QColor(255, 255, 255), 1.5));
    marker->setFlag(QGraphicsItem::ItemIgnoresTransformations);  // screen-sized at any zoom
    marker->setZValue(5);
    marker->setVisible(false);
    pickMarker_ = marker;
}

void ImageView::setPickedPixel(std::optional<QPoint> pixel) {
    picked_ = pixel;
    pickMarker_->setVisible(pixel.has_value());
    if (pixel) pickMarker_->setPos(pixel->x() + 0.5, pixel->y() + 0.5);  // the pixel's centre
}

void ImageView::setPolygons(const QPainterPath& exact, const QPainterPath& approximated) {
    exactItem_->setPath(exact);
    approxItem_->setPath(approximated);
}

void ImageView::setPolygonsVisible(bool exact, bool approximated) {
    exactItem_->setVisible(exact);
    approxItem_->setVisible(approximated);
}

bool ImageView::exactPolygonsVisible() const {
    return exactItem_->isVisible();
}

bool ImageView::approximatedPolygonsVisible() const {
    return approxItem_->isVisible();
}

void ImageView::setOverlay(const QImage& overlay) {
    overlay_ = overlay;
    overlayItem_->setPixmap(overlay.isNull() ? QPixmap() : QPixmap::fromImage(overlay));
}

void ImageView::setOverlayOpacity(double opacity) {
    overlayItem_->setOpacity(std::clamp(opacity, 0.0, 1.0));
}

double ImageView::overlayOpacity() const {
    return overlayItem_->opacity();
}

void ImageView::setEdges(const QImage& edges) {
    edgeItem_->setPixmap(edges.isNull() ? QPixmap() : QPixmap::fromImage(edges));
}

void ImageView::setEdgesVisible(bool visible) {
    edgeItem_->setVisible(visible);
}

bool ImageView::edgesVisible() const {
    return edgeItem_->isVisible();
}

void ImageView::setImage(const QImage& image) {
    const bool firstImage = image_.isNull() || image_.size() != image.size();
    image_ = image;
    pixmapItem_->setPixmap(QPixmap::fromImage(image));
    scene()->setSceneRect(pixmapItem_->boundingRect());
    if (firstImage) zoomToFit();
}

void ImageView::zoomToFit() {
    if (!image_.isNull()) fitInView(pixmapItem_, Qt::KeepAspectRatio);
}

double ImageView::zoomFactor() const {
    return transform().m11();
}

void ImageView::wheelEvent(QWheelEvent* event) {
    const double factor = event->angleDelta().y() > 0 ? 1.25 : 0.8;
    scale(factor, factor);
}

QPoint ImageView::imagePixelAt(const QPoint& viewPos) const {
    const QPointF scenePos = mapToScene(viewPos);
    const int x = static_cast<int>(std::floor(scenePos.x()));
    const int y = static_cast<int>(std::floor(scenePos.y()));
    if (image_.isNull() || x < 0 || y < 0 || x >= image_.width() || y >= image_.height()) return {-1, -1};
    return {x, y};
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pixel = imagePixelAt(event->pos());
    emit pixelHovered(pixel.x(), pixel.y());
    QGraphicsView::mouseMoveEvent(event);
}

void ImageView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        const QPoint pixel = imagePixelAt(event->pos());
        if (pixel.x() >= 0) emit pixelClicked(pixel.x(), pixel.y());
    }
    QGraphicsView::mousePressEvent(event);
}

}  // namespace spectramap::gui
