#pragma once
// A plugin's name and descriptions in the user's language, from the translations the plugin's metadata
// carries ("name[de]"), else as the plugin spells them.
#include <QString>

#include "plugin/pluginregistry.h"
#include "plugin/sourceoptions.h"

namespace spectramap::gui {

QString pluginName(const PluginRecord& record);
QString pluginDescription(const PluginRecord& record);
QString thresholdDescription(const ThresholdInfo& threshold);
QString sourceOptionDescription(const SourceOptionInfo& option);

}  // namespace spectramap::gui
