#pragma once
// The Frame tab's presentation of the Workspace: the shown cube in false RGB, the picked pixel's spectrum,
// the library's curves, and the shown frame's classification (run off the GUI thread on a BackgroundJob,
// newest request only) as overlay, edges, polygons, class means and legend. A frame of a calibrated flight is
// classified calibrated (its frame's affine map, as a flight run does) and its pixels plotted raw and
// calibrated.
#include <QImage>
#include <QObject>
#include <QString>

#include <array>
#include <functional>
#include <memory>

#include "frameclassification.h"

class QDoubleSpinBox;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class BackgroundJob;
class ClassificationPanel;
class ImageView;
class SpectrumPlot;
class Workspace;

class FrameView : public QObject {
    Q_OBJECT
  public:
    // isLive: whether a live run goes (its frames come classified, and the frame view is its).
    FrameView(Workspace* workspace, std::shared_ptr<const PluginRegistry> registry, ImageView* imageView,
              SpectrumPlot* plot, ClassificationPanel* panel, std::array<QDoubleSpinBox*, 3> rgbSpins,
              std::function<bool()> isLive, QObject* parent = nullptr);

    // Shows a cube just read (the workspace's new shown cube) and classifies it.
    void showCube(std::shared_ptr<const Cube> cube, const QString& title, const QString& path, int frameId);
    // A frame the live run mapped: it becomes the shown cube (a pixel picked on it can become a class).
    void showLiveFrame(std::shared_ptr<const Cube> cube, const QImage& rgb, const QImage& overlay, int frameId);
    void showPixel(int x, int y);
    void libraryChanged();  // curves, legend, colours, and a new classification
    void setRgbWavelengths(double redNm, double greenNm, double blueNm);
    std::array<int, 3> rgbBands() const { return rgbBands_; }
    BackgroundJob* classifyJob() const { return classifyJob_; }

  signals:
    void statusMessage(const QString& text);
    void pixelPicked(bool picked);
    void classificationUpdated();

  private:
    void showBandsOfCube();
    void renderFrameImage();
    void refreshLibraryCurves();
    void runClassification();
    void applyClassification(const ClassificationOutcome& outcome);
    void updateOverlay();
    void updatePolygons();
    void updateFrameGeometry();
    void calibrationChanged();
    void updatePlotCalibration();

    Workspace* workspace_;
    std::shared_ptr<const PluginRegistry> registry_;
    ImageView* imageView_;
    SpectrumPlot* spectrumPlot_;
    ClassificationPanel* classificationPanel_;
    std::array<QDoubleSpinBox*, 3> rgbSpins_;
    std::function<bool()> isLive_;
    BackgroundJob* classifyJob_ = nullptr;
    std::array<int, 3> rgbBands_{};
};

}  // namespace spectramap::gui
