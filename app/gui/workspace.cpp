#include "workspace.h"

#include "calibrationinputsjson.h"
#include "librarydocument.h"
#include "spectral/cubespectrum.h"
#include "spectral/pixelpick.h"
#include "util/error.h"

namespace spectramap::gui {

SessionFile SessionFile::fromJson(const QJsonObject& o, const ClassificationSettings& defaults) {
    SessionFile file;
    file.flightPath = o.value("flight").toString();
    if (file.flightPath.isEmpty()) file.cubePath = o.value("cube").toString();
    if (o.contains("frame_id")) file.frameId = o.value("frame_id").toInt();
    file.libraryPath = o.value("library_path").toString();
    file.libraryModified = o.value("library_modified").toBool();
    file.settings = defaults;
    file.settings.readJson(o);
    file.calibrationInputs = o.value("calibration_inputs").toObject();
    return file;
}

Workspace::Workspace(QObject* parent) : QObject(parent), library_(new LibraryDocument(this)) {
    connect(library_, &LibraryDocument::changed, this, [this] { emit sessionChanged(false); });
}

const SpectralLibrary& Workspace::library() const {
    return library_->library();
}

void Workspace::setFlight(std::optional<Flight> flight) {
    flight_ = std::move(flight);
    // Calibration inputs belong to one flight: another flight's are not kept in this session.
    if (!calibrationInputs_.isEmpty() && (!flight_ || calibrationInputsFlight(calibrationInputs_) !=
                                                          QString::fromStdString(flight_->file.string())))
        calibrationInputs_ = {};
    emit flightChanged();
    emit sessionChanged(false);
}

void Workspace::setCube(std::shared_ptr<const Cube> cube, const QString& path, const QString& title,
                        int frameId) {
    cube_ = std::move(cube);
    dataBands_.reset();
    cubePath_ = path;
    cubeTitle_ = title;
    frameId_ = frameId;
    picked_.reset();
    classification_.reset();
    emit cubeChanged();
    emit sessionChanged(false);
}

void Workspace::setLiveCube(std::shared_ptr<const Cube> cube, int frameId) {
    cube_ = std::move(cube);
    dataBands_.reset();
    cubePath_.clear();
    frameId_ = frameId;
    if (picked_ && (!cube_ || picked_->x() >= cube_->width() || picked_->y() >= cube_->height())) {
        picked_.reset();
        emit pickedPixelChanged();
    }
}

const BandMask& Workspace::dataBands() const {
    if (!cube_) throw Error("no cube is shown");
    if (!dataBands_) dataBands_ = cubeDataBands(*cube_);
    return *dataBands_;
}

const FlightFrame* Workspace::currentFrame() const {
    if (!flight_ || frameId_ < 0) return nullptr;
    return flight_->findFrame(frameId_);
}

const StoredCalibration* Workspace::calibration() const {
    return flight_ && flight_->radiometry.calibration ? &*flight_->radiometry.calibration : nullptr;
}

std::optional<BandAffine> Workspace::shownCalibration() const {
    const StoredCalibration* stored = calibration();
    const FlightFrame* frame = currentFrame();
    if (!stored || !frame || !cube_) return std::nullopt;
    try {
        return stored->calibration.affineFor(frame->integrationMs, frame->timeUtcMs);
    } catch (const Error& e) {
        throw Error(tr("%1: frame %2: %3")
                        .arg(cubePath_)
                        .arg(frame->id)
                        .arg(QString::fromUtf8(e.what()))
                        .toStdString());
    }
}

void Workspace::setFlightRadiometry(const Radiometry& radiometry) {
    if (!flight_) return;
    flight_->radiometry = radiometry;
    emit calibrationChanged();
    emit sessionChanged(false);
}

void Workspace::setCalibrationInputs(const QJsonObject& inputs) {
    if (inputs == calibrationInputs_) return;
    calibrationInputs_ = inputs;
    emit sessionChanged(false);
}

bool Workspace::setPickedPixel(std::optional<QPoint> pixel) {
    if (pixel && (!cube_ || pixel->x() < 0 || pixel->y() < 0 || pixel->x() >= cube_->width() ||
                  pixel->y() >= cube_->height()))
        return false;
    picked_ = pixel;
    emit pickedPixelChanged();
    return true;
}

SpectralClass Workspace::pickedPixelClass(int windowPx) const {
    const Cube& cube = *cube_;
    const BandMask& mask = dataBands();
    PixelPick pick = pickSpectrum(cube, picked_->x(), picked_->y(), windowPx, &mask);
    const std::optional<BandAffine> calibration = shownCalibration();
    if (calibration) pick.values = calibration->applied(std::move(pick.values));
    ReferenceSpectrum spectrum = spectrumOfKeptBands(cube, mask, pick.values);
    if (calibration) spectrum.valueUnit = "reflectance";
    spectrum.provenance.kind = Provenance::Kind::PickedPixel;
    spectrum.provenance.file = cubePath_.toStdString();
    spectrum.provenance.frame = frameId_;
    spectrum.provenance.x = picked_->x();
    spectrum.provenance.y = picked_->y();
    SpectralClass cls;
    cls.spectra.push_back(std::move(spectrum));
    return cls;
}

bool Workspace::setClassification(std::optional<ClassificationOutcome> outcome) {
    if (outcome && outcome->cube != cube_) return false;  // a result for a frame no longer shown
    // ... or one classified before the frame's calibration changed (a run started before Apply).
    if (outcome) {
        std::optional<BandAffine> current;
        try {
            current = shownCalibration();
        } catch (const Error&) {
        }
        if (outcome->calibration != current) return false;
    }
    classification_ = std::move(outcome);
    emit classificationChanged();
    return true;
}

void Workspace::setClassificationSettings(const ClassificationSettings& settings) {
    if (settings == settings_) return;
    settings_ = settings;
    emit settingsChanged();
    emit sessionChanged(false);
}

void Workspace::setMap(std::shared_ptr<const ProcessResult> result, const std::string& classifierId) {
    map_ = std::move(result);
    mapClassifierId_ = classifierId;
    mapUnexported_ = map_ && !map_->map.features().empty();
    emit mapChanged();
    emit sessionChanged(true);
}

void Workspace::clearMap() {
    setMap(nullptr, {});
}

std::shared_ptr<const SemanticMap> Workspace::map() const {
    return map_ ? std::shared_ptr<const SemanticMap>(map_, &map_->map) : nullptr;
}

void Workspace::markMapExported() {
    mapUnexported_ = false;
}

QJsonObject Workspace::sessionJson() const {
    QJsonObject o;
    o["version"] = 1;
    if (flight_) {
        o["flight"] = QString::fromStdString(flight_->file.string());
        o["frame_id"] = frameId_;
    } else if (!cubePath_.isEmpty()) {
        o["cube"] = cubePath_;
    }
    o["library_path"] = library_->path();
    o["library_modified"] = library_->isModified();
    settings_.writeJson(o);
    if (!calibrationInputs_.isEmpty()) o["calibration_inputs"] = calibrationInputs_;
    return o;
}

SessionSnapshot Workspace::snapshot() const {
    SessionSnapshot snapshot;
    snapshot.session = sessionJson();
    snapshot.library = library();
    snapshot.map = map();
    return snapshot;
}

}  // namespace spectramap::gui
