#pragma once
// Shows an RGB image with zoom (wheel, fit) and pan (drag), and reports the image pixel under the mouse.
// For the Calibration dialog it also draws rectangles (reference panels) with the mouse and outlines them.
#include <QGraphicsView>
#include <QImage>
#include <QPainterPath>

#include <optional>
#include <vector>

class QGraphicsPixmapItem;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QGraphicsItemGroup;

namespace spectramap::gui {

class ImageView : public QGraphicsView {
    Q_OBJECT
  public:
    explicit ImageView(QWidget* parent = nullptr);
    void setImage(const QImage& image);
    const QImage& image() const { return image_; }
    // Layers drawn over the image (same size, pixel for pixel); a null image hides the layer.
    void setOverlay(const QImage& overlay);
    void setOverlayOpacity(double opacity);  // 0..1
    void setEdges(const QImage& edges);
    void setEdgesVisible(bool visible);
    const QImage& overlay() const { return overlay_; }
    double overlayOpacity() const;
    bool edgesVisible() const;
    // Region outlines in pixel-corner coordinates (pixel (x, y) covers [x, x+1] x [y, y+1]): exact ones thin
    // and white, approximated ones yellow and a little wider.
    void setPolygons(const QPainterPath& exact, const QPainterPath& approximated);
    void setPolygonsVisible(bool exact, bool approximated);
    bool exactPolygonsVisible() const;
    bool approximatedPolygonsVisible() const;
    // A ring and cross on the pixel whose spectrum is plotted (the same size at any zoom); none when empty.
    void setPickedPixel(std::optional<QPoint> pixel);
    std::optional<QPoint> pickedPixel() const { return picked_; }
    void zoomToFit();
    double zoomFactor() const;

    // Rectangle drawing: while on, a left-button drag draws a rectangle of whole pixels (no pan, no pick);
    // the release emits rectangleDrawn and ends the mode. Escape (or false) ends it without one.
    void setRectangleDrawing(bool on);
    bool isRectangleDrawing() const { return drawing_; }
    // Named rectangles in image pixels drawn over the image (the reference panels on this frame).
    struct Outline {
        QRect rect;
        QString name;
    };
    void setOutlines(const std::vector<Outline>& outlines);
    int outlineCount() const;

  signals:
    void pixelHovered(int x, int y);  // -1, -1 when outside the image
    void pixelClicked(int x, int y);
    void rectangleDrawn(const QRect& pixels);  // inside the image, at least one pixel
    void rectangleDrawingChanged(bool on);

  protected:
    void wheelEvent(QWheelEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    QPoint imagePixelAt(const QPoint& viewPos) const;
    QPoint clampedPixelAt(const QPoint& viewPos) const;  // the nearest image pixel, also from outside
    QRect dragRect(const QPoint& viewPos) const;

    QImage image_;
    QImage overlay_;
    QGraphicsPixmapItem* pixmapItem_ = nullptr;
    QGraphicsPixmapItem* overlayItem_ = nullptr;
    QGraphicsPixmapItem* edgeItem_ = nullptr;
    QGraphicsPathItem* exactItem_ = nullptr;
    QGraphicsPathItem* approxItem_ = nullptr;
    QGraphicsItem* pickMarker_ = nullptr;
    std::optional<QPoint> picked_;
    bool drawing_ = false;
    std::optional<QPoint> dragStart_;  // image pixel where the drawing drag began
    QGraphicsRectItem* rubberBand_ = nullptr;
    QGraphicsItemGroup* outlines_ = nullptr;
    int outlineCount_ = 0;
};

}  // namespace spectramap::gui
