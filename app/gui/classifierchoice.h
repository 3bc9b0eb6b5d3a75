#pragma once
// The workstation names classifiers by plugin id only. The two places that still need the core's
// SimilarityMeasure enum are here, so they can go together once the core takes plugin ids everywhere.
#include <string>

namespace spectramap {
struct ProcessOptions;
}

namespace spectramap::gui {

// Sets the classifier a flight or live run maps with. Throws Error naming the plugin when the core's
// pipeline cannot map with it yet (it takes the four built-in measures).
void setMappingClassifier(ProcessOptions& options, const std::string& pluginId);

// A session file's classifier: a plugin id as written today, or an old file's measure name ("sam", "SID")
// mapped to its plugin id ("classifiers.sam").
std::string classifierIdOfSessionName(const std::string& name);

}  // namespace spectramap::gui
