#include "export/ontologyexport.h"

#include <cpl_conv.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "util/atomicfile.h"

namespace spectramap {

namespace {

std::string escapeLiteral(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out;
}

std::vector<std::string> segments(const std::string& path) {
    std::vector<std::string> out;
    std::string current;
    for (char c : path) {
        if (c == '/') {
            if (!current.empty()) out.push_back(current);
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) out.push_back(current);
    return out;
}

std::string localName(const std::vector<std::string>& parts, std::size_t count) {
    std::string name = "label";
    for (std::size_t i = 0; i < count; ++i) {
        name += '_';
        // Letters and digits as they are, every other byte percent-encoded ('_' too, the separator):
        // reversible, so labels that differ only in punctuation ("a/x y", "a/x_y") keep apart.
        for (char c : parts[i]) {
            const auto byte = static_cast<unsigned char>(c);
            if (std::isalnum(byte) && byte < 0x80) {
                name += c;
            } else {
                char hex[4];
                std::snprintf(hex, sizeof hex, "%%%02X", byte);
                name += hex;
            }
        }
    }
    return name;
}

std::string number(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

}  // namespace

std::string labelClassName(const std::string& instanceLabelPath) {
    const std::vector<std::string> parts = segments(instanceLabelPath);
    return localName(parts, parts.size());
}

std::string mapToTurtle(const SemanticMap& map) {
    std::ostringstream out;
    out << "@prefix sm: <" << kSpectramapOntologyIri << "> .\n"
        << "@prefix geo: <http://www.opengis.net/ont/geosparql#> .\n"
        << "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
        << "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
        << "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
        << "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n\n"
        << "sm:Thing a owl:Class ; rdfs:label \"thing\" .\n"
        << "sm:Feature a owl:Class ; rdfs:subClassOf sm:Thing ; rdfs:label \"feature\" .\n"
        << "sm:InstanceLabel a owl:Class ; rdfs:subClassOf sm:Thing ; rdfs:label \"instance label\" .\n"
        << "sm:Shape a owl:Class ; rdfs:subClassOf sm:Thing , geo:Geometry ; rdfs:label \"shape\" .\n\n";

    // The label hierarchy: every prefix of every feature's path is a class.
    std::set<std::string> written;
    for (const auto& [id, f] : map.features()) {
        const std::vector<std::string> parts = segments(f.instanceLabel);
        for (std::size_t n = 1; n <= parts.size(); ++n) {
            const std::string name = localName(parts, n);
            if (!written.insert(name).second) continue;
            out << "sm:" << name << " a owl:Class ; rdfs:subClassOf "
                << (n == 1 ? std::string("sm:InstanceLabel") : "sm:" + localName(parts, n - 1))
                << " ; rdfs:label \"" << escapeLiteral(parts[n - 1]) << "\" .\n";
        }
    }
    out << "\n";
    const std::string crs =
        "<http://www.opengis.net/def/crs/EPSG/0/" + std::to_string(map.zone().epsg()) + "> ";
    for (const auto& [id, f] : map.features()) {
        const std::string feature = "sm:feature_" + std::to_string(f.id),
                          shape = "sm:shape_" + std::to_string(f.id);
        out << feature << " a sm:Feature , geo:Feature";
        if (!segments(f.instanceLabel).empty()) out << " , sm:" << labelClassName(f.instanceLabel);
        out << " ;\n    sm:classId " << f.classId << " ;\n    sm:className \"" << escapeLiteral(f.className)
            << "\" ;\n    sm:instanceLabel \"" << escapeLiteral(f.instanceLabel) << "\" ;\n    sm:areaM2 \""
            << number(f.areaM2) << "\"^^xsd:double ;\n";
        char colour[8];
        std::snprintf(colour, sizeof colour, "#%02x%02x%02x", f.colour.r, f.colour.g, f.colour.b);
        out << "    sm:colour \"" << colour << "\" ;\n";
        for (int frame : f.frameIds) out << "    sm:frame " << frame << " ;\n";
        if (std::isfinite(f.meanScore))
            out << "    sm:meanScore \"" << number(f.meanScore) << "\"^^xsd:double ;\n";
        out << "    geo:hasGeometry " << shape << " .\n";
        char* wkt = nullptr;
        f.geometry.exportToWkt(&wkt);
        out << shape << " a sm:Shape , geo:Geometry ;\n    geo:asWKT \"" << crs << (wkt ? wkt : "")
            << "\"^^geo:wktLiteral .\n\n";
        CPLFree(wkt);
    }
    return out.str();
}

void writeMapTurtle(const SemanticMap& map, const std::filesystem::path& path) {
    writeFileAtomically(path, mapToTurtle(map));
}

}  // namespace spectramap
