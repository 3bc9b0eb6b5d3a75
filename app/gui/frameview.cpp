#include "frameview.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>

#include <algorithm>

#include "backgroundjob.h"
#include "classificationpanel.h"
#include "cube/falsergb.h"
#include "geo/cameramodel.h"
#include "imageview.h"
#include "labeloverlay.h"
#include "plugin/pluginregistry.h"
#include "spectral/cubespectrum.h"
#include "spectrumplot.h"
#include "workspace.h"

namespace spectramap::gui {

FrameView::FrameView(Workspace* workspace, std::shared_ptr<const PluginRegistry> registry,
                     ImageView* imageView, SpectrumPlot* plot, ClassificationPanel* panel,
                     std::array<QDoubleSpinBox*, 3> rgbSpins, std::function<bool()> isLive, QObject* parent)
    : QObject(parent),
      workspace_(workspace),
      registry_(std::move(registry)),
      imageView_(imageView),
      spectrumPlot_(plot),
      classificationPanel_(panel),
      rgbSpins_(rgbSpins),
      isLive_(std::move(isLive)) {
    classifyJob_ = new BackgroundJob(this);
    classifyJob_->setDetachOnDestroy(true);  // the run owns its cube, library and registry
    connect(imageView_, &ImageView::pixelClicked, this, &FrameView::showPixel);
    connect(classifyJob_, &BackgroundJob::started, this,
            [this] { classificationPanel_->setStatus(tr("Classifying...")); });
    connect(classificationPanel_, &ClassificationPanel::runRequested, this, &FrameView::runClassification);
    connect(classificationPanel_, &ClassificationPanel::opacityChanged, imageView_,
            &ImageView::setOverlayOpacity);
    connect(classificationPanel_, &ClassificationPanel::edgesToggled, imageView_,
            &ImageView::setEdgesVisible);
    connect(classificationPanel_, &ClassificationPanel::polygonsToggled, this, &FrameView::updatePolygons);
    imageView_->setOverlayOpacity(classificationPanel_->overlayOpacity());
    connect(workspace_, &Workspace::calibrationChanged, this, &FrameView::calibrationChanged);
}

// Applied or replaced: the plot and the classification of the shown frame follow at once.
void FrameView::calibrationChanged() {
    updatePlotCalibration();
    if (const auto picked = workspace_->pickedPixel()) showPixel(picked->x(), picked->y());
    classificationPanel_->scheduleRun();
}

void FrameView::updatePlotCalibration() {
    const StoredCalibration* stored = workspace_->calibration();
    const std::shared_ptr<const Cube>& cube = workspace_->cube();
    if (stored && cube && workspace_->currentFrame() && stored->calibration.bands() == cube->bands())
        spectrumPlot_->setCalibration(cube->metadata().wavelengthsNm, stored->calibration.gain);
    else
        spectrumPlot_->clearCalibration();
}

void FrameView::showLiveFrame(std::shared_ptr<const Cube> cube, const QImage& rgb, const QImage& overlay,
                              int frameId) {
    workspace_->setLiveCube(std::move(cube), frameId);
    imageView_->setImage(rgb);
    imageView_->setOverlay(overlay);
    imageView_->setEdges({});
    imageView_->setPolygons({}, {});
    classificationPanel_->setStatus(tr("Live: frame %1").arg(frameId));
}

void FrameView::libraryChanged() {
    refreshLibraryCurves();
    classificationPanel_->setLegend(workspace_->library(), workspace_->classification()
                                                               ? &workspace_->classification()->result
                                                               : nullptr);
    updateOverlay();  // colours may have changed
    classificationPanel_->scheduleRun();
}

// The raw cube rendered: each channel is stretched between its own percentiles, which a calibration (an
// increasing affine map per band) carries along, so the calibrated frame's false RGB is this very image.
void FrameView::renderFrameImage() {
    const std::shared_ptr<const Cube>& cube = workspace_->cube();
    if (!cube) return;
    FalseRgbOptions options;
    for (int c = 0; c < 3; ++c) options.wavelengthsNm[c] = rgbSpins_[c]->value();
    const RgbImage rgb = renderFalseRgb(*cube, options);
    rgbBands_ = rgb.bands;
    imageView_->setImage(LabelOverlay::rgbImage(rgb));
    QStringList tips;
    const auto& wavelengths = cube->metadata().wavelengthsNm;
    for (int c = 0; c < 3; ++c) {
        const QString at = rgb.bands[c] < static_cast<int>(wavelengths.size())
                               ? tr("%1 nm").arg(wavelengths[rgb.bands[c]], 0, 'f', 1)
                               : tr("no wavelength");
        rgbSpins_[c]->setToolTip(tr("Nearest band: %1 (%2)").arg(rgb.bands[c] + 1).arg(at));
    }
}

void FrameView::setRgbWavelengths(double redNm, double greenNm, double blueNm) {
    const std::array<double, 3> values{redNm, greenNm, blueNm};
    for (int c = 0; c < 3; ++c) {
        const QSignalBlocker blocker(rgbSpins_[c]);
        rgbSpins_[c]->setValue(values[c]);
    }
    QSettings().setValue("view/rgbNm", QVariantList{redNm, greenNm, blueNm});
    renderFrameImage();
}

void FrameView::showCube(std::shared_ptr<const Cube> cube, const QString& title, const QString& path,
                         int frameId) {
    workspace_->setCube(std::move(cube), path, title, frameId);
    const Cube& shown = *workspace_->cube();
    renderFrameImage();
    imageView_->setPickedPixel(std::nullopt);
    spectrumPlot_->setShownCube(title, shown);  // the last frame's pick goes; pins stay, named by frame
    updatePlotCalibration();
    emit pixelPicked(false);
    spectrumPlot_->setClassMeans({});
    imageView_->setOverlay({});
    imageView_->setEdges({});
    imageView_->setPolygons({}, {});
    updateFrameGeometry();
    showBandsOfCube();
    emit statusMessage(
        tr("%1: %2 x %3 px, %4 bands").arg(title).arg(shown.width()).arg(shown.height()).arg(shown.bands()));
    classificationPanel_->scheduleRun();
}

// The Bands tab lists the shown cube's bands left out: from the workspace's mask, found once per cube.
void FrameView::showBandsOfCube() {
    try {
        classificationPanel_->setShownCube(workspace_->cube(), workspace_->dataBands(), {});
    } catch (const std::exception& e) {
        classificationPanel_->setShownCube(workspace_->cube(), std::nullopt,
                                           QString::fromStdString(e.what()));
    }
}

void FrameView::refreshLibraryCurves() {
    std::vector<SpectrumPlot::Curve> references;
    for (const SpectralClass& cls : workspace_->library().classes()) {
        if (!cls.spectra.empty()) {
            SpectrumPlot::Curve curve;
            curve.name = QString::fromStdString(cls.name);
            curve.wavelengthsNm = cls.spectra.front().wavelengthsNm;
            curve.values = cls.spectra.front().values;
            curve.colour = toQColor(cls.colour);
            references.push_back(std::move(curve));
        }
    }
    spectrumPlot_->setReferences(std::move(references));
}

void FrameView::runClassification() {
    const std::shared_ptr<const Cube>& cube = workspace_->cube();
    if (!cube || isLive_()) return;  // live frames come classified by the live run
    if (workspace_->library().empty()) {
        classificationPanel_->setStatus(tr("Open or build a library to classify"));
        return;
    }
    const ClassificationSettings settings = classificationPanel_->settings();
    if (settings.pipeline.classify.classifierId.empty()) return;
    ClassificationRequest request;
    request.cube = cube;
    request.library = workspace_->library();
    request.classify = settings.pipeline.classify;
    request.vectorize = true;
    request.segment = settings.pipeline.segment;
    try {
        request.dataBands = workspace_->dataBands();
    } catch (const std::exception&) {
        // The classification says why (its own mask is refused the same way).
    }
    try {
        request.calibration = workspace_->shownCalibration();
    } catch (const std::exception& e) {
        workspace_->setClassification(std::nullopt);
        imageView_->setOverlay({});
        imageView_->setEdges({});
        classificationPanel_->setStatus(
            tr("Classification failed: %1").arg(QString::fromStdString(e.what())));
        emit classificationUpdated();
        return;
    }
    try {
        if (const FlightFrame* frame = workspace_->currentFrame()) {
            const CameraModel camera =
                CameraModel::fromFlight(workspace_->flight()->camera, frame->pose.fovDeg);
            request.geometry = FrameGeometry{cube->width(), cube->height(), frame->pose.heightAglM,
                                             camera.fovXDeg, camera.fovYDeg};
        } else {
            request.geometry =
                FrameGeometry::square(cube->width(), cube->height(), settings.heightAglM, settings.fovDeg);
        }
        request.geometry->validate();
    } catch (const std::exception& e) {
        request.geometry.reset();  // no area filter for a frame without a usable geometry
        classificationPanel_->setStatus(tr("No area filter: %1").arg(QString::fromStdString(e.what())));
    }
    // A newer request supersedes the running one: only the newest result is shown.
    classifyJob_->start(
        [registry = registry_, request = std::move(request)](JobContext& context) {
            return classifyFrame(*registry, request, &context.feedback());
        },
        [this](const ClassificationOutcome& outcome) { applyClassification(outcome); });
}

void FrameView::applyClassification(const ClassificationOutcome& outcome) {
    if (outcome.cube != workspace_->cube()) return;  // a result for a frame no longer shown
    if (!outcome.error.empty()) {
        workspace_->setClassification(std::nullopt);
        spectrumPlot_->setClassMeans({});
        imageView_->setOverlay({});
        imageView_->setEdges({});
        classificationPanel_->setStatus(
            tr("Classification failed: %1").arg(QString::fromStdString(outcome.error)));
        classificationPanel_->setLegend(workspace_->library());
        emit classificationUpdated();
        return;
    }
    // Refused when it is stale (classified before the frame's calibration changed): the newer run shows.
    if (!workspace_->setClassification(outcome)) return;
    updateOverlay();
    std::vector<SpectrumPlot::Curve> means;
    for (const auto& [label, mean] : outcome.classMeans) {
        const SpectralClass* cls = workspace_->library().findById(label);
        SpectrumPlot::Curve curve;
        curve.name = tr("Mean %1 (%2 px)")
                         .arg(cls ? QString::fromStdString(cls->name) : QString::number(label))
                         .arg(outcome.classPixelCounts.at(label));
        curve.wavelengthsNm = outcome.cube->metadata().wavelengthsNm;
        curve.values = mean;
        curve.colour = cls ? toQColor(cls->colour) : QColor(Qt::gray);
        means.push_back(std::move(curve));
    }
    spectrumPlot_->setClassMeans(std::move(means));
    const auto& labels = outcome.result.labels;
    const auto unknown = std::count(labels.begin(), labels.end(), std::uint16_t{0});
    classificationPanel_->setLegend(workspace_->library(), &workspace_->classification()->result);
    QString status = tr("%1: %2 of %3 pixels unknown")
                         .arg(classificationPanel_->classifierCombo()->currentText())
                         .arg(unknown)
                         .arg(labels.size());
    const PolygonSummary& p = outcome.polygons;
    status += tr("; %1 regions (%2 absorbed), %3 vertices")
                  .arg(p.regions)
                  .arg(p.regionsAbsorbed)
                  .arg(p.verticesExact);
    if (!outcome.approximatedPolygons.empty())
        status += tr(" -> %1 after approximation").arg(p.verticesApproximated);
    classificationPanel_->setStatus(status);
    emit classificationUpdated();
}

void FrameView::updateOverlay() {
    const ClassificationOutcome* shown = workspace_->classification();
    if (!shown) return;
    const ClassificationResult& r = shown->result;
    imageView_->setOverlay(LabelOverlay::labelImage(r.labels, r.width, r.height,
                                                    LabelOverlay::classColours(workspace_->library())));
    imageView_->setEdges(LabelOverlay::edgeImage(shown->edges, r.width, r.height));
    imageView_->setEdgesVisible(classificationPanel_->edgesShown());
    imageView_->setPolygons(LabelOverlay::polygonPath(shown->exactPolygons),
                            LabelOverlay::polygonPath(shown->approximatedPolygons));
    updatePolygons();
}

void FrameView::updatePolygons() {
    imageView_->setPolygonsVisible(classificationPanel_->exactPolygonsShown(),
                                   classificationPanel_->approximatedPolygonsShown());
}

void FrameView::showPixel(int x, int y) {
    if (!workspace_->setPickedPixel(QPoint(x, y))) return;
    const Cube& cube = *workspace_->cube();
    imageView_->setPickedPixel(QPoint(x, y));
    emit pixelPicked(true);
    const QString name = tr("Pixel x=%1 y=%2").arg(x).arg(y);
    std::vector<double> raw = cube.spectrumAsDouble(x, y);
    try {
        // A gap where the cube has no data: EnMAP's -32768 in its empty bands would set the value axis.
        raw = withLeftOutBandsAsNan(std::move(raw), workspace_->dataBands());
    } catch (const std::exception& e) {
        emit statusMessage(QString::fromStdString(e.what()));
    }
    std::optional<BandAffine> calibration;
    try {
        calibration = workspace_->shownCalibration();
    } catch (const std::exception& e) {
        emit statusMessage(tr("Not calibrated: %1").arg(QString::fromStdString(e.what())));
    }
    // Side by side on a calibrated frame: reflectance (what is classified) and the raw counts it came from.
    if (calibration)
        spectrumPlot_->setPixelSpectrum(name, cube.metadata().wavelengthsNm, calibration->applied(raw), raw);
    else
        spectrumPlot_->setPixelSpectrum(name, cube.metadata().wavelengthsNm, raw);
}

void FrameView::updateFrameGeometry() {
    std::optional<double> height, fov;
    if (const FlightFrame* f = workspace_->currentFrame()) {
        height = f->pose.heightAglM;
        fov = f->pose.fovDeg > 0 ? f->pose.fovDeg : workspace_->flight()->camera.fovDeg;
    }
    classificationPanel_->setFrameGeometry(height, fov);
}

}  // namespace spectramap::gui
