#include "map/mapevaluation.h"

#include <gdal_alg.h>
#include <ogrsf_frmts.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/inputfile.h"

namespace spectramap {

namespace {

// Burns the layer's geometries (value per feature) into a fresh grid like the truth's.
std::vector<std::uint16_t> burn(OGRLayer* layer, const LabelRaster& truth,
                                const std::map<std::string, int>& values, bool constantOne,
                                const std::filesystem::path& path) {
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    gdal::DatasetPtr ds(mem->Create("", truth.width, truth.height, 1, GDT_UInt16, nullptr));
    if (!ds) throw Error(gdal::lastError("cannot create an in-memory raster"));
    std::array<double, 6> gt = truth.geo.geoTransform;
    ds->SetGeoTransform(gt.data());
    std::vector<OGRGeometryH> geometries;
    std::vector<double> burnValues;
    layer->ResetReading();
    while (OGRFeature* f = layer->GetNextFeature()) {
        int value = 1;
        if (!constantOne) {
            auto it = values.find(f->GetFieldAsString("class_name"));
            value = it == values.end() ? 0 : it->second;
        }
        if (value > 0 && f->GetGeometryRef()) {
            geometries.push_back(OGRGeometry::ToHandle(f->StealGeometry()));
            burnValues.push_back(value);
        }
        OGRFeature::DestroyFeature(f);
    }
    int band = 1;
    CPLErr err = CE_None;
    if (!geometries.empty())
        err = GDALRasterizeGeometries(ds.get(), 1, &band, static_cast<int>(geometries.size()),
                                      geometries.data(), nullptr, nullptr, burnValues.data(), nullptr,
                                      nullptr, nullptr);
    for (OGRGeometryH g : geometries) OGR_G_DestroyGeometry(g);
    if (err != CE_None) throwFileError(path, gdal::lastError("cannot rasterize the map"));
    std::vector<std::uint16_t> out(static_cast<std::size_t>(truth.width) * truth.height);
    if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, truth.width, truth.height, out.data(), truth.width,
                                       truth.height, GDT_UInt16, 0, 0) != CE_None)
        throw Error(gdal::lastError("cannot read the rasterized map"));
    return out;
}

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

}  // namespace

MapEvaluation evaluateMap(const std::filesystem::path& path, const LabelRaster& truth) {
    gdal::ensureInitialised();
    if (!truth.geo.hasGeoTransform) throw Error("the truth raster has no georeference");
    requireRegularFile(path);
    // Only the GeoPackage that `process` writes: other vector drivers (OGR VRT above all) can read any file.
    const char* const drivers[] = {"GPKG", nullptr};
    gdal::DatasetPtr ds(static_cast<GDALDataset*>(
        GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers, nullptr, nullptr)));
    if (!ds) throwFileError(path, gdal::lastError("cannot open the map (a GeoPackage written by process)"));
    OGRLayer* features = ds->GetLayerByName("features");
    OGRLayer* footprints = ds->GetLayerByName("footprints");
    if (!features || !footprints) throwFileError(path, "the map has no features or footprints layer");
    std::map<std::string, int> values;
    for (const LabelCategory& c : truth.categories) values[c.name] = c.value;

    const int w = truth.width, h = truth.height;
    const std::vector<std::uint16_t> mapLabels = burn(features, truth, values, false, path);
    const std::vector<std::uint16_t> mask = burn(footprints, truth, values, true, path);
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

}  // namespace spectramap
