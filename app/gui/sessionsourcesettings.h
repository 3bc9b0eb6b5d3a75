#pragma once
// The settings of the plugin that reads camera sessions (pipeline/pluginsessionframes.h; Cuvis: settings-dir,
// height-agl), as the workstation keeps them between runs: File > Import Flight asks for them when its frames
// are a session, and Map > Process Flight reads a flight's session frames with the same. Not in the session
// file (PipelineOptions::sessionSourceOptions is not): they belong to this computer.
#include <vector>

#include "plugin/sourceoptions.h"
#include "source/sourcerequest.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

// The options the loaded session plugin declares for a recording (none when it is not loaded).
std::vector<SourceOptionInfo> sessionSourceOptions(const PluginRegistry& registry);
// What was remembered, of the options the plugin still declares for a recording (a key remembered by an
// earlier version for a live camera, say, is passed over: the plugin would refuse it); none remembered:
// empty (the plugin's defaults).
SourceOptions rememberedSessionSourceOptions(const PluginRegistry& registry);
void rememberSessionSourceOptions(const SourceOptions& options);  // replaces what was remembered

}  // namespace spectramap::gui
