#pragma once
// The settings of the plugin that reads camera sessions (pipeline/pluginsessionframes.h; Cuvis: settings-dir,
// processing, references), as the workstation keeps them between runs: File > Import Flight asks for them
// when its frames are a session, and Map > Process Flight reads a flight's session frames with the same.
// Not in the session file (PipelineOptions::sessionSourceOptions is not): they belong to this computer.
#include "source/sourcerequest.h"

namespace spectramap::gui {

SourceOptions rememberedSessionSourceOptions();  // none remembered: empty (the plugin's defaults)
void rememberSessionSourceOptions(const SourceOptions& options);  // replaces what was remembered

}  // namespace spectramap::gui
