#include "classificationsettings.h"

#include "pipeline/pipelineoptionsjson.h"

namespace spectramap::gui {

PipelineOptions ClassificationSettings::workstationDefaults() {
    PipelineOptions options;
    options.classify.classifierId.clear();  // the panel names the plugin it has
    options.classify.threshold = 0.0;
    options.segment.minAreaM2 = 0.1;
    options.keepGoing = true;  // a bad frame is reported, the rest still make the map
    return options;
}

void ClassificationSettings::writeJson(QJsonObject& session) const {
    writePipelineOptions(pipeline, session);
    session["threshold_display"] = thresholdDisplay;
}

void ClassificationSettings::readJson(const QJsonObject& session) {
    readPipelineOptions(session, pipeline);
    if (session.value("threshold_display").isDouble())
        thresholdDisplay = session.value("threshold_display").toDouble();
}

}  // namespace spectramap::gui
