#pragma once
// The georeferenced map canvas: frame footprints and stitched class polygons in the map CRS (UTM, north up
// on the grid), with pan (drag), zoom (wheel, about the cursor), a scale bar, a north arrow that shows true
// north (the grid's meridian convergence), a class legend and the CRS. Clicking a feature selects it.
#include <QWidget>

#include <optional>

#include "mapscene.h"

namespace spectramap::gui {

class MapCanvas : public QWidget {
    Q_OBJECT
  public:
    explicit MapCanvas(QWidget* parent = nullptr);

    // Replaces what is shown. Until the user pans or zooms, each new scene is zoomed to fit (the whole map
    // stays in view while it grows); after that the user's view is kept. clear() starts following again.
    void setScene(MapScene scene);
    void clear();
    const MapScene& scene() const { return scene_; }

    void zoomToFit();
    void zoomBy(double factor, const QPointF& aboutWidgetPoint);
    double metresPerPixel() const { return metresPerPixel_; }
    QPointF toMap(const QPointF& widgetPoint) const;
    QPointF toWidget(const QPointF& mapPoint) const;

    std::optional<int> selectedFeature() const { return selected_; }
    // Selects the feature under a widget point (none when there is none); emits featureSelected.
    void selectAt(const QPointF& widgetPoint);

    // The scale bar's length on the ground (metres) and on screen (pixels), as last drawn.
    double scaleBarMetres() const;
    // Frame labels drawn at the last paint (overlapping ones are left out, the newest frame's kept).
    int frameLabelsDrawn() const { return labelsDrawn_; }

    QSize sizeHint() const override { return {640, 480}; }
    // What an empty canvas says (default: how to build a map).
    void setPlaceholderText(const QString& text);

  signals:
    void featureSelected(int featureId);  // -1: selection cleared
    void mapPointHovered(QPointF mapPoint, bool inside);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    int labelsDrawn_ = 0;
    QTransform mapToWidget() const;
    void drawScaleBar(QPainter& painter) const;
    void drawNorthArrow(QPainter& painter) const;
    void drawLegend(QPainter& painter) const;
    void drawCrs(QPainter& painter) const;
    void drawTrack(QPainter& painter, const QTransform& t) const;
    double gridConvergenceDeg() const;

    MapScene scene_;
    QString placeholder_;
    QPointF centre_;  // map coordinates at the widget centre
    double metresPerPixel_ = 1.0;
    bool following_ = true;  // fit each new scene until the user moves the view
    std::optional<int> selected_;
    std::optional<QPointF> pressAt_;
    QPointF lastDrag_;
    bool dragged_ = false;
};

// A "nice" length for a scale bar: 1, 2 or 5 times a power of ten, at most maxMetres.
double niceScaleLength(double maxMetres);

}  // namespace spectramap::gui
