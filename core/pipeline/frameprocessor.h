#pragma once
// One frame through the pipeline after its cube is in memory: classify, extract the class regions, absorb
// small ones, approximate the boundaries, put them on the ground and stitch them into the map. Shared by
// the batch run over a flight (processFlight) and the live runner, so both make the same map.
#include <memory>

#include "classify/spectralclassifier.h"
#include "map/semanticmap.h"
#include "pipeline/flightprocessor.h"
#include "source/flight.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class PluginRegistry;

class FrameProcessor {
  public:
    // Creates the classifier from the registry's plugin for options.classifierId (throws Error when missing).
    FrameProcessor(const SpectralLibrary& library, const PluginRegistry& registry,
                   const ProcessOptions& options);
    ~FrameProcessor();
    FrameProcessor(const FrameProcessor&) = delete;
    FrameProcessor& operator=(const FrameProcessor&) = delete;

    double thresholdUsed() const { return settings_.threshold; }

    // Processes one frame into `map`, adding the stage times to `times` (all but readMs). Throws Error for
    // a cube that does not fit the camera; the map is unchanged then (the frame is stitched last, in one
    // step).
    // labelsOut: when given, the frame's class labels after the area filter (for display).
    FrameOutcome process(const Cube& cube, const FlightCamera& camera, int frameId, std::int64_t timeUtcMs,
                         const FramePose& pose, SemanticMap& map, StageTimes& times,
                         std::vector<std::uint16_t>* labelsOut = nullptr) const;

  private:
    const SpectralLibrary& library_;
    ProcessOptions options_;
    std::unique_ptr<SpectralClassifier> classifier_;
    ClassifierSettings settings_;
};

}  // namespace spectramap
