#pragma once
// The stitched map against a ground-truth class raster (the demo flight's truth.tif): per-class IoU and
// areas, and how far feature edges lie from the true edges.
//
// The map is rasterised onto the truth grid (a cell takes the class of the feature covering its centre) and
// compared inside the frames' footprints only. Classes are matched by name (truth categories vs. the map's
// class names, as matchClasses does: case-insensitive, refused with both lists when a map class is not among
// the truth's or the truth has no names), so the library's ids need not be the truth's. Edge error: for every
// cell on a class boundary in one raster, the distance to the nearest boundary cell of the other (both
// directions pooled), in metres.
#include <filesystem>
#include <string>
#include <vector>

#include "cube/labelraster.h"
#include "map/semanticmap.h"

namespace spectramap {

struct ClassAgreement {
    int truthValue = 0;
    std::string name;
    double iou = 0;
    double truthAreaM2 = 0;
    double mapAreaM2 = 0;
};

struct MapEvaluation {
    std::vector<ClassAgreement> classes;  // truth categories present in the footprints or the map, 0 excluded
    double evaluatedAreaM2 = 0;           // truth cells inside the footprints
    double accuracy = 0;                  // fraction of those cells with the right class
    double edgeErrorMeanM = 0;
    double edgeErrorMedianM = 0;
    double edgeErrorP90M = 0;
    double cellM = 0;
};

// map: a GeoPackage (or any OGR source) with the layers "features" (class_name) and "footprints", in the
// truth's CRS. Throws Error naming the file.
MapEvaluation evaluateMap(const std::filesystem::path& map, const LabelRaster& truth);
// The map in memory (the workstation's processed flight), the same comparison. Throws Error when the truth
// has no georeference or another CRS than the map, or the classes do not match.
MapEvaluation evaluateMap(const SemanticMap& map, const LabelRaster& truth);

}  // namespace spectramap
