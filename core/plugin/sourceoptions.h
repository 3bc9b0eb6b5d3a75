#pragma once
// The settings a source plugin takes, declared in its metadata ("options", the QGIS provider source-select
// idea without plugin GUI code): key, type, unit, default, allowed values, range. The host checks a request's
// values against the declaration before the plugin sees them (PluginRegistry::openSource), so the CLI
// (--source-option KEY=VALUE) and the GUI's form need no knowledge of any camera.
//   "options": [ { "key": "integration-ms", "type": "number", "unit": "ms", "default": 10, "min": 0,
//                  "description": "...", "description[de]": "..." },
//                { "key": "processing", "type": "choice", "values": ["raw", "dark"], "default": "raw",
//                  "targets": ["camera", "simulated-camera"], "description": "..." } ]
// "targets" says what an option is for (a live camera's frame rate means nothing to a recorded session): the
// forms show it only there, and a value given for another target is an error, not silently ignored.
#include <QJsonValue>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "source/sourcerequest.h"

namespace spectramap {

struct SourceOptionInfo {
    enum class Type { String, Path, Folder, Number, Integer, Boolean, Choice };  // Path: a file
    std::string key;  // lower-case, '-'-separated: "integration-ms"
    Type type = Type::String;
    std::string unit;                         // "ms", "Hz", "m"; empty when it has none
    std::optional<std::string> defaultValue;  // as text; none: the option is unset unless given
    std::vector<std::string> allowedValues;   // Choice only
    std::optional<double> min, max;           // Number and Integer only
    std::string description;
    std::map<std::string, std::string> descriptionTranslations;  // by locale, from "description[xx]"
    // What it applies to ("targets": recording, camera, simulated-camera); empty: every target.
    std::vector<SourceRequest::Target> targets;
};
std::string sourceOptionTypeName(SourceOptionInfo::Type type);  // "string", "path", "folder", "number", ...
// A path or a folder: a setting naming something on disk.
bool isFileSystemOption(const SourceOptionInfo& option);

// Parses a source plugin's "options" array; appends one message per problem (an unknown type, a default
// that is not a valid value, a duplicate key, ...) to `problems`.
std::vector<SourceOptionInfo> parseSourceOptions(const QJsonValue& json, std::vector<std::string>& problems);

bool sourceOptionAppliesTo(const SourceOptionInfo& option, SourceRequest::Target target);
// The declared options that apply to `target`, in their order (what a form for it shows).
std::vector<SourceOptionInfo> sourceOptionsFor(const std::vector<SourceOptionInfo>& declared,
                                               SourceRequest::Target target);

// Checks `given` against the declaration for a request of `target` (unknown keys, options for another
// target, values of the wrong type, outside the range or not among the allowed values) and returns it
// completed with the defaults of the options that apply. Throws Error listing every problem.
SourceOptions resolveSourceOptions(const std::vector<SourceOptionInfo>& declared, const SourceOptions& given,
                                   SourceRequest::Target target);

// Typed reads of a resolved option, for plugins; throw Error naming the key when it is unset.
std::string sourceOptionText(const SourceOptions& options, const std::string& key);
double sourceOptionNumber(const SourceOptions& options, const std::string& key);
bool sourceOptionIsSet(const SourceOptions& options, const std::string& key);

}  // namespace spectramap
