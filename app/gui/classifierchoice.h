#pragma once
// The workstation names classifiers by plugin id only; old session files named the measure.
#include <string>

namespace spectramap::gui {

// A session file's classifier: a plugin id as written today, or an old file's measure name ("sam", "SID")
// mapped to its plugin id ("classifiers.sam"), as the CLI's --measure alias does.
std::string classifierIdOfSessionName(const std::string& name);

}  // namespace spectramap::gui
