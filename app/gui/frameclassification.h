#pragma once
// The shown frame's classification: the pipeline's classification and pixel-space stages (FrameClassifier,
// segmentFrame: the same code a flight run maps with), the edge image, and the mean spectrum of each class.
// The workstation runs it off the GUI thread (BackgroundJob: a newer request supersedes the running one).
#include <QMetaType>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"
#include "pipeline/pipelineoptions.h"
#include "segment/areafilter.h"
#include "segment/gridgeometry.h"
#include "spectral/bandaffine.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {
class Feedback;
class PluginRegistry;
}  // namespace spectramap

namespace spectramap::gui {

struct ClassificationRequest {
    std::shared_ptr<const Cube> cube;
    SpectralLibrary library;  // a copy: the GUI may edit its own while this runs
    ClassifyOptions classify;
    // The frame's raw-to-reflectance map (RadiometricCalibration::affineFor with the frame's exposure),
    // applied first as a flight run does; the class means are then reflectance too.
    std::optional<BandAffine> calibration;
    // The cube's own band mask (Workspace::dataBands, found once per cube): gaps in the class means.
    std::optional<BandMask> dataBands;
    // Vectorizing (the pipeline's pixel-space stage, segmentFrame): polygons are traced when `vectorize` is
    // set, and approximated when segment.approximation names a method; the area filter runs with a geometry
    // and a positive segment.minAreaM2.
    bool vectorize = false;
    std::optional<FrameGeometry> geometry;
    SegmentOptions segment;
};

struct PolygonSummary {
    int regions = 0;
    int regionsAbsorbed = 0;  // by the area filter
    std::size_t verticesExact = 0;
    std::size_t verticesApproximated = 0;
};

struct ClassificationOutcome {
    std::shared_ptr<const Cube> cube;  // the cube the labels belong to
    std::optional<BandAffine> calibration;  // the calibration it was classified with (the request's)
    ClassificationResult result;       // labels after the area filter when it ran (raster and polygons agree)
    std::vector<std::uint8_t> edges;   // 255 on class boundaries, width * height
    std::vector<GridPolygon> exactPolygons;         // pixel-corner coordinates, with vectorize
    std::vector<GridPolygon> approximatedPolygons;  // with an approximation
    PolygonSummary polygons;
    // Mean spectrum and pixel count of every class that got pixels (for the spectral plot).
    std::map<int, std::vector<double>> classMeans;
    std::map<int, std::size_t> classPixelCounts;
    std::string error;  // non-empty when the run failed
};

// The work itself, synchronous and thread-safe; a failure (or a cancel) is in outcome.error.
ClassificationOutcome classifyFrame(const PluginRegistry& registry, const ClassificationRequest& request,
                                    Feedback* feedback);

}  // namespace spectramap::gui

Q_DECLARE_METATYPE(spectramap::gui::ClassificationOutcome)
