#include "classifierchoice.h"

#include <algorithm>
#include <cctype>

#include "plugin/pluginmetadata.h"

namespace spectramap::gui {

std::string classifierIdOfSessionName(const std::string& name) {
    if (isValidPluginId(name)) return name;
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return "classifiers." + lower;
}

}  // namespace spectramap::gui
