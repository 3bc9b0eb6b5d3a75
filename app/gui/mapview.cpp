#include "mapview.h"

#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QProgressDialog>
#include <QTableWidget>

#include <cmath>

#include "backgroundjob.h"
#include "export/mapexport.h"
#include "mapcanvas.h"
#include "plugin/pluginregistry.h"
#include "workspace.h"

namespace spectramap::gui {

MapView::MapView(Workspace* workspace, std::shared_ptr<const PluginRegistry> registry, MapCanvas* canvas,
                 QTableWidget* featureTable, QLabel* positionLabel, QWidget* window,
                 std::function<bool()> dialogsEnabled)
    : QObject(window),
      workspace_(workspace),
      registry_(std::move(registry)),
      mapCanvas_(canvas),
      featureTable_(featureTable),
      geoLabel_(positionLabel),
      window_(window),
      dialogsEnabled_(std::move(dialogsEnabled)) {
    flightJob_ = new BackgroundJob(this);  // waits for the run at the end: it calls back into this view
    liveJob_ = new LiveJob(registry_, this);
    connect(mapCanvas_, &MapCanvas::featureSelected, this, &MapView::showFeature);
    connect(mapCanvas_, &MapCanvas::mapPointHovered, this, &MapView::showMapPosition);
    connect(liveJob_, &LiveJob::mapGrown, this, [this](const MapScene& scene) {
        if (liveJob_->isRunning()) mapCanvas_->setScene(scene);
    });
    connect(liveJob_, &LiveJob::frameDone, this,
            [this](qint64 received, qint64 processed, qint64 dropped, double latencyMs) {
                if (!liveJob_->isRunning()) return;
                emit statusMessage(tr("Live: %1 received, %2 processed, %3 dropped; last latency %4 ms")
                                       .arg(received)
                                       .arg(processed)
                                       .arg(dropped)
                                       .arg(latencyMs, 0, 'f', 0));
            });
    connect(liveJob_, &LiveJob::finished, this, &MapView::liveDone);
}

void MapView::clear() {
    mapCanvas_->clear();
    framesShown_ = 0;
    featureTable_->setRowCount(0);
}

void MapView::showMap(const SemanticMap& map) {
    clear();
    mapCanvas_->setScene(MapScene::fromMap(map));
}

void MapView::processFlight(FlightJobRequest request, const std::string& classifierId) {
    runClassifierId_ = classifierId;
    const int frames = static_cast<int>(request.flight.frames.size());
    clear();
    delete progressDialog_;
    progressDialog_ = new QProgressDialog(tr("Processing the flight..."), tr("Cancel"), 0, frames, window_);
    progressDialog_->setWindowTitle(tr("Process Flight"));
    // Not modal: a modal QProgressDialog runs the event loop inside setValue(), so the run's end could be
    // handled in the middle of a progress update, which then overwrote the final status. The map can be
    // looked at while it grows; what would conflict with the run (Process Flight, Open Flight) is refused.
    progressDialog_->setWindowModality(Qt::NonModal);
    progressDialog_->setMinimumDuration(0);
    progressDialog_->setAutoClose(false);
    progressDialog_->setAutoReset(false);
    connect(progressDialog_, &QProgressDialog::canceled, this, &MapView::cancelProcessing);
    progressDialog_->setValue(0);
    cancelRequested_ = false;
    // Progress is handed over only while the run is current; after a cancel it no longer moves the dialog.
    FlightJobProgress progress;
    progress.frameStarted = [this](int index, int total, int frameId) {
        if (cancelRequested_ || !progressDialog_) return;
        progressDialog_->setMaximum(total);
        progressDialog_->setLabelText(
            tr("Processing frame %1 (%2 of %3)...").arg(frameId).arg(index + 1).arg(total));
        progressDialog_->setValue(index);
    };
    progress.frameDone = [this](int index, int total, const MapScene& scene) {
        mapCanvas_->setScene(scene);
        framesShown_ = static_cast<std::size_t>(index) + 1;
        if (cancelRequested_) return;
        emit statusMessage(tr("Processed %1 of %2 frames").arg(index + 1).arg(total));
        if (progressDialog_) progressDialog_->setValue(index + 1);
    };
    flightJob_->start(
        [registry = registry_, request = std::move(request), progress](JobContext& context) {
            return runFlightJob(request, *registry, context, progress);
        },
        [this](std::shared_ptr<const ProcessResult> result) { processingDone(std::move(result), QString()); },
        [this](const QString& error) { processingDone(nullptr, error); });
    emit runningChanged(true);
    emit statusMessage(tr("Processing %n frame(s)...", nullptr, frames));
}

void MapView::cancelProcessing() {
    if (!isProcessing()) return;
    cancelRequested_ = true;
    flightJob_->cancel();  // the pipeline stops at its next stage boundary
    emit statusMessage(tr("Canceling: the frames done so far stay in the map..."));
    if (progressDialog_) progressDialog_->setLabelText(tr("Canceling..."));
}

bool MapView::isProcessing() const {
    return flightJob_->isRunning();
}

void MapView::processingDone(std::shared_ptr<const ProcessResult> result, const QString& error) {
    cancelRequested_ = false;
    if (result) workspace_->setMap(result, runClassifierId_);
    if (progressDialog_) {
        progressDialog_->hide();
        progressDialog_->deleteLater();
        progressDialog_ = nullptr;
    }
    const bool canceled = result && result->canceled;
    result = workspace_->mapResult();
    emit runningChanged(false);
    if (!error.isEmpty()) {
        emit errorReported(tr("Processing failed"), error);
    } else if (result) {
        // processFlight reports the map after every frame it keeps, so the last frameDone scene is the final
        // map; rebuild it here only when that scene was not shown (no frame done before a cancel, or a late
        // signal dropped).
        if (framesShown_ != result->frames.size()) mapCanvas_->setScene(MapScene::fromMap(result->map));
        QString message =
            canceled ? tr("Canceled after %n frame(s)", nullptr, static_cast<int>(result->frames.size()))
                     : tr("Processed %n frame(s)", nullptr, static_cast<int>(result->frames.size()));
        message += tr(": %1 features, %2 ms")
                       .arg(result->map.features().size())
                       .arg(result->times.totalMs, 0, 'f', 0);
        if (result->failedFrames() > 0) {
            QStringList failures;
            for (const FrameOutcome& f : result->frames)
                if (!f.ok) failures << QString::fromStdString(f.error);
            emit errorReported(tr("Some frames failed"),
                               tr("%n frame(s) could not be processed:\n", nullptr, result->failedFrames()) +
                                   failures.join("\n"));
        }
        emit statusMessage(message);
    }
    emit processingFinished(canceled, error);
}

void MapView::startLive(LiveJobRequest request, const std::string& classifierId) {
    runClassifierId_ = classifierId;
    const QString sourceId = QString::fromStdString(request.sourceId);
    clear();
    liveJob_->start(std::move(request));
    emit runningChanged(true);
    emit statusMessage(tr("Live: waiting for frames from %1...").arg(sourceId));
}

void MapView::stopLive() {
    liveJob_->stop();
}

bool MapView::isLive() const {
    return liveJob_->isRunning();
}

void MapView::liveDone(const QString& error) {
    const LiveStats& stats = liveJob_->lastStats();
    if (const auto result = liveJob_->result(); result && error.isEmpty()) {
        workspace_->setMap(result, runClassifierId_);  // the live map is the one to export and autosave
        mapCanvas_->setScene(MapScene::fromMap(result->map));
    }
    emit runningChanged(false);
    if (!error.isEmpty()) {
        emit errorReported(tr("Live mapping failed"), error);
    } else {
        emit statusMessage(
            tr("Live run ended: %1 received, %2 processed, %3 dropped, %7 failed; latency median %4 ms, "
               "p95 %5 ms; %6 Hz")
                .arg(stats.received)
                .arg(stats.processed)
                .arg(stats.dropped)
                .arg(stats.latencyMsMedian, 0, 'f', 0)
                .arg(stats.latencyMsP95, 0, 'f', 0)
                .arg(stats.rateHz, 0, 'f', 2)
                .arg(stats.failed));
    }
    emit liveFinished(error);
}

bool MapView::maybeKeepMap() {
    if (!workspace_->isMapUnexported() || !dialogsEnabled_()) return true;
    const auto result = workspace_->mapResult();
    if (!result) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unexported map"),
                    tr("The processed map (%n feature(s)) has not been exported. Export it first?", nullptr,
                       static_cast<int>(result->map.features().size())),
                    QMessageBox::Discard | QMessageBox::Cancel, window_);
    QPushButton* exportButton = box.addButton(tr("&Export..."), QMessageBox::AcceptRole);
    box.setDefaultButton(exportButton);
    box.setInformativeText(tr("An autosave keeps it only until Spectramap closes cleanly."));
    box.exec();
    if (box.clickedButton() == exportButton) return exportWithDialog();
    return box.standardButton(box.clickedButton()) == QMessageBox::Discard;
}

