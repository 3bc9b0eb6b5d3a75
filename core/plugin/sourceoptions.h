#pragma once
// The settings a source plugin takes, declared in its metadata ("options", the QGIS provider source-select
// idea without plugin GUI code): key, type, unit, default, allowed values, range. The host checks a request's
// values against the declaration before the plugin sees them (PluginRegistry::openSource), so the CLI
// (--source-option KEY=VALUE) and the GUI's form need no knowledge of any camera.
//   "options": [ { "key": "integration-ms", "type": "number", "unit": "ms", "default": 10, "min": 0,
//                  "description": "...", "description[de]": "..." },
//                { "key": "processing", "type": "choice", "values": ["raw", "dark"], "default": "raw",
//                  "description": "..." } ]
#include <QJsonValue>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "source/sourcerequest.h"

namespace spectramap {

struct SourceOptionInfo {
    enum class Type { String, Path, Number, Integer, Boolean, Choice };
    std::string key;  // lower-case, '-'-separated: "integration-ms"
    Type type = Type::String;
    std::string unit;                         // "ms", "Hz", "m"; empty when it has none
    std::optional<std::string> defaultValue;  // as text; none: the option is unset unless given
    std::vector<std::string> allowedValues;   // Choice only
    std::optional<double> min, max;           // Number and Integer only
    std::string description;
    std::map<std::string, std::string> descriptionTranslations;  // by locale, from "description[xx]"
};
std::string sourceOptionTypeName(SourceOptionInfo::Type type);  // "string", "path", "number", ...

// Parses a source plugin's "options" array; appends one message per problem (an unknown type, a default
// that is not a valid value, a duplicate key, ...) to `problems`.
std::vector<SourceOptionInfo> parseSourceOptions(const QJsonValue& json, std::vector<std::string>& problems);

// Checks `given` against the declaration (unknown keys, values of the wrong type, outside the range or not
// among the allowed values) and returns it completed with the defaults. Throws Error listing every problem.
SourceOptions resolveSourceOptions(const std::vector<SourceOptionInfo>& declared, const SourceOptions& given);

// Typed reads of a resolved option, for plugins; throw Error naming the key when it is unset.
std::string sourceOptionText(const SourceOptions& options, const std::string& key);
double sourceOptionNumber(const SourceOptions& options, const std::string& key);
bool sourceOptionIsSet(const SourceOptions& options, const std::string& key);

}  // namespace spectramap
