#pragma once
// The semantic map as RDF Turtle, after the paper's hierarchy: things -> feature, instanceLabel, shape.
//
//   sm:Thing; sm:Feature and sm:InstanceLabel are subclasses of it; every instanceLabel path segment
//   ("landscape/vegetation/grass") is a class (sm:label_landscape_vegetation_grass, rdfs:subClassOf its
//   parent path, the top ones of sm:InstanceLabel), with rdfs:label the segment. One individual per feature:
//   sm:feature_<id> a sm:Feature, geo:Feature, <its label class>; sm:className, sm:classId, sm:areaM2
//   (xsd:double), sm:colour, sm:frame (one per source frame), sm:meanScore when known, geo:hasGeometry
//   sm:shape_<id>, a geo:Geometry with geo:asWKT (GeoSPARQL wktLiteral, with the EPSG CRS IRI).
// Prefixes: sm: <https://spectramap.org/ontology#>, geo: GeoSPARQL, rdf, rdfs, owl, xsd. Written atomically.
#include <filesystem>
#include <string>

#include "map/semanticmap.h"

namespace spectramap {

inline constexpr const char* kSpectramapOntologyIri = "https://spectramap.org/ontology#";

std::string mapToTurtle(const SemanticMap& map);
void writeMapTurtle(const SemanticMap& map, const std::filesystem::path& path);

// The class local name of an instanceLabel path: "label_" + segments joined by '_'; within a segment
// letters and digits stay, every other byte is %XX (Turtle's PLX), so distinct paths give distinct names.
std::string labelClassName(const std::string& instanceLabelPath);

}  // namespace spectramap
