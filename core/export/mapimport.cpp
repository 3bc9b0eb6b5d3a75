#include "export/mapimport.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <memory>
#include <sstream>

#include "export/mapexport.h"
#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/uservector.h"
#include "util/utctime.h"

namespace spectramap {

namespace {

int requiredField(OGRLayer* layer, const char* name, const std::string& where) {
    const int index = layer->GetLayerDefn()->GetFieldIndex(name);
    if (index < 0) throw Error(where + ": the layer has no field \"" + name + "\"");
    return index;
}

OGRMultiPolygon asMultiPolygon(const OGRGeometry* g, const std::string& where) {
    if (!g) throw Error(where + ": a feature has no geometry");
    const auto type = wkbFlatten(g->getGeometryType());
    if (type == wkbMultiPolygon) return *g->toMultiPolygon();
    if (type == wkbPolygon) {
        OGRMultiPolygon out;
        out.addGeometry(g->toPolygon());
        return out;
    }
    throw Error(where + ": a feature's geometry is " + OGRGeometryTypeToName(type) + ", not polygonal");
}

std::set<int> parseFrameIds(const std::string& text) {
    std::set<int> ids;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ','))
        if (item.find_first_not_of(" ") != std::string::npos) ids.insert(std::stoi(item));
    return ids;
}

// The frame's ground centre (the ownership rule's site) is not stored. Flat ground's 4 corners: their mean,
// as maps have always been read back. A terrain outline's vertices crowd where the ground bends, so their
// mean leans there: the outline's area centroid instead.
UtmPoint storedCentre(const OGRPolygon& polygon, const std::vector<UtmPoint>& outline) {
    UtmPoint centre;
    if (outline.size() > 4) {
        OGRPoint centroid;
        if (polygon.Centroid(&centroid) == OGRERR_NONE && !centroid.IsEmpty())
            return {centroid.getX(), centroid.getY()};
    }
    const double n = static_cast<double>(outline.size());
    for (const UtmPoint& p : outline) {
        centre.eastingM += p.eastingM / n;
        centre.northingM += p.northingM / n;
    }
    return centre;
}

}  // namespace

SemanticMap readMapGeoPackage(const std::filesystem::path& path) {
    const std::string where = path.string();
    // Only the GeoPackage a map is written to: it alone holds both layers in the map CRS.
    gdal::DatasetPtr ds =
        openUserVector(path, {"GPKG"}, "a map GeoPackage (written by process or the workstation)");
    OGRLayer* features = ds->GetLayerByName(kMapFeaturesLayer);
    OGRLayer* footprints = ds->GetLayerByName(kMapFootprintsLayer);
    if (!features || !footprints)
        throw Error(where + ": not a Spectramap map (layers features and footprints)");
    const OGRSpatialReference* srs = features->GetSpatialRef();
    const char* code = srs ? srs->GetAuthorityCode(nullptr) : nullptr;
    const int epsg = code ? std::atoi(code) : 0;
    const std::optional<UtmZone> mapZone = UtmZone::fromEpsg(epsg);
    if (!mapZone)
        throw Error(where + ": the map CRS is not a WGS 84 / UTM zone (EPSG " + std::to_string(epsg) + ")");
    const UtmZone zone = *mapZone;

    std::vector<MapFootprint> storedFootprints;
    {
        const int frameField = requiredField(footprints, "frame_id", where);
        const int timeField = requiredField(footprints, "time_utc", where);
        const int gsdField = requiredField(footprints, "gsd_m", where);
        footprints->ResetReading();
        while (std::unique_ptr<OGRFeature> f{footprints->GetNextFeature()}) {
            MapFootprint fp;
            fp.frameId = f->GetFieldAsInteger(frameField);
            fp.timeUtcMs = parseUtcTime(f->GetFieldAsString(timeField)).value_or(0);
            fp.gsdM = f->GetFieldAsDouble(gsdField);
            const OGRGeometry* g = f->GetGeometryRef();
            if (!g || wkbFlatten(g->getGeometryType()) != wkbPolygon)
                throw Error(where + ": footprint of frame " + std::to_string(fp.frameId) +
                            " is not a polygon");
            const OGRLinearRing* ring = g->toPolygon()->getExteriorRing();
            const int n = ring ? ring->getNumPoints() - 1 : 0;  // the ring repeats its first point
            if (n < 3)
                throw Error(where + ": footprint of frame " + std::to_string(fp.frameId) + " is degenerate");
            for (int i = 0; i < n; ++i) fp.outline.push_back({ring->getX(i), ring->getY(i)});
            fp.centre = storedCentre(*g->toPolygon(), fp.outline);
            storedFootprints.push_back(std::move(fp));
        }
    }

    std::vector<MapFeature> storedFeatures;
    std::map<int, MapClass> classes;
    {
        const int idField = requiredField(features, "feat_id", where);
        const int classField = requiredField(features, "class_id", where);
        const int nameField = requiredField(features, "class_name", where);
        const int labelField = requiredField(features, "inst_label", where);
        const int colourField = requiredField(features, "colour", where);
        const int areaField = requiredField(features, "area_m2", where);
        const int framesField = requiredField(features, "frames", where);
        const int scoreField = requiredField(features, "mean_score", where);
        features->ResetReading();
        while (std::unique_ptr<OGRFeature> f{features->GetNextFeature()}) {
            MapFeature mf;
            mf.id = f->GetFieldAsInteger(idField);
            mf.classId = f->GetFieldAsInteger(classField);
            mf.className = f->GetFieldAsString(nameField);
            mf.instanceLabel = f->GetFieldAsString(labelField);
            mf.colour = rgbFromHex(f->GetFieldAsString(colourField)).value_or(Rgb8{128, 128, 128});
            mf.areaM2 = f->GetFieldAsDouble(areaField);
            try {
                mf.frameIds = parseFrameIds(f->GetFieldAsString(framesField));
            } catch (const std::exception&) {
                throw Error(where + ": feature " + std::to_string(mf.id) + " has unreadable frame ids");
            }
            if (f->IsFieldSetAndNotNull(scoreField)) mf.meanScore = f->GetFieldAsDouble(scoreField);
            mf.geometry = asMultiPolygon(f->GetGeometryRef(), where);
            classes.emplace(mf.classId, MapClass{mf.classId, mf.className, mf.instanceLabel, mf.colour});
            storedFeatures.push_back(std::move(mf));
        }
    }
    std::vector<MapClass> classList;
    for (auto& [id, cls] : classes) classList.push_back(cls);
    try {
        return SemanticMap::restore(zone, std::move(classList), std::move(storedFootprints),
                                    std::move(storedFeatures));
    } catch (const std::exception& e) {
        throw Error(where + ": " + e.what());
    }
}

}  // namespace spectramap
