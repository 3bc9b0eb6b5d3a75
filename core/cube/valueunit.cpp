#include "cube/valueunit.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

namespace spectramap {

namespace {

// GDAL hands ENVI keys over with '_' for ' ' ("reflectance_scale_factor"); other sources keep the spaces.
std::string normalisedKey(std::string key) {
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return c == ' ' ? '_' : static_cast<char>(std::tolower(c)); });
    return key;
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t{}");
    if (first == std::string::npos) return {};
    return text.substr(first, text.find_last_not_of(" \t{}") - first + 1);
}

bool isIntegerType(SampleType type, const std::string& sourceType) {
    if (!sourceType.empty()) {
        const std::string t = lower(sourceType);
        return t.find("float") == std::string::npos && t.find("double") == std::string::npos &&
               t.find("single") == std::string::npos && t.find("real") == std::string::npos;
    }
    return type != SampleType::Float32;
}

}  // namespace

ValueUnit valueUnitOf(const CubeMetadata& metadata, SampleType sampleType) {
    std::string unitText;
    std::string scaleText;
    for (const auto& [key, value] : metadata.sourceFields) {
        const std::string k = normalisedKey(key);
        if (k == "data_units" || k == "data_unit" || k == "units" || k == "unit" || k == "radiance_units")
            unitText = trimmed(value);
        else if (k == "reflectance_scale_factor")
            scaleText = trimmed(value);
    }
    ValueUnit result;
    if (!unitText.empty()) {
        const std::string u = lower(unitText);
        result.unit = unitText;
        if (u.find("reflect") != std::string::npos)
            result.kind = ValueUnit::Kind::Reflectance;
        else if (u.find("radiance") != std::string::npos || u.find("w/") != std::string::npos ||
                 u.find("w m") != std::string::npos || u.find("w.m") != std::string::npos)
            result.kind = ValueUnit::Kind::Radiance;
        else if (u == "dn" || u.find("digital") != std::string::npos || u == "counts")
            result.kind = ValueUnit::Kind::DigitalNumber;
        else
            result.kind = ValueUnit::Kind::Other;
    }
    if (!scaleText.empty() &&
        (result.kind == ValueUnit::Kind::Unknown || result.kind == ValueUnit::Kind::Reflectance)) {
        char* end = nullptr;
        const double factor = std::strtod(scaleText.c_str(), &end);
        if (end != scaleText.c_str() && factor > 0) {
            result.kind = ValueUnit::Kind::Reflectance;
            result.reflectanceScale = factor;
        }
    }
    if (result.kind == ValueUnit::Kind::Unknown && isIntegerType(sampleType, metadata.sourceSampleType))
        result.kind = ValueUnit::Kind::DigitalNumber;
    return result;
}

}  // namespace spectramap
