#pragma once
// QGIS layer styles for the exported map, so that a GeoPackage or Shapefile opens with the class colours
// instead of one colour for all: a categorized renderer on class_id, one category per class, labelled with
// the class name. The QML is what QGIS reads from a GeoPackage's layer_styles table and from a Shapefile's
// sidecar "<name>.qml".
#include <string>
#include <vector>

#include "map/semanticmap.h"

namespace spectramap {

struct StyleCategory {
    int classId = 0;
    std::string label;
    Rgb8 colour;
};

// The library's classes, plus any class id the features carry that the library lacks (in the feature's
// colour), sorted by class id.
std::vector<StyleCategory> mapStyleCategories(const SemanticMap& map);
// A QGIS QML document: a categorizedSymbol renderer on `attribute` with one filled symbol per category.
std::string categorizedStyleQml(const std::vector<StyleCategory>& categories, const std::string& attribute);
// A QGIS QML document drawing polygons as outlines only (the frame footprints).
std::string outlineStyleQml(const Rgb8& colour);

}  // namespace spectramap
