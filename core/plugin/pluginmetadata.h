#pragma once
// The JSON metadata every plugin carries (Q_PLUGIN_METADATA FILE "x.json"), parsed and validated before any
// plugin code runs. Schema:
//   { "id": "classifiers.sam", "name": "...", "version": "1.0.0", "apiVersion": 1, "kind": "classifier",
//     "description": "...",                                   (optional)
//     "name[de]": "...", "description[es]": "...",            (optional: the text in a language, "xx" or
//     "xx_YY") "threshold": { "unit": "rad", "displayUnit": "deg",     (classifiers only; displayUnit
//     optional)
//                    "min": 0, "max": 1.57, "default": 0.246, "description": "...", "description[de]": "..."
//                    } }
// Source plugins may declare their settings: "options": [...] (see plugin/sourceoptions.h).
// Unknown keys are ignored so newer plugins can add fields without breaking older hosts.
#include <QByteArray>
#include <QJsonObject>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "plugin/sourceoptions.h"

namespace spectramap {

// A text in other languages, by locale name ("de", "pt_BR"). A plugin ships its own translations: the host's
// translation files cannot know the names of plugins built elsewhere.
using Translations = std::map<std::string, std::string>;
// The text for locale ("de_DE" finds "de_DE", then "de"), else the untranslated text.
std::string translated(const std::string& text, const Translations& translations, const std::string& locale);

// The rejection threshold of a classifier, in the unit its scores come in (smaller score = more similar).
struct ThresholdInfo {
    std::string unit;         // unit of the kernel's scores and of min/max/defaultValue: "rad", "nats", ...
    std::string displayUnit;  // unit the GUI shows; equals unit unless a conversion is known (rad -> deg)
    double min = 0.0;
    double max = 0.0;
    double defaultValue = 0.0;
    std::string description;
    Translations descriptionTranslations;

    // Converts a threshold between unit and displayUnit (identity when they are the same).
    double toDisplay(double value) const;
    double fromDisplay(double displayValue) const;
};

struct PluginMetadata {
    std::string id;       // dotted lower-case, first part is the kind in plural: "classifiers.sam"
    std::string name;     // human-readable
    std::string version;  // the plugin's own version, "1.0.0"
    int apiVersion = 0;   // the plugin interface version it was built for (must match the IID's "/N")
    std::string kind;     // "classifier", "source", ...
    std::string description;
    Translations nameTranslations;
    Translations descriptionTranslations;
    std::optional<ThresholdInfo> threshold;       // present for classifiers
    std::vector<SourceOptionInfo> sourceOptions;  // sources: the settings they take ("options")
};

// Parses the plugin's own metadata object. Throws Error listing every problem found ("; "-separated).
PluginMetadata parsePluginMetadata(const QJsonObject& json);
// The same from JSON text (for tests and tools); a syntax error is reported with its offset.
PluginMetadata parsePluginMetadata(const QByteArray& jsonText);

// "classifiers.sam": lower-case segments of [a-z0-9_] starting with a letter, at least two, '.'-separated.
bool isValidPluginId(const std::string& id);
// Whether a threshold in `unit` can be shown in `displayUnit`.
bool isKnownUnitConversion(const std::string& unit, const std::string& displayUnit);

}  // namespace spectramap
