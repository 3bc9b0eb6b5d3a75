#include "plugin/pluginmetadata.h"

#include <QJsonDocument>
#include <QJsonParseError>
#include <QJsonValue>
#include <QRegularExpression>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "util/error.h"

namespace spectramap {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Collects every problem so a plugin author fixes them all in one round.
class Problems {
  public:
    void add(std::string problem) { list_.push_back(std::move(problem)); }
    bool empty() const { return list_.empty(); }
    std::string joined() const {
        std::string text;
        for (const auto& p : list_) text += (text.empty() ? "" : "; ") + p;
        return text;
    }

  private:
    std::vector<std::string> list_;
};

std::string num(double value) {
    return QString::number(value, 'g', 10).toStdString();
}

std::string typeName(const QJsonValue& value) {
    switch (value.type()) {
        case QJsonValue::Null:
            return "null";
        case QJsonValue::Bool:
            return "a boolean";
        case QJsonValue::Double:
            return "a number";
        case QJsonValue::String:
            return "a string";
        case QJsonValue::Array:
            return "an array";
        case QJsonValue::Object:
            return "an object";
        case QJsonValue::Undefined:
            break;
    }
    return "nothing";
}

std::string requireString(const QJsonObject& json, const char* key, const std::string& where,
                          Problems& problems) {
    const QJsonValue value = json.value(key);
    if (value.isUndefined()) {
        problems.add("missing '" + where + key + "' (a string)");
    } else if (!value.isString()) {
        problems.add("'" + where + key + "' must be a string, not " + typeName(value));
    } else if (value.toString().trimmed().isEmpty()) {
        problems.add("'" + where + key + "' is empty");
    } else {
        return value.toString().toStdString();
    }
    return {};
}

std::string optionalString(const QJsonObject& json, const char* key, const std::string& where,
                           Problems& problems) {
    const QJsonValue value = json.value(key);
    if (value.isUndefined()) return {};
    if (!value.isString()) {
        problems.add("'" + where + key + "' must be a string, not " + typeName(value));
        return {};
    }
    return value.toString().toStdString();
}

std::optional<double> requireNumber(const QJsonObject& json, const char* key, const std::string& where,
                                    Problems& problems) {
    const QJsonValue value = json.value(key);
    if (value.isUndefined()) {
        problems.add("missing '" + where + key + "' (a number)");
    } else if (!value.isDouble()) {
        problems.add("'" + where + key + "' must be a number, not " + typeName(value));
    } else {
        return value.toDouble();  // QJsonDocument never yields NaN/inf from text
    }
    return std::nullopt;
}

// "key[xx]" entries: the translations of key.
Translations parseTranslations(const QJsonObject& json, const char* key, const std::string& where,
                               Problems& problems) {
    static const QRegularExpression pattern("^([A-Za-z]+)\\[([^\\]]*)\\]$");
    static const QRegularExpression localePattern("^[a-z]{2,3}(_[A-Z]{2})?$");
    Translations translations;
    for (auto it = json.begin(); it != json.end(); ++it) {
        const QRegularExpressionMatch match = pattern.match(it.key());
        if (!match.hasMatch() || match.captured(1) != QLatin1String(key)) continue;
        const std::string locale = match.captured(2).toStdString();
        const std::string name = where + it.key().toStdString();
        if (!localePattern.match(match.captured(2)).hasMatch())
            problems.add("'" + name + "': '" + locale + "' is not a locale like 'de' or 'pt_BR'");
        else if (!it.value().isString() || it.value().toString().trimmed().isEmpty())
            problems.add("'" + name + "' must be a non-empty string");
        else
            translations[locale] = it.value().toString().toStdString();
    }
    return translations;
}

int parseApiVersion(const QJsonObject& json, Problems& problems) {
    const QJsonValue value = json.value("apiVersion");
    if (value.isUndefined()) {
        problems.add(
            "missing 'apiVersion' (an integer: the plugin interface version the plugin was built for)");
        return 0;
    }
    const double number = value.toDouble(std::numeric_limits<double>::quiet_NaN());
    if (!value.isDouble() || number != std::floor(number) || number < 1 ||
        number > std::numeric_limits<int>::max()) {
        problems.add("'apiVersion' must be a positive integer, not " +
                     (value.isDouble() ? num(number) : typeName(value)));
        return 0;
    }
    return static_cast<int>(number);
}

std::optional<ThresholdInfo> parseThreshold(const QJsonObject& json, Problems& problems) {
    const QJsonValue value = json.value("threshold");
    if (value.isUndefined()) {
        problems.add(
            "missing 'threshold' (classifier plugins describe their threshold's unit, range and default)");
        return std::nullopt;
    }
    if (!value.isObject()) {
        problems.add("'threshold' must be an object, not " + typeName(value));
        return std::nullopt;
    }
    const QJsonObject t = value.toObject();
    const std::string where = "threshold.";
    Problems local;
    ThresholdInfo info;
    info.unit = requireString(t, "unit", where, local);
    info.displayUnit = optionalString(t, "displayUnit", where, local);
    if (info.displayUnit.empty()) info.displayUnit = info.unit;
    info.description = requireString(t, "description", where, local);
    info.descriptionTranslations = parseTranslations(t, "description", where, local);
    const auto min = requireNumber(t, "min", where, local);
    const auto max = requireNumber(t, "max", where, local);
    const auto def = requireNumber(t, "default", where, local);
    if (min && max && !(*min < *max))
        local.add("'threshold.min' (" + num(*min) + ") must be below 'threshold.max' (" + num(*max) + ")");
    if (min && max && def && (*def < *min || *def > *max))
        local.add("'threshold.default' (" + num(*def) + ") is outside min..max");
    if (!info.unit.empty() && !isKnownUnitConversion(info.unit, info.displayUnit))
        local.add("'threshold.displayUnit' '" + info.displayUnit + "' cannot be converted from unit '" +
                  info.unit + "' (use the same unit, or rad with deg)");
    if (!local.empty()) {
        problems.add(local.joined());
        return std::nullopt;
    }
    info.min = *min;
    info.max = *max;
    info.defaultValue = *def;
    return info;
}

}  // namespace

