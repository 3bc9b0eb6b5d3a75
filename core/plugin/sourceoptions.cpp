#include "plugin/sourceoptions.h"

#include <QJsonArray>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <set>

#include "util/error.h"

namespace spectramap {

namespace {

using Type = SourceOptionInfo::Type;

std::optional<Type> typeFromName(const std::string& name) {
    for (Type t :
         {Type::String, Type::Path, Type::Folder, Type::Number, Type::Integer, Type::Boolean, Type::Choice})
        if (sourceOptionTypeName(t) == name) return t;
    return std::nullopt;
}

bool validKey(const std::string& key) {
    if (key.empty() || key.front() < 'a' || key.front() > 'z' || key.back() == '-') return false;
    for (char c : key)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
    return true;
}

// Why `value` is not a valid value of `option`; empty when it is.
std::string valueProblem(const SourceOptionInfo& option, const std::string& value) {
    switch (option.type) {
        case Type::String:
        case Type::Path:
        case Type::Folder:
            return {};
        case Type::Boolean:
            return value == "true" || value == "false" ? std::string() : "is true or false";
        case Type::Choice: {
            for (const std::string& allowed : option.allowedValues)
                if (allowed == value) return {};
            std::string list;
            for (const std::string& allowed : option.allowedValues)
                list += (list.empty() ? "" : ", ") + allowed;
            return "is one of " + list;
        }
        case Type::Number:
        case Type::Integer: {
            std::size_t used = 0;
            double number = 0;
            try {
                number = std::stod(value, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            const bool integer = option.type == Type::Integer;
            if (used == 0 || used != value.size() || !std::isfinite(number) ||
                (integer && number != std::floor(number)))
                return integer ? "wants a whole number" : "wants a number";
            const std::string unit = option.unit.empty() ? "" : " " + option.unit;
            if (option.min && number < *option.min)
                return "must be at least " + std::to_string(*option.min) + unit;
            if (option.max && number > *option.max)
                return "must be at most " + std::to_string(*option.max) + unit;
            return {};
        }
    }
    return {};
}

std::optional<SourceRequest::Target> targetFromName(const std::string& name) {
    using T = SourceRequest::Target;
    for (T t : {T::Recording, T::Camera, T::SimulatedCamera})
        if (sourceTargetName(t) == name) return t;
    return std::nullopt;
}

std::vector<SourceRequest::Target> parseTargets(const QJsonValue& json, const std::string& named,
                                                std::vector<std::string>& problems) {
    std::vector<SourceRequest::Target> targets;
    if (json.isUndefined()) return targets;  // every target
    const std::string wanted = named + ": 'targets' lists recording, camera or simulated-camera";
    if (!json.isArray() || json.toArray().isEmpty()) {
        problems.push_back(wanted + " (leave it out for all)");
        return targets;
    }
    for (const QJsonValue& v : json.toArray()) {
        const auto target = targetFromName(v.toString().toStdString());
        if (!v.isString() || !target) {
            problems.push_back(
                wanted + ", not " +
                (v.isString() ? "'" + v.toString().toStdString() + "'" : std::string("a non-string")));
            continue;
        }
        if (std::find(targets.begin(), targets.end(), *target) == targets.end()) targets.push_back(*target);
    }
    return targets;
}

std::string targetList(const std::vector<SourceRequest::Target>& targets) {
    std::string text;
    for (SourceRequest::Target t : targets) text += (text.empty() ? "" : ", ") + sourceTargetName(t);
    return text;
}

std::string joined(const std::vector<std::string>& parts) {
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : "; ") + part;
    return text;
}

}  // namespace

std::string sourceOptionTypeName(SourceOptionInfo::Type type) {
    switch (type) {
        case Type::String:
            return "string";
        case Type::Path:
            return "path";
        case Type::Folder:
            return "folder";
        case Type::Number:
            return "number";
        case Type::Integer:
            return "integer";
        case Type::Boolean:
            return "bool";
        case Type::Choice:
            return "choice";
    }
    return "string";
}

bool isFileSystemOption(const SourceOptionInfo& option) {
    return option.type == Type::Path || option.type == Type::Folder;
}

std::vector<SourceOptionInfo> parseSourceOptions(const QJsonValue& json, std::vector<std::string>& problems) {
    std::vector<SourceOptionInfo> options;
    if (json.isUndefined()) return options;  // a source with no settings
    if (!json.isArray()) {
        problems.push_back("'options' must be an array of objects");
        return options;
    }
    std::set<std::string> keys;
    const QJsonArray array = json.toArray();
    for (qsizetype i = 0; i < array.size(); ++i) {
        const std::string where = "'options[" + std::to_string(i) + "]";
        if (!array[i].isObject()) {
            problems.push_back(where + "' must be an object");
            continue;
        }
        const QJsonObject o = array[i].toObject();
        SourceOptionInfo option;
        option.key = o.value("key").toString().toStdString();
        if (!validKey(option.key)) {
            problems.push_back(where + ".key' '" + option.key +
                               "' is not a lower-case key like 'integration-ms'");
            continue;
        }
        const std::string named = "option '" + option.key + "'";
        if (!keys.insert(option.key).second) problems.push_back("duplicate " + named);
        const auto type = typeFromName(o.value("type").toString().toStdString());
        if (!type) {
            problems.push_back(named + ": 'type' is string, path, folder, number, integer, bool or choice");
            continue;
        }
        option.type = *type;
        option.unit = o.value("unit").toString().toStdString();
        option.description = o.value("description").toString().toStdString();
        if (option.description.empty()) problems.push_back(named + ": missing 'description'");
        for (auto it = o.begin(); it != o.end(); ++it) {
            const std::string name = it.key().toStdString();
            if (name.rfind("description[", 0) == 0 && name.back() == ']')
                option.descriptionTranslations[name.substr(12, name.size() - 13)] =
                    it.value().toString().toStdString();
        }
        for (const char* bound : {"min", "max"}) {
            const QJsonValue v = o.value(bound);
            if (v.isUndefined()) continue;
            if (!v.isDouble() || (option.type != Type::Number && option.type != Type::Integer)) {
                problems.push_back(named + ": '" + bound + "' is a number, for number and integer options");
                continue;
            }
            (std::string(bound) == "min" ? option.min : option.max) = v.toDouble();
        }
        if (option.type == Type::Choice) {
            for (const QJsonValue& v : o.value("values").toArray())
                if (v.isString()) option.allowedValues.push_back(v.toString().toStdString());
            if (option.allowedValues.empty())
                problems.push_back(named + ": a choice lists its 'values' (strings)");
        }
        const QJsonValue def = o.value("default");
        if (def.isString()) {
            option.defaultValue = def.toString().toStdString();
        } else if (def.isDouble()) {
            option.defaultValue = QString::number(def.toDouble(), 'g', 17).toStdString();
        } else if (def.isBool()) {
            option.defaultValue = def.toBool() ? "true" : "false";
        } else if (!def.isUndefined() && !def.isNull()) {
            problems.push_back(named + ": 'default' must be a string, number or bool");
        }
        option.targets = parseTargets(o.value("targets"), named, problems);
        if (option.defaultValue) {
            const std::string problem = valueProblem(option, *option.defaultValue);
            if (!problem.empty())
                problems.push_back(named + ": its default '" + *option.defaultValue + "' " + problem);
        }
        options.push_back(std::move(option));
    }
    return options;
}

bool sourceOptionAppliesTo(const SourceOptionInfo& option, SourceRequest::Target target) {
    return option.targets.empty() ||
           std::find(option.targets.begin(), option.targets.end(), target) != option.targets.end();
}

std::vector<SourceOptionInfo> sourceOptionsFor(const std::vector<SourceOptionInfo>& declared,
                                               SourceRequest::Target target) {
    std::vector<SourceOptionInfo> options;
    for (const SourceOptionInfo& option : declared)
        if (sourceOptionAppliesTo(option, target)) options.push_back(option);
    return options;
}

SourceOptions resolveSourceOptions(const std::vector<SourceOptionInfo>& declared, const SourceOptions& given,
                                   SourceRequest::Target target) {
    std::vector<std::string> problems;
    SourceOptions resolved;
    for (const auto& entry : given) {
        const std::string& key = entry.first;  // (a lambda may not capture a structured binding in clang 14)
        const std::string& value = entry.second;
        const auto option = std::find_if(declared.begin(), declared.end(),
                                         [&](const SourceOptionInfo& o) { return o.key == key; });
        if (option == declared.end()) {
            std::string known;
            for (const SourceOptionInfo& o : sourceOptionsFor(declared, target))
                known += (known.empty() ? "" : ", ") + o.key;
            problems.push_back("unknown option '" + key + "' (it takes: " + (known.empty() ? "none" : known) +
                               ")");
            continue;
        }
        if (!sourceOptionAppliesTo(*option, target)) {
            problems.push_back("option '" + key + "' is not for a " + sourceTargetName(target) +
                               " (only for: " + targetList(option->targets) + ")");
            continue;
        }
        const std::string problem = valueProblem(*option, value);
        if (!problem.empty()) {
            problems.push_back("option '" + key + "' " + problem + ", not '" + value + "'");
            continue;
        }
        resolved[key] = value;
    }
    if (!problems.empty()) throw Error(joined(problems));
    for (const SourceOptionInfo& option : declared)
        if (option.defaultValue && !resolved.count(option.key) && sourceOptionAppliesTo(option, target))
            resolved[option.key] = *option.defaultValue;
    return resolved;
}

bool sourceOptionIsSet(const SourceOptions& options, const std::string& key) {
    return options.count(key) != 0;
}

std::string sourceOptionText(const SourceOptions& options, const std::string& key) {
    const auto it = options.find(key);
    if (it == options.end()) throw Error("the source option '" + key + "' is not set");
    return it->second;
}

double sourceOptionNumber(const SourceOptions& options, const std::string& key) {
    const std::string text = sourceOptionText(options, key);
    try {
        return std::stod(text);
    } catch (const std::exception&) {
        throw Error("the source option '" + key + "' is not a number: '" + text + "'");
    }
}

}  // namespace spectramap
