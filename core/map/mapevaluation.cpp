#include "map/mapevaluation.h"

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "evaluate/classmatching.h"
#include "map/rasterize.h"
#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/inputfile.h"
#include "util/uservector.h"

namespace spectramap {

namespace {

struct ClassGeometry {
    std::string className;
    const OGRGeometry* geometry = nullptr;
};

// 0 on class boundaries (a 4-neighbour inside the mask has another label), 255 elsewhere.
cv::Mat boundaryImage(const std::vector<std::uint16_t>& labels, const std::vector<std::uint16_t>& mask, int w,
                      int h) {
    cv::Mat out(h, w, CV_8UC1, cv::Scalar(255));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            if (!mask[i]) continue;
            const bool edge = (x + 1 < w && mask[i + 1] && labels[i + 1] != labels[i]) ||
                              (y + 1 < h && mask[i + w] && labels[i + w] != labels[i]);
            if (edge) out.at<std::uint8_t>(y, x) = 0;
        }
    return out;
}

std::string crsName(const OGRSpatialReference& srs) {
    const char* name = srs.GetName();
    return name && *name ? name : "an unnamed CRS";
}

// Both CRSs known and different: the grids would not line up.
void checkSameCrs(const LabelRaster& truth, const OGRSpatialReference* mapSrs) {
    if (!mapSrs || truth.geo.projectionWkt.empty()) return;
    OGRSpatialReference truthSrs;
    if (truthSrs.importFromWkt(truth.geo.projectionWkt.c_str()) != OGRERR_NONE) return;
    const char* options[] = {"IGNORE_DATA_AXIS_TO_SRS_AXIS_MAPPING=YES", nullptr};
    if (!truthSrs.IsSame(mapSrs, options))
        throw Error("the truth raster is in " + crsName(truthSrs) + " but the map is in " + crsName(*mapSrs) +
                    ": they must share a CRS");
}

// The truth value of every feature's class, matched by name.
std::vector<double> truthValuesOf(const std::vector<ClassGeometry>& features, const LabelRaster& truth) {
    std::map<std::string, int> idOf;
    std::vector<EvaluationClass> classes;
    for (const ClassGeometry& f : features)
        if (!f.className.empty() && idOf.emplace(f.className, static_cast<int>(idOf.size()) + 1).second)
            classes.push_back({idOf[f.className], f.className});
    ClassMatching matching;
    try {
        matching = matchClasses(classes, truth.categories);
    } catch (const std::exception& e) {
        throw Error(std::string("the map's classes do not match the truth's: ") + e.what());
    }
    std::vector<double> values;
    for (const ClassGeometry& f : features)
        values.push_back(f.className.empty() ? 0 : matching.truthValueOf.at(idOf.at(f.className)));
    return values;
}

MapEvaluation compare(const std::vector<ClassGeometry>& features,
                      const std::vector<const OGRGeometry*>& footprints, const LabelRaster& truth) {
    const int w = truth.width, h = truth.height;
    std::vector<const OGRGeometry*> geometries;
    std::vector<double> values;
    const std::vector<double> truthValues = truthValuesOf(features, truth);
    for (std::size_t i = 0; i < features.size(); ++i)
        if (truthValues[i] > 0) {  // a feature without a class name stays unmapped
            geometries.push_back(features[i].geometry);
            values.push_back(truthValues[i]);
        }
    const std::vector<std::uint16_t> mapLabels =
        rasterizeGeometries(geometries, values, w, h, truth.geo.geoTransform);
    const std::vector<std::uint16_t> mask = rasterizeGeometries(
        footprints, std::vector<double>(footprints.size(), 1.0), w, h, truth.geo.geoTransform);
    const double cellM = std::abs(truth.geo.geoTransform[1]);
    const double cellAreaM2 = cellM * std::abs(truth.geo.geoTransform[5]);

    std::map<int, std::array<std::int64_t, 3>> counts;  // value -> truth, map, both
    std::int64_t inside = 0, right = 0;
    for (std::size_t i = 0; i < mapLabels.size(); ++i) {
        if (!mask[i]) continue;
        ++inside;
        const int t = truth.labels[i], m = mapLabels[i];
        if (t == m) ++right;
        if (t) ++counts[t][0];
        if (m) ++counts[m][1];
        if (t && t == m) ++counts[t][2];
    }
    MapEvaluation e;
    e.cellM = cellM;
    e.evaluatedAreaM2 = inside * cellAreaM2;
    e.accuracy = inside ? static_cast<double>(right) / inside : 0;
    for (const auto& [value, c] : counts) {
        ClassAgreement a;
        a.truthValue = value;
        const LabelCategory* cat = truth.category(value);
        a.name = cat ? cat->name : "class " + std::to_string(value);
        a.truthAreaM2 = c[0] * cellAreaM2;
        a.mapAreaM2 = c[1] * cellAreaM2;
        const std::int64_t unionCells = c[0] + c[1] - c[2];
        a.iou = unionCells ? static_cast<double>(c[2]) / unionCells : 0;
        e.classes.push_back(a);
    }

    // Edge position error, both directions, through distance transforms of the boundary images.
    const cv::Mat truthEdges = boundaryImage(truth.labels, mask, w, h);
    const cv::Mat mapEdges = boundaryImage(mapLabels, mask, w, h);
    cv::Mat toTruth, toMap;
    cv::distanceTransform(truthEdges, toTruth, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    cv::distanceTransform(mapEdges, toMap, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    std::vector<float> distances;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (truthEdges.at<std::uint8_t>(y, x) == 0) distances.push_back(toMap.at<float>(y, x));
            if (mapEdges.at<std::uint8_t>(y, x) == 0) distances.push_back(toTruth.at<float>(y, x));
        }
    if (!distances.empty()) {
        double sum = 0;
        for (float d : distances) sum += d;
        e.edgeErrorMeanM = sum / distances.size() * cellM;
        std::sort(distances.begin(), distances.end());
        e.edgeErrorMedianM = distances[distances.size() / 2] * cellM;
        e.edgeErrorP90M = distances[std::min(distances.size() - 1, distances.size() * 9 / 10)] * cellM;
    }
    return e;
}

void checkGeoreferenced(const LabelRaster& truth) {
    if (!truth.geo.hasGeoTransform) throw Error("the truth raster has no georeference");
}

}  // namespace

MapEvaluation evaluateMap(const std::filesystem::path& path, const LabelRaster& truth) {
    gdal::ensureInitialised();
    checkGeoreferenced(truth);
    // Only the GeoPackage that `process` writes: other vector drivers (OGR VRT above all) can read any file.
    gdal::DatasetPtr ds = openUserVector(path, {"GPKG"}, "a map GeoPackage written by process");
    OGRLayer* featureLayer = ds->GetLayerByName("features");
    OGRLayer* footprintLayer = ds->GetLayerByName("footprints");
    if (!featureLayer || !footprintLayer) throwFileError(path, "the map has no features or footprints layer");
    try {
        checkSameCrs(truth, featureLayer->GetSpatialRef());
        std::vector<std::unique_ptr<OGRGeometry>> owned;
        const auto take = [&](OGRFeature* f) -> const OGRGeometry* {
            OGRGeometry* g = f->StealGeometry();
            if (g) owned.emplace_back(g);
            return g;
        };
        std::vector<ClassGeometry> features;
        featureLayer->ResetReading();
        while (OGRFeature* f = featureLayer->GetNextFeature()) {
            const std::string name = f->GetFieldAsString("class_name");
            if (const OGRGeometry* g = take(f)) features.push_back({name, g});
            OGRFeature::DestroyFeature(f);
        }
        std::vector<const OGRGeometry*> footprints;
        footprintLayer->ResetReading();
        while (OGRFeature* f = footprintLayer->GetNextFeature()) {
            if (const OGRGeometry* g = take(f)) footprints.push_back(g);
            OGRFeature::DestroyFeature(f);
        }
        return compare(features, footprints, truth);
    } catch (const Error& e) {
        throwFileError(path, e.what());
    }
}

MapEvaluation evaluateMap(const SemanticMap& map, const LabelRaster& truth) {
    gdal::ensureInitialised();
    checkGeoreferenced(truth);
    OGRSpatialReference mapSrs;
    if (mapSrs.importFromEPSG(map.zone().epsg()) == OGRERR_NONE) checkSameCrs(truth, &mapSrs);
    std::vector<ClassGeometry> features;
    for (const auto& [id, f] : map.features()) features.push_back({f.className, &f.geometry});
    std::vector<OGRPolygon> polygons;
    polygons.reserve(map.footprints().size());
    for (const MapFootprint& fp : map.footprints()) polygons.push_back(fp.polygon());
    std::vector<const OGRGeometry*> footprints;
    for (const OGRPolygon& p : polygons) footprints.push_back(&p);
    return compare(features, footprints, truth);
}

}  // namespace spectramap
