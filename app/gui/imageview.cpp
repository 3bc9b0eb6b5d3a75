#include "imageview.h"

#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QKeyEvent>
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
    QPen bandPen(QColor(0, 220, 255), 2, Qt::DashLine);
    bandPen.setCosmetic(true);
    rubberBand_ = scene()->addRect(QRectF(), bandPen);
    rubberBand_->setZValue(7);
    rubberBand_->setVisible(false);
    outlines_ = scene()->createItemGroup({});
    outlines_->setZValue(6);
}

void ImageView::setRectangleDrawing(bool on) {
    if (drawing_ == on) return;
    drawing_ = on;
    dragStart_.reset();
    rubberBand_->setVisible(false);
    setDragMode(on ? QGraphicsView::NoDrag : QGraphicsView::ScrollHandDrag);
    viewport()->setCursor(on ? Qt::CrossCursor : Qt::OpenHandCursor);
    if (on) setFocus();
    emit rectangleDrawingChanged(on);
}

void ImageView::setOutlines(const std::vector<Outline>& outlines) {
    for (QGraphicsItem* item : outlines_->childItems()) {
        outlines_->removeFromGroup(item);
        delete item;
    }
    // Dark under light, as the pick marker: the outline shows on a white panel and on dark ground.
    QPen dark(QColor(0, 0, 0, 200), 3);
    dark.setCosmetic(true);
    QPen light(QColor(0, 220, 255), 1.5);
    light.setCosmetic(true);
    outlineCount_ = static_cast<int>(outlines.size());
    for (const Outline& o : outlines) {
        const QRectF r(o.rect);
        outlines_->addToGroup(scene()->addRect(r, dark));
        outlines_->addToGroup(scene()->addRect(r, light));
        // The name on a dark plate under the rectangle, screen-sized: readable at any zoom, on any ground.
        auto* plate = new QGraphicsRectItem;
        plate->setPen(Qt::NoPen);
        plate->setBrush(QColor(0, 0, 0, 170));
        plate->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        plate->setPos(r.left(), r.bottom());
        auto* label = new QGraphicsSimpleTextItem(o.name, plate);
        label->setBrush(Qt::white);
        label->setPos(3, 1);
        plate->setRect(label->boundingRect().adjusted(0, 0, 6, 2));
        scene()->addItem(plate);
        outlines_->addToGroup(plate);
    }
}

int ImageView::outlineCount() const {
    return outlineCount_;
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

QPoint ImageView::clampedPixelAt(const QPoint& viewPos) const {
    const QPointF scenePos = mapToScene(viewPos);
    return {std::clamp(static_cast<int>(std::floor(scenePos.x())), 0, std::max(0, image_.width() - 1)),
            std::clamp(static_cast<int>(std::floor(scenePos.y())), 0, std::max(0, image_.height() - 1))};
}

// Whole pixels from the drag's first pixel to the one under viewPos, both included.
QRect ImageView::dragRect(const QPoint& viewPos) const {
    const QPoint end = clampedPixelAt(viewPos);
    return QRect(*dragStart_, end).normalized();
}

void ImageView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pixel = imagePixelAt(event->pos());
    emit pixelHovered(pixel.x(), pixel.y());
    if (drawing_ && dragStart_) {
        rubberBand_->setRect(QRectF(dragRect(event->pos())));
        rubberBand_->setVisible(true);
    }
    QGraphicsView::mouseMoveEvent(event);
}

void ImageView::mousePressEvent(QMouseEvent* event) {
    if (drawing_) {
        const QPoint pixel = imagePixelAt(event->pos());
        if (event->button() == Qt::LeftButton && pixel.x() >= 0) {
            dragStart_ = pixel;
            rubberBand_->setRect(QRectF(QRect(pixel, QSize(1, 1))));
            rubberBand_->setVisible(true);
        }
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        const QPoint pixel = imagePixelAt(event->pos());
        if (pixel.x() >= 0) emit pixelClicked(pixel.x(), pixel.y());
    }
    QGraphicsView::mousePressEvent(event);
}

void ImageView::mouseReleaseEvent(QMouseEvent* event) {
    if (drawing_) {
        if (event->button() == Qt::LeftButton && dragStart_) {
            const QRect rect = dragRect(event->pos());
            setRectangleDrawing(false);
            emit rectangleDrawn(rect);
        }
        event->accept();
        return;
    }
    QGraphicsView::mouseReleaseEvent(event);
}

void ImageView::keyPressEvent(QKeyEvent* event) {
    if (drawing_ && event->key() == Qt::Key_Escape) {
        setRectangleDrawing(false);
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

}  // namespace spectramap::gui
