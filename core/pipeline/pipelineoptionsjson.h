#pragma once
// PipelineOptions as JSON, the one mapping the workstation's session file and autosave use (keys:
// "classifier", "threshold", "class_thresholds", "threads", "majority_px", "min_area_m2", "approximation" by
// its name, "tolerance_px", "heading_north" true or grid, "keep_going").
#include <QJsonObject>

#include "pipeline/pipelineoptions.h"

namespace spectramap {

// Writes the keys into `json` (other keys are kept).
void writePipelineOptions(const PipelineOptions& options, QJsonObject& json);
// Reads what writePipelineOptions wrote; missing keys keep the value's. Older files are read too: the
// classifier named by its measure ("sam", or a "measure" key) and the approximation as a code (0 exact,
// 1 thickness, 2 Douglas-Peucker). A value of the wrong kind is ignored, as a missing key is.
void readPipelineOptions(const QJsonObject& json, PipelineOptions& options);

// A stored classifier name as a plugin id: an id as written today, or an old file's measure name ("sam",
// "SID") as its plugin id ("classifiers.sam"), as the CLI's --measure alias does.
std::string classifierIdOfStoredName(const std::string& name);

}  // namespace spectramap
