#include "calibrationinputsjson.h"

#include <QJsonDocument>

namespace spectramap::gui {

namespace {
QString pathText(const std::filesystem::path& path) {
    return QString::fromStdString(path.string());
}
std::filesystem::path pathOf(const QJsonObject& json, const char* key) {
    return json.value(key).toString().toStdString();
}
}  // namespace

QJsonObject calibrationInputsToJson(const CalibrationInputs& inputs, const QString& flightFile) {
    QJsonObject o;
    o["flight"] = flightFile;
    o["dark"] = pathText(inputs.darkCube);
    o["white"] = pathText(inputs.whiteCube);
    if (inputs.whiteIntegrationMs) o["white_integration_ms"] = *inputs.whiteIntegrationMs;
    o["white_reflectance"] = inputs.whiteReflectance;
    o["white_reflectance_file"] = pathText(inputs.whiteReflectanceFile);
    o["panels_file"] = pathText(inputs.panels.file);
    // The panels file's own JSON (panelsfile.h), which refuses an empty list: none is no key.
    if (!inputs.panels.panels.empty())
        o["panels"] =
            QJsonDocument::fromJson(QByteArray::fromStdString(panelsToJson(inputs.panels))).object();
    return o;
}

CalibrationInputs calibrationInputsFromJson(const QJsonObject& json) {
    CalibrationInputs inputs;
    inputs.darkCube = pathOf(json, "dark");
    inputs.whiteCube = pathOf(json, "white");
    if (json.contains("white_integration_ms"))
        inputs.whiteIntegrationMs = json.value("white_integration_ms").toDouble();
    inputs.whiteReflectance = json.value("white_reflectance").toDouble(inputs.whiteReflectance);
    inputs.whiteReflectanceFile = pathOf(json, "white_reflectance_file");
    const std::filesystem::path panelsFile = pathOf(json, "panels_file");
    if (json.contains("panels"))
        inputs.panels =
            panelsFromJson(QJsonDocument(json.value("panels").toObject()).toJson().toStdString(), panelsFile);
    inputs.panels.file = panelsFile;
    return inputs;
}

QString calibrationInputsFlight(const QJsonObject& json) {
    return json.value("flight").toString();
}

}  // namespace spectramap::gui
