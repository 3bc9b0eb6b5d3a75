#pragma once
// The classification panel's settings as one value: the pipeline's options (core's PipelineOptions: what the
// shown frame is classified with and what a flight or live run maps with), and what only the panel has: the
// threshold as shown, and the geometry it assumes for a lone cube. The session file keeps it.
#include <QJsonObject>

#include "pipeline/pipelineoptions.h"

namespace spectramap::gui {

struct ClassificationSettings {
    // The classifier is named by plugin id (empty when no classifier plugin is loaded); the threshold is in
    // the classifier's natural unit (what its scores come in), always set by the panel. The workstation's
    // runs keep going past a bad frame and filter regions under 0.1 m^2 unless told otherwise.
    PipelineOptions pipeline = workstationDefaults();
    double thresholdDisplay = 0.0;  // the threshold in the plugin's display unit (what the panel shows)
    // For a lone cube (a flight frame has its own from the telemetry): the area filter's geometry.
    double heightAglM = 40.0;
    double fovDeg = 35.0;

    bool operator==(const ClassificationSettings&) const = default;

    static PipelineOptions workstationDefaults();

    // The session file's keys: the pipeline's (pipeline/pipelineoptionsjson.h) and "threshold_display".
    void writeJson(QJsonObject& session) const;
    // Reads what writeJson wrote, and what older workstations wrote; keys that are missing keep this value's.
    void readJson(const QJsonObject& session);
};

}  // namespace spectramap::gui
