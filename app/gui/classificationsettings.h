#pragma once
// The classification panel's settings as one value: what the shown frame is classified with, what a flight
// or live run maps with, and what the session file keeps. The classifier is named by its plugin id.
#include <QJsonObject>

#include <map>
#include <optional>
#include <string>

#include "segment/boundaryapproximation.h"

namespace spectramap::gui {

struct ClassificationSettings {
    std::string classifierId;               // "classifiers.sam"; empty when no classifier plugin is loaded
    double threshold = 0.0;                 // the classifier's natural unit (what its scores come in)
    double thresholdDisplay = 0.0;          // the same in the plugin's display unit (what the panel shows)
    std::map<int, double> classThresholds;  // class id -> its own threshold, natural unit
    double minAreaM2 = 0.1;                 // area filter on the ground; 0: off
    std::optional<ApproximationMethod> approximation = ApproximationMethod::Thickness;  // nullopt: exact
    double tolerancePx = 2.0;
    // For a lone cube (a flight frame has its own from the telemetry): the area filter's geometry.
    double heightAglM = 40.0;
    double fovDeg = 35.0;

    bool operator==(const ClassificationSettings&) const = default;

    // The session file's keys ("classifier", "threshold_display", "class_thresholds", "min_area_m2",
    // "approximation" by its name: thickness, dp or none, "tolerance_px").
    void writeJson(QJsonObject& session) const;
    // Reads what writeJson wrote; keys that are missing keep this value's. Old session files named the
    // classifier by its measure ("sam", or a "measure" key): those become the plugin id.
    void readJson(const QJsonObject& session);
};

// The approximation code of session files written before the names (0 exact, 1 thickness, 2 Douglas-Peucker).
int approximationCode(const std::optional<ApproximationMethod>& method);
std::optional<ApproximationMethod> approximationFromCode(int code);

}  // namespace spectramap::gui
