#pragma once
// Typed fields of one JSON object of our file formats (flight, panels), every error naming the file and the
// object ("frame 3", "panel \"white\""). Reading goes through QJsonDocument (jsontext.h writes).
#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "util/error.h"
#include "util/jsontext.h"

namespace spectramap {

// Reads typed fields of one JSON object, naming the file and the object (e.g. "frame 3") in every error.
class JsonFieldReader {
  public:
    JsonFieldReader(const QJsonObject& object, const std::filesystem::path& file, std::string where)
        : object_(object), file_(file), where_(std::move(where)) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throwFileError(file_, where_.empty() ? problem : where_ + ": " + problem);
    }
    bool has(const char* key) const { return object_.contains(QLatin1String(key)); }
    // Present and not null.
    bool hasValue(const char* key) const { return has(key) && !object_.value(QLatin1String(key)).isNull(); }

    QJsonValue require(const char* key) const {
        const QJsonValue value = object_.value(QLatin1String(key));
        if (value.isUndefined()) fail(std::string("\"") + key + "\" is missing");
        if (value.isNull()) fail(std::string("\"") + key + "\" is null");
        return value;
    }
    double number(const char* key) const {
        const QJsonValue value = require(key);
        if (!value.isDouble()) fail(std::string("\"") + key + "\" must be a number");
        return value.toDouble();
    }
    std::optional<double> optionalNumber(const char* key) const {
        if (!has(key) || object_.value(QLatin1String(key)).isNull()) return std::nullopt;
        return number(key);
    }
    int integer(const char* key) const {
        const double value = number(key);
        if (value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max())
            fail(std::string("\"") + key + "\" must be a whole number, not " + json::number(value));
        return static_cast<int>(value);
    }
    std::string string(const char* key) const {
        const QJsonValue value = require(key);
        if (!value.isString()) fail(std::string("\"") + key + "\" must be a string");
        return value.toString().toStdString();
    }
    std::string optionalString(const char* key) const {
        if (!has(key) || object_.value(QLatin1String(key)).isNull()) return {};
        return string(key);
    }
    QJsonObject object(const char* key) const {
        const QJsonValue value = require(key);
        if (!value.isObject()) fail(std::string("\"") + key + "\" must be an object");
        return value.toObject();
    }
    QJsonArray array(const char* key) const {
        const QJsonValue value = require(key);
        if (!value.isArray()) fail(std::string("\"") + key + "\" must be an array");
        return value.toArray();
    }
    std::vector<double> numbers(const char* key) const {
        const QJsonArray values = array(key);
        std::vector<double> out;
        out.reserve(values.size());
        for (qsizetype i = 0; i < values.size(); ++i) {
            if (!values[i].isDouble())
                fail(std::string("\"") + key + "\"[" + std::to_string(i) + "] must be a number");
            out.push_back(values[i].toDouble());
        }
        return out;
    }

  private:
    const QJsonObject& object_;
    const std::filesystem::path& file_;
    std::string where_;
};

}  // namespace spectramap