bool MapView::exportWithDialog() {
    const QString dir =
        workspace_->flight() ? QString::fromStdString(workspace_->flight()->file.parent_path().string())
                             : QDir::homePath();
    if (auto choice = ExportDialog::ask(dir, QStringLiteral("map"), window_)) return exportMap(*choice);
    return false;
}

bool MapView::exportMap(const ExportChoice& choice) {
    const auto result = workspace_->mapResult();
    if (!result || result->map.footprints().empty()) {
        emit errorReported(tr("Export map"), tr("Process a flight first: there is no map to export"));
        return false;
    }
    try {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        spectramap::exportMap(result->map, choice.format, choice.path.toStdString(), choice.options);
        QApplication::restoreOverrideCursor();
        workspace_->markMapExported();
        emit statusMessage(tr("Map exported to %1").arg(choice.path));
        return true;
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        emit errorReported(tr("Cannot export the map"), QString::fromStdString(e.what()));
        return false;
    }
}

void MapView::showFeature(int featureId) {
    featureTable_->setRowCount(0);
    const MapSceneFeature* f = mapCanvas_->scene().feature(featureId);
    if (!f) return;
    const std::vector<std::pair<QString, QString>> rows = {
        {tr("Feature id"), QString::number(f->id)},
        {tr("Class"), f->className},
        {tr("Class id"), QString::number(f->classId)},
        {tr("instanceLabel"), f->instanceLabel},
        {tr("Area"), tr("%1 m²").arg(f->areaM2, 0, 'f', 2)},
        {tr("Frames"), f->frameIds},
        {tr("Mean score"), meanScoreText(f->meanScore)},
        {tr("Colour"), f->colour.name()},
    };
    featureTable_->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
        featureTable_->setItem(i, 0, new QTableWidgetItem(rows[i].first));
        featureTable_->setItem(i, 1, new QTableWidgetItem(rows[i].second));
    }
}

