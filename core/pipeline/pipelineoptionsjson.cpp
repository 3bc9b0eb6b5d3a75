#include "pipeline/pipelineoptionsjson.h"

#include <QJsonValue>

#include <algorithm>
#include <cctype>

#include "plugin/pluginmetadata.h"
#include "util/error.h"

namespace spectramap {

namespace {

// Files before the approximation names stored a code.
ApproximationChoice approximationOfCode(int code) {
    switch (code) {
        case 1:
            return ApproximationMethod::Thickness;
        case 2:
            return ApproximationMethod::DouglasPeucker;
        default:
            return std::nullopt;
    }
}

void readNumber(const QJsonObject& json, const char* key, double& value) {
    const QJsonValue v = json.value(key);
    if (v.isDouble()) value = v.toDouble();
}

}  // namespace

std::string classifierIdOfStoredName(const std::string& name) {
    if (isValidPluginId(name)) return name;
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return "classifiers." + lower;
}

void writePipelineOptions(const PipelineOptions& options, QJsonObject& json) {
    const ClassifyOptions& c = options.classify;
    json["classifier"] = QString::fromStdString(c.classifierId);
    if (c.threshold)
        json["threshold"] = *c.threshold;
    else
        json.remove("threshold");
    QJsonObject overrides;
    for (const auto& [id, t] : c.classThresholds) overrides[QString::number(id)] = t;
    json["class_thresholds"] = overrides;
    json["threads"] = c.threads;
    json["exclude_nm"] = QString::fromStdString(nmRangesText(c.bandSelection.excludeNm));
    json["bands"] = QString::fromStdString(bandRangesText(c.bandSelection.useBands));
    const SegmentOptions& s = options.segment;
    json["majority_px"] = s.majorityPx;
    json["min_area_m2"] = s.minAreaM2;
    json["approximation"] = QString::fromStdString(approximationChoiceName(s.approximation));
    json["tolerance_px"] = s.tolerancePx;
    json["heading_north"] = options.headingReference == HeadingReference::GridNorth ? "grid" : "true";
    json["keep_going"] = options.keepGoing;
}

void readPipelineOptions(const QJsonObject& json, PipelineOptions& options) {
    ClassifyOptions& c = options.classify;
    QString classifier = json.value("classifier").toString();
    if (classifier.isEmpty()) classifier = json.value("measure").toString();
    if (!classifier.isEmpty()) c.classifierId = classifierIdOfStoredName(classifier.toStdString());
    if (json.value("threshold").isDouble()) c.threshold = json.value("threshold").toDouble();
    if (json.value("class_thresholds").isObject()) {
        c.classThresholds.clear();
        const QJsonObject overrides = json.value("class_thresholds").toObject();
        for (auto it = overrides.begin(); it != overrides.end(); ++it) {
            bool ok = false;
            const int id = it.key().toInt(&ok);
            if (ok && it.value().isDouble()) c.classThresholds[id] = it.value().toDouble();
        }
    }
    if (json.value("threads").isDouble()) c.threads = std::max(0, json.value("threads").toInt());
    // Like every other unreadable value of the file, an unreadable list keeps the default.
    if (json.value("exclude_nm").isString()) {
        const std::string text = json.value("exclude_nm").toString().trimmed().toStdString();
        try {
            c.bandSelection.excludeNm = text.empty() ? std::vector<NmRange>{} : parseNmRanges(text);
        } catch (const Error&) {
        }
    }
    if (json.value("bands").isString()) {
        const std::string text = json.value("bands").toString().trimmed().toStdString();
        try {
            c.bandSelection.useBands = text.empty() ? std::vector<BandRange>{} : parseBandRanges(text);
        } catch (const Error&) {
        }
    }
    SegmentOptions& s = options.segment;
    if (json.value("majority_px").isDouble()) {
        const int px = json.value("majority_px").toInt();
        if (px == 0 || (px > 0 && px % 2 == 1)) s.majorityPx = px;
    }
    readNumber(json, "min_area_m2", s.minAreaM2);
    const QJsonValue approximation = json.value("approximation");
    if (approximation.isDouble()) {
        s.approximation = approximationOfCode(approximation.toInt());
    } else if (const auto named = approximationChoiceFromName(approximation.toString().toStdString())) {
        s.approximation = *named;
    }
    readNumber(json, "tolerance_px", s.tolerancePx);
    const QString north = json.value("heading_north").toString();
    if (north == "grid") options.headingReference = HeadingReference::GridNorth;
    if (north == "true") options.headingReference = HeadingReference::TrueNorth;
    if (json.value("keep_going").isBool()) options.keepGoing = json.value("keep_going").toBool();
}

}  // namespace spectramap
