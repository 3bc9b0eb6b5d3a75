#pragma once
// One frame through the whole pipeline once its cube is in memory: classify (FrameClassifier), the
// pixel-space stage (segmentFrame), then the map stage: put the polygons on the ground and stitch them into
// the map. The one frame step of the one loop (the live runner, which processFlight runs over a replay), so
// a flight processed in batch and one mapped live make the same map.
#include <cstdint>
#include <memory>
#include <vector>

#include "calibrate/radiometriccalibration.h"
#include "geo/terrain.h"
#include "map/semanticmap.h"
#include "pipeline/frameclassifier.h"
#include "pipeline/frameoutcome.h"
#include "pipeline/pipelineoptions.h"
#include "source/flight.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class Feedback;
class PluginRegistry;

class FrameProcessor {
  public:
    // Creates the classifier from the registry's plugin for options.classify (throws Error when missing). The
    // library must outlive the processor.
    // calibration: the recording's raw counts to reflectance, applied as the first stage (each frame with
    // its own exposure time); nullopt: frames are classified as stored.
    // terrain: the ground the frames are georeferenced on (terrain.h), in the map's zone; null: flat ground
    // heightAglM below each camera.
    FrameProcessor(const SpectralLibrary& library, const PluginRegistry& registry,
                   const PipelineOptions& options,
                   std::optional<RadiometricCalibration> calibration = std::nullopt,
                   std::shared_ptr<const Terrain> terrain = nullptr);

    double thresholdUsed() const { return classifier_.thresholdUsed(); }

    // Processes one frame into `map`, adding the stage times to `times` (all but readMs). Throws Error for a
    // cube that does not fit the camera or a footprint the map cannot take, Canceled when feedback is
    // canceled (between stages and inside classification); the map is unchanged then (the frame is stitched
    // last, in one step).
    // labelsOut: when given, the frame's class labels after the area filter (for display). integrationMs:
    // the frame's exposure time (required when the calibration scales by it).
    FrameOutcome process(const Cube& cube, const FlightCamera& camera, int frameId, std::int64_t timeUtcMs,
                         const FramePose& pose, std::optional<double> integrationMs, SemanticMap& map,
                         StageTimes& times,
                         std::vector<std::uint16_t>* labelsOut = nullptr, Feedback* feedback = nullptr) const;

  private:
    const SpectralLibrary& library_;
    PipelineOptions options_;
    FrameClassifier classifier_;
    std::optional<RadiometricCalibration> calibration_;
    std::shared_ptr<const Terrain> terrain_;
};

// The classes of a library as map classes (instanceLabel "things/<name>" when the library has none).
std::vector<MapClass> mapClassesFor(const SpectralLibrary& library);

}  // namespace spectramap
