#pragma once
// The whole pipeline over a flight (the paper's Fig. 1): per frame read the cube, classify it, extract the
// class regions, absorb regions under the minimum area, approximate their boundaries, put them on the ground
// and stitch them into the semantic map.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"
#include "geo/framegeoreferencer.h"
#include "map/semanticmap.h"
#include "segment/boundaryapproximation.h"
#include "source/flight.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class PluginRegistry;

struct ProcessOptions {
    std::string classifierId = "classifiers.sam";  // the classifier plugin's id
    std::optional<double> threshold;               // classifier units; default: the plugin's default
    std::map<int, double> classThresholds;         // class id -> its own threshold (classifier units)
    double minAreaM2 = 0;                          // area filter; 0: off
    std::optional<ApproximationMethod> approximation = ApproximationMethod::Thickness;  // nullopt: exact
    double tolerancePx = 2.0;
    HeadingReference headingReference = HeadingReference::TrueNorth;
    bool keepGoing = false;  // skip bad frames (reported in the result) instead of throwing
    int threads = 0;         // classification threads; 0: one per core
    // Polled between frames and inside classification; when canceled, processFlight returns the frames done
    // so far (result.canceled; the frame in progress is left out). Not owned.
    Feedback* feedback = nullptr;
};

// Wall-clock milliseconds per stage, summed over frames (the paper's Table I).
struct StageTimes {
    double readMs = 0;
    double classificationMs = 0;
    double contourMs = 0;  // region extraction (contours with their hierarchy)
    double filterMs = 0;
    double approximationMs = 0;
    double georeferencingMs = 0;
    double stitchingMs = 0;
    double totalMs = 0;
};

struct FrameOutcome {
    int frameId = 0;
    bool ok = false;
    std::string error;  // when not ok
    int regions = 0;
    int polygons = 0;  // class polygons handed to the map (unknown pixels excluded)
    AddFrameStats stitch;
};

struct ProcessResult {
    SemanticMap map;
    StageTimes times;
    std::vector<FrameOutcome> frames;
    double thresholdUsed = 0;
    bool canceled = false;  // stopped through options.feedback before the last frame
    int failedFrames() const;
};

// Called before each frame (index, total) for progress display.
using ProcessProgress = std::function<void(int index, int total, const FlightFrame& frame)>;
// Called after each frame with the map as it stands (the GUI shows it growing).
using FrameDone = std::function<void(const FrameOutcome& outcome, const SemanticMap& map)>;

// The map CRS is the UTM zone of the first frame. Throws Error("frame <id> (<cube>): ...") for the first bad
// frame unless options.keepGoing; throws for an empty flight.
ProcessResult processFlight(const Flight& flight, const SpectralLibrary& library,
                            const PluginRegistry& registry, const ProcessOptions& options,
                            const ProcessProgress& progress = {}, const FrameDone& frameDone = {});

// The classes of a library as map classes (instanceLabel "things/<name>" when the library has none).
std::vector<MapClass> mapClassesFor(const SpectralLibrary& library);

}  // namespace spectramap