double ThresholdInfo::toDisplay(double value) const {
    return unit == "rad" && displayUnit == "deg" ? value * kDegPerRad : value;
}

double ThresholdInfo::fromDisplay(double displayValue) const {
    return unit == "rad" && displayUnit == "deg" ? displayValue / kDegPerRad : displayValue;
}

std::string translated(const std::string& text, const Translations& translations, const std::string& locale) {
    if (const auto exact = translations.find(locale); exact != translations.end()) return exact->second;
    if (const auto language = translations.find(locale.substr(0, locale.find('_')));
        language != translations.end())
        return language->second;
    return text;
}

bool isValidPluginId(const std::string& id) {
    static const QRegularExpression pattern("^[a-z][a-z0-9_]*(\\.[a-z][a-z0-9_]*)+$");
    return pattern.match(QString::fromStdString(id)).hasMatch();
}

bool isKnownUnitConversion(const std::string& unit, const std::string& displayUnit) {
    return unit == displayUnit || (unit == "rad" && displayUnit == "deg");
}

PluginMetadata parsePluginMetadata(const QJsonObject& json) {
    Problems problems;
    PluginMetadata meta;
    if (json.isEmpty()) throw Error("invalid plugin metadata: empty (is Q_PLUGIN_METADATA missing FILE?)");

    meta.id = requireString(json, "id", "", problems);
    meta.name = requireString(json, "name", "", problems);
    meta.version = requireString(json, "version", "", problems);
    meta.apiVersion = parseApiVersion(json, problems);
    meta.kind = requireString(json, "kind", "", problems);
    meta.description = optionalString(json, "description", "", problems);
    meta.nameTranslations = parseTranslations(json, "name", "", problems);
    meta.descriptionTranslations = parseTranslations(json, "description", "", problems);

    if (!meta.id.empty() && !isValidPluginId(meta.id)) {
        problems.add("id '" + meta.id + "' is not a dotted lower-case id like 'classifiers.sam'");
    } else if (!meta.id.empty() && !meta.kind.empty() && meta.id.rfind(meta.kind + "s.", 0) != 0) {
        // The prefix keeps ids of different kinds apart and readable in logs ("sources.replay").
        problems.add("id '" + meta.id + "' of a " + meta.kind + " plugin must start with '" + meta.kind +
                     "s.'");
    }
    static const QRegularExpression versionPattern("^[0-9]+(\\.[0-9]+)*([-+][0-9A-Za-z.+-]+)?$");
    if (!meta.version.empty() && !versionPattern.match(QString::fromStdString(meta.version)).hasMatch())
        problems.add("version '" + meta.version + "' is not like '1.0.0'");
    if (meta.kind == "classifier") meta.threshold = parseThreshold(json, problems);
    if (meta.kind == "source") {
        std::vector<std::string> optionProblems;
        meta.sourceOptions = parseSourceOptions(json.value("options"), optionProblems);
        for (std::string& problem : optionProblems) problems.add(std::move(problem));
    }

    if (!problems.empty()) throw Error("invalid plugin metadata: " + problems.joined());
    return meta;
}

PluginMetadata parsePluginMetadata(const QByteArray& jsonText) {
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(jsonText, &error);
    if (error.error != QJsonParseError::NoError)
        throw Error("invalid plugin metadata: JSON syntax error at offset " + std::to_string(error.offset) +
                    ": " + error.errorString().toStdString());
    if (!document.isObject()) throw Error("invalid plugin metadata: the top level must be an object");
    return parsePluginMetadata(document.object());
}

}  // namespace spectramap
