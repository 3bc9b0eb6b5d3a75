#pragma once
// What the Calibration dialog was given (dark and white cubes, the white panel's reflectance, the panels in
// the frames), as the session file keeps it: reopening the dialog, or recovering the session, shows it again.
//
//   "calibration_inputs": { "flight": ".../flight.json", "dark": "...", "white": "...",
//                           "white_integration_ms": 10, "white_reflectance": 0.99,
//                           "white_reflectance_file": "", "panels_file": ".../panels.json",
//                           "panels": { the panels file's JSON } }
#include <QJsonObject>
#include <QString>

#include "source/flightcalibration.h"

namespace spectramap::gui {

QJsonObject calibrationInputsToJson(const CalibrationInputs& inputs, const QString& flightFile);
// Throws Error for panels the panels file would refuse.
CalibrationInputs calibrationInputsFromJson(const QJsonObject& json);
// The flight the inputs were given for ("" when none).
QString calibrationInputsFlight(const QJsonObject& json);

}  // namespace spectramap::gui
