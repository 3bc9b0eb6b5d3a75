#include "classificationsettings.h"

#include "classifierchoice.h"
#include "segment/approximationchoice.h"

namespace spectramap::gui {

int approximationCode(const std::optional<ApproximationMethod>& method) {
    if (!method) return 0;
    return *method == ApproximationMethod::DouglasPeucker ? 2 : 1;
}

std::optional<ApproximationMethod> approximationFromCode(int code) {
    switch (code) {
        case 1: return ApproximationMethod::Thickness;
        case 2: return ApproximationMethod::DouglasPeucker;
        default: return std::nullopt;
    }
}

void ClassificationSettings::writeJson(QJsonObject& session) const {
    session["classifier"] = QString::fromStdString(classifierId);
    session["threshold_display"] = thresholdDisplay;
    session["threshold"] = threshold;
    QJsonObject overrides;
    for (const auto& [id, t] : classThresholds) overrides[QString::number(id)] = t;
    session["class_thresholds"] = overrides;
    session["min_area_m2"] = minAreaM2;
    session["approximation"] = QString::fromStdString(approximationChoiceName(approximation));
    session["tolerance_px"] = tolerancePx;
}

void ClassificationSettings::readJson(const QJsonObject& session) {
    QString classifier = session.value("classifier").toString();
    if (classifier.isEmpty()) classifier = session.value("measure").toString();
    if (!classifier.isEmpty()) classifierId = classifierIdOfSessionName(classifier.toStdString());
    if (session.contains("threshold")) threshold = session.value("threshold").toDouble();
    if (session.contains("threshold_display")) thresholdDisplay = session.value("threshold_display").toDouble();
    if (session.contains("class_thresholds")) {
        classThresholds.clear();
        const QJsonObject overrides = session.value("class_thresholds").toObject();
        for (auto it = overrides.begin(); it != overrides.end(); ++it)
            classThresholds[it.key().toInt()] = it.value().toDouble();
    }
    if (session.contains("min_area_m2")) minAreaM2 = session.value("min_area_m2").toDouble();
    if (session.contains("approximation")) {
        const QJsonValue value = session.value("approximation");
        // Session files before the names stored a code (0 exact, 1 thickness, 2 Douglas-Peucker).
        if (value.isDouble()) {
            approximation = approximationFromCode(value.toInt());
        } else if (const auto named = approximationChoiceFromName(value.toString().toStdString())) {
            approximation = *named;
        }
    }
    if (session.contains("tolerance_px")) tolerancePx = session.value("tolerance_px").toDouble();
}

}  // namespace spectramap::gui
