// spectramap-cli vectorize --labels LABELS.tif [--height-agl M --fov-deg F [--fov-y-deg F]] [--min-area-m2 A]
//                          [--approx thickness|dp|none] [--tolerance-px T] --out POLYGONS.gpkg
//                          [--filtered-labels OUT.tif] [--edges EDGES.tif] [--json]
// A georeferenced raster (a geotransform, as the class mosaic of process --mosaic has) is vectorised in its
// CRS with its own pixel size, as gdal_polygonize does; a frame's labels without one need the height and FOV.
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <optional>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/labelraster.h"
#include "geo/rastergeoreference.h"
#include "pipeline/framesegmentation.h"
#include "pipelineoptions.h"
#include "segment/edgedetection.h"
#include "segment/polygonstats.h"
#include "segment/regionvectorwriter.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/outputguard.h"

namespace spectramap::cli {

int runVectorize(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Turn a label image into class polygons (one per 4-connected region, with holes): in the raster's "
        "CRS "
        "when it is georeferenced (its geotransform also gives the pixel area), else in pixel-corner "
        "coordinates with the pixel footprint from --height-agl and --fov-deg; optional area filter in "
        "square "
        "metres, topology-preserving polygon approximation.");
    parser.addOption({"labels",
                      "The label raster (GeoTIFF, ENVI classification, any single-band integer raster).",
                      "file"});
    parser.addOption({"height-agl",
                      "Flight height above ground in metres (for the pixel footprint of a raster without "
                      "georeferencing).",
                      "m"});
    parser.addOption({"fov-deg",
                      "Field of view across the image width in degrees (and height, for a square "
                      "sensor); for a raster without georeferencing.",
                      "deg"});
    parser.addOption({"fov-y-deg", "Field of view across the image height, if it differs.", "deg"});
    parser.addOption(
        {"min-area-m2", "Absorb regions smaller than this ground area into a neighbour.", "m2", "0"});
    addApproximationOption(parser);
    parser.addOption(
        {"tolerance-px", "Largest distance of a dropped vertex from its new segment, in pixels.", "px", "2"});
    parser.addOption({"out", "The GeoPackage to write.", "file"});
    parser.addOption({"filtered-labels", "Also write the label raster after the area filter.", "file"});
    parser.addOption(
        {"edges", "Also write the edge image (255 where an 8-neighbour has another label).", "file"});
    parser.addOption({"json", "Print the summary as JSON."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* name : {"labels", "out"})
        if (!requireOption(parser, name, exitCode)) return exitCode;

    double minAreaM2 = 0, tolerancePx = 0;
    if (!parseNumberOption(parser, "min-area-m2", minAreaM2) ||
        !parseNumberOption(parser, "tolerance-px", tolerancePx))
        return kExitUsage;
    const auto approximation = readApproximationOption(parser);
    if (!approximation) return kExitUsage;
    if (minAreaM2 < 0 || tolerancePx < 0) {
        printError("--min-area-m2 and --tolerance-px cannot be negative");
        return kExitUsage;
    }

    RunFiles files;
    files.addInput(pathOption(parser, "labels"), "--labels");
    files.addOutput(pathOption(parser, "out"), "--out");
    for (const char* option : {"filtered-labels", "edges"})
        if (parser.isSet(option))
            files.addOutput(pathOption(parser, option), std::string("--") + option, true);
    files.refuseOverlaps();
    StagedOutputs outputs;  // all or nothing

    const std::filesystem::path labelsPath = pathOption(parser, "labels");
    LabelRaster raster = readLabelRaster(labelsPath);
    std::optional<RasterGeoreference> georeference;
    try {
        georeference = rasterGeoreference(raster.geo, raster.width, raster.height);
    } catch (const Error& e) {
        throwFileError(labelsPath, e.what());
    }
    double pixelAreaM2 = 0;
    if (georeference) {
        pixelAreaM2 = georeference->pixelAreaM2;
        if (parser.isSet("height-agl") || parser.isSet("fov-deg") || parser.isSet("fov-y-deg"))
            std::fprintf(stderr,
                         "note: %s is georeferenced: its geotransform gives the pixel size, so --height-agl "
                         "and --fov-deg are not used\n",
                         labelsPath.c_str());
    } else {
        if (!parser.isSet("height-agl") || !parser.isSet("fov-deg")) {
            printError(labelsPath.string() +
                       ": the raster has no georeferencing (no geotransform), so its pixel footprint needs "
                       "--height-agl and --fov-deg");
            return kExitUsage;
        }
        double heightAglM = 0, fovXDeg = 0;
        if (!parseNumberOption(parser, "height-agl", heightAglM) ||
            !parseNumberOption(parser, "fov-deg", fovXDeg))
            return kExitUsage;
        double fovYDeg = fovXDeg;
        if (parser.isSet("fov-y-deg") && !parseNumberOption(parser, "fov-y-deg", fovYDeg)) return kExitUsage;
        const FrameGeometry frame{raster.width, raster.height, heightAglM, fovXDeg, fovYDeg};
        frame.validate();
        pixelAreaM2 = frame.pixelAreaM2();
    }
    const std::string crs = georeference ? crsLabel(georeference->projectionWkt) : "pixel coordinates";

    QJsonObject summary;
    if (parser.isSet("edges")) {
        LabelRaster edges(LabelImage(raster.width, raster.height));
        std::vector<std::uint8_t> e(raster.labels.size());
        detectEdges(raster.labels.data(), raster.width, raster.height, e.data());
        std::copy(e.begin(), e.end(), edges.labels.begin());
        edges.categories = {{0, "interior", {0, 0, 0}}, {255, "edge", {255, 255, 255}}};
        edges.geo = raster.geo;
        writeLabelRaster(edges, pathOption(parser, "edges"));
    }
    SegmentOptions segment;
    segment.minAreaM2 = minAreaM2;
    segment.approximation = *approximation;
    segment.tolerancePx = tolerancePx;
    segment.validateWithGeos = true;  // a safety net worth its few milliseconds before writing
    // The labels move into the stage; --filtered-labels writes the stage's back.
    const FrameSegmentation segmented = segmentFrame(std::move(raster.image()), pixelAreaM2, segment);
    const RegionMap& map = segmented.regions;
    summary["regions"] = segmented.filter.regionsBefore;
    summary["regions_ms"] = segmented.times.regionsMs;
    if (minAreaM2 > 0) {
        summary["filter_ms"] = segmented.times.filterMs;
        summary["regions_absorbed"] = segmented.filter.regionsAbsorbed;
        summary["pixels_relabelled"] = static_cast<double>(segmented.filter.pixelsRelabelled);
        summary["regions_after_filter"] = map.regionCount();
    }
    const std::vector<Region>& polygons = segmented.polygons;
    if (*approximation) {
        summary["approximation_ms"] = segmented.times.approximationMs;
        summary["arcs_refined"] = segmented.approximation.arcsRefined;
        const ApproximationReport report = compareApproximation(map.toRegions(), polygons, true);
        summary["vertices_before"] = static_cast<double>(report.verticesBefore);
        summary["vertices_after"] = static_cast<double>(report.verticesAfter);
        summary["area_change_px"] = report.areaChangePx;
        summary["hausdorff_max_px"] = report.maxHausdorffPx;
        summary["hausdorff_mean_px"] = report.meanHausdorffPx;
    }
    RegionVectorOptions vectorOptions;
    vectorOptions.categories = raster.categories;
    vectorOptions.pixelAreaM2 = pixelAreaM2;
    vectorOptions.georeference = georeference;
    writeRegionsGeoPackage(pathOption(parser, "out"), polygons, vectorOptions);
    summary["pixel_area_m2"] = pixelAreaM2;
    summary["georeferenced"] = georeference.has_value();
    summary["crs"] = QString::fromStdString(crs);
    summary["polygons"] = static_cast<int>(polygons.size());
    summary["out"] = parser.value("out");
    if (parser.isSet("filtered-labels")) {
        raster.labels = map.labels;
        writeLabelRaster(raster, pathOption(parser, "filtered-labels"));
        summary["filtered_labels"] = parser.value("filtered-labels");
    }
    outputs.commit();

    if (parser.isSet("json")) {
        std::printf("%s", QJsonDocument(summary).toJson(QJsonDocument::Indented).constData());
    } else {
        std::printf("%d regions", summary["regions"].toInt());
        if (summary.contains("regions_after_filter"))
            std::printf(", %d after the area filter (%.3g m^2 = %.1f pixels)",
                        summary["regions_after_filter"].toInt(), minAreaM2, minAreaM2 / pixelAreaM2);
        std::printf("\n");
        if (summary.contains("vertices_before"))
            std::printf("%s approximation at %.2f px: %.0f -> %.0f vertices, Hausdorff max %.2f px\n",
                        approximationChoiceName(*approximation).c_str(), tolerancePx,
                        summary["vertices_before"].toDouble(), summary["vertices_after"].toDouble(),
                        summary["hausdorff_max_px"].toDouble());
        std::printf("wrote %d polygons to %s (%s, pixel %.6g m^2)\n", summary["polygons"].toInt(),
                    pathOption(parser, "out").c_str(), crs.c_str(), pixelAreaM2);
    }
    return kExitOk;
}

}  // namespace spectramap::cli
