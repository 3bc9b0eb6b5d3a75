#pragma once
// The workstation's session state (Tiled's MapDocument role): the open flight, the shown cube and frame,
// the picked pixel, the library document, the shown frame's classification with its settings, and the
// processed (or live, or recovered) map; and the session JSON the autosave writes and recovery reads.
// Widgets show it; MainWindow routes between them; nothing here touches a widget or a file.
#include <QJsonObject>
#include <QObject>
#include <QPoint>
#include <QString>

#include <memory>
#include <optional>
#include <string>

#include "classificationsettings.h"
#include "frameclassification.h"
#include "pipeline/flightprocessor.h"
#include "sessionautosave.h"
#include "source/flight.h"

namespace spectramap::gui {

class LibraryDocument;

// What a session file names: where the session's input is and how it was classified.
struct SessionFile {
    QString flightPath;  // one of flightPath and cubePath, or neither
    QString cubePath;
    std::optional<int> frameId;
    QString libraryPath;
    bool libraryModified = false;
    ClassificationSettings settings;
    QJsonObject calibrationInputs;  // what the Calibration dialog was given (calibrationinputsjson.h)
    static SessionFile fromJson(const QJsonObject& session, const ClassificationSettings& defaults = {});
};

class Workspace : public QObject {
    Q_OBJECT
  public:
    explicit Workspace(QObject* parent = nullptr);

    LibraryDocument* libraryDocument() const { return library_; }
    const SpectralLibrary& library() const;

    // A new flight (nullopt: none); the shown cube stays until a frame of it is shown.
    const std::optional<Flight>& flight() const { return flight_; }
    void setFlight(std::optional<Flight> flight);
    // The shown cube: a flight's frame (frameId) or a lone cube (frameId -1, path set). The picked pixel and
    // the classification belong to the cube before, so they go.
    void setCube(std::shared_ptr<const Cube> cube, const QString& path, const QString& title, int frameId);
    // A live frame in place of the shown cube: the picked pixel stays where it still lies on it.
    void setLiveCube(std::shared_ptr<const Cube> cube, int frameId);
    const std::shared_ptr<const Cube>& cube() const { return cube_; }
    // The bands the shown cube has data in (its bbl and its empty bands: cubeDataBands), found once per
    // cube. Throws Error for a bbl of the wrong length or a cube without any good band.
    const BandMask& dataBands() const;
    QString cubePath() const { return cubePath_; }
    QString cubeTitle() const { return cubeTitle_; }
    int frameId() const { return frameId_; }
    // The flight frame shown (nullptr for a lone cube or a live frame).
    const FlightFrame* currentFrame() const;

    // The open flight's radiometric calibration (nullptr when it has none).
    const StoredCalibration* calibration() const;
    // The shown frame's raw-to-reflectance map: the flight's calibration at the frame's exposure; nullopt
    // when the flight has no calibration or the shown cube is no frame of it. Throws Error when the
    // calibration scales by exposure and the frame has no integration time.
    std::optional<BandAffine> shownCalibration() const;
    // The open flight with a new radiometry (the Calibration dialog's Apply, once it is saved): the same
    // frames, so the shown frame stays and is classified again.
    void setFlightRadiometry(const Radiometry& radiometry);
    // What the Calibration dialog was last given, kept with the session.
    const QJsonObject& calibrationInputs() const { return calibrationInputs_; }
    void setCalibrationInputs(const QJsonObject& inputs);

    // false (nothing changes) for a pixel outside the shown cube.
    bool setPickedPixel(std::optional<QPoint> pixel);
    std::optional<QPoint> pickedPixel() const { return picked_; }
    // A class (no name or colour yet) whose one spectrum is the picked pixel's, with its provenance (file,
    // frame, pixel); reflectance on a calibrated frame (what the classifier compares it with). Needs a picked
    // pixel; throws as shownCalibration.
    // windowPx: the mean of the odd N x N window around the pixel (pixelpick.h); 1: the pixel itself.
    SpectralClass pickedPixelClass(int windowPx = 1) const;

    // The shown cube's newest classification; a result for a cube no longer shown is dropped (false).
    bool setClassification(std::optional<ClassificationOutcome> outcome);
    const ClassificationOutcome* classification() const {
        return classification_ ? &*classification_ : nullptr;
    }

    const ClassificationSettings& classificationSettings() const { return settings_; }
    void setClassificationSettings(const ClassificationSettings& settings);

    // The processed map (a flight run's, a live run's or a recovered one), with the classifier that made it
    // (for its score unit) and whether it has been exported since.
    void setMap(std::shared_ptr<const ProcessResult> result, const std::string& classifierId);
    void clearMap();
    std::shared_ptr<const ProcessResult> mapResult() const { return map_; }
    std::shared_ptr<const SemanticMap> map() const;
    const std::string& mapClassifierId() const { return mapClassifierId_; }
    bool isMapUnexported() const { return mapUnexported_; }
    void markMapExported();

    // The session file: paths, library state and settings (SessionFile reads it back).
    QJsonObject sessionJson() const;
    SessionSnapshot snapshot() const;  // the session JSON, the library as edited and the map

  signals:
    void flightChanged();
    void cubeChanged();
    void pickedPixelChanged();
    void classificationChanged();
    void settingsChanged();
    void calibrationChanged();
    void mapChanged();
    // Something the autosave keeps changed; mapChanged: the map must be written again.
    void sessionChanged(bool mapChanged);

  private:
    LibraryDocument* library_ = nullptr;
    std::optional<Flight> flight_;
    std::shared_ptr<const Cube> cube_;
    QString cubePath_;
    QString cubeTitle_;
    int frameId_ = -1;
    std::optional<QPoint> picked_;
    mutable std::optional<BandMask> dataBands_;  // of cube_, found on first use
    std::optional<ClassificationOutcome> classification_;
    ClassificationSettings settings_;
    QJsonObject calibrationInputs_;
    std::shared_ptr<const ProcessResult> map_;
    std::string mapClassifierId_;
    bool mapUnexported_ = false;
};

}  // namespace spectramap::gui
