#pragma once
// What one run of the pipeline is set up with, declared once. The CLI (app/cli/pipelineoptions), the
// workstation's classification panel and its session file (pipelineoptionsjson.h) all map to this type; the
// stages take their own part: the classifier its ClassifyOptions, segmentFrame its SegmentOptions.
// Values only: how a run reports and is stopped is its RunFeedback (runfeedback.h).
#include <map>
#include <optional>
#include <string>

#include "geo/framegeoreferencer.h"
#include "segment/approximationchoice.h"
#include "source/sourcerequest.h"
#include "spectral/bandmask.h"

namespace spectramap {

struct ClassifyOptions {
    std::string classifierId = "classifiers.sam";  // the classifier plugin's id
    std::optional<double> threshold;               // classifier units; default: the plugin's default
    std::map<int, double> classThresholds;         // class id -> its own threshold (classifier units)
    int threads = 0;                               // classification threads; 0: one per core
    // Wavelengths and band numbers left out of every comparison, besides the cube's bad and empty bands
    // (bandmask.h).
    BandSelection bandSelection;

    bool operator==(const ClassifyOptions&) const = default;
};

// The pixel-space stage after classification: area filter, regions, polygon approximation.
struct SegmentOptions {
    // The majority filter's window in pixels before anything else (segment/majorityfilter.h); odd, 0 or 1:
    // off.
    int majorityPx = 0;
    double minAreaM2 = 0;  // the area filter on the ground; 0: off
    ApproximationChoice approximation = ApproximationMethod::Thickness;  // nullopt: exact pixel boundaries
    double tolerancePx = 2.0;
    // Not a user setting: also check every approximated polygon with GEOS (vectorize does, before writing).
    bool validateWithGeos = false;

    bool operator==(const SegmentOptions&) const = default;
};

struct PipelineOptions {
    ClassifyOptions classify;
    SegmentOptions segment;
    HeadingReference headingReference = HeadingReference::TrueNorth;
    // processFlight: skip bad frames (reported in the result) instead of throwing for the first. A live run
    // always keeps going.
    bool keepGoing = false;
    // processFlight: the settings of the source plugin that reads the flight's session frames
    // (pluginsessionframes.h; Cuvis: settings-dir). Not part of a saved workstation session.
    SourceOptions sessionSourceOptions;

    bool operator==(const PipelineOptions&) const = default;
};

}  // namespace spectramap