QString MapView::meanScoreText(double score) const {
    if (std::isnan(score)) return tr("n/a");
    // In the unit of the classifier that made the map (its natural unit, and the display unit beside it).
    std::optional<ThresholdInfo> info;
    try {
        const std::string& id = workspace_->mapClassifierId();
        if (!id.empty()) info = registry_->classifierThreshold(id);
    } catch (const std::exception&) {  // a recovered map's classifier plugin may be gone
    }
    if (!info) return QString::number(score, 'g', 4);
    QString text = tr("%1 %2").arg(score, 0, 'g', 4).arg(QString::fromStdString(info->unit));
    if (info->displayUnit != info->unit)
        text += tr(" (%1 %2)").arg(info->toDisplay(score), 0, 'g', 4).arg(QString::fromStdString(info->displayUnit));
    return text;
}

void MapView::showMapPosition(QPointF mapPoint, bool inside) {
    if (!inside) {
        geoLabel_->clear();
        return;
    }
    double lat = 0, lon = 0;
    mapCanvas_->scene().zone.reverse({mapPoint.x(), mapPoint.y()}, lat, lon);
    geoLabel_->setText(tr("%1° %2, %3° %4  (E %5 m, N %6 m)")
                           .arg(std::abs(lat), 0, 'f', 6)
                           .arg(lat >= 0 ? tr("N") : tr("S"))
                           .arg(std::abs(lon), 0, 'f', 6)
                           .arg(lon >= 0 ? tr("E") : tr("W"))
                           .arg(mapPoint.x(), 0, 'f', 1)
                           .arg(mapPoint.y(), 0, 'f', 1));
}

}  // namespace spectramap::gui
