#include "segment/regionvectorwriter.h"

#include "segment/ogrconversion.h"

#include <ogrsf_frmts.h>

#include "util/atomicfile.h"
#include "util/error.h"
#include "util/gdalsupport.h"

namespace spectramap {

namespace {

void addField(OGRLayer* layer, const char* name, OGRFieldType type, const std::filesystem::path& path) {
    OGRFieldDefn field(name, type);
    if (layer->CreateField(&field) != OGRERR_NONE)
        throwFileError(path, gdal::lastError(std::string("cannot create the field ") + name));
}

}  // namespace

void writeRegionsGeoPackage(const std::filesystem::path& path, const std::vector<Region>& regions,
                            const RegionVectorOptions& options) {
    gdal::ensureInitialised();
    StagedOutput staged(path);
    {
        gdal::DatasetPtr ds = gdal::create("GPKG", staged.tempPath(), 0, 0, 0, GDT_Unknown);
        // Pixel coordinates, or a geotransform without a CRS: GeoPackage's "undefined Cartesian" system
        // (srs_id -1), not the default geographic one.
        OGRSpatialReference srs;
        const auto& georeference = options.georeference;
        if (georeference && !georeference->projectionWkt.empty()) {
            if (srs.importFromWkt(georeference->projectionWkt.c_str()) != OGRERR_NONE)
                throwFileError(path, "the raster's CRS is not well-known text that GDAL reads");
            srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting or longitude, as rasters
        } else {
            srs.SetLocalCS("Undefined Cartesian SRS");
        }
        OGRLayer* layer = ds->CreateLayer(options.layerName.c_str(), &srs, wkbPolygon, nullptr);
        if (!layer) throwFileError(path, gdal::lastError("cannot create the layer " + options.layerName));
        addField(layer, "region_id", OFTInteger, path);
        addField(layer, "class_id", OFTInteger, path);
        addField(layer, "class_name", OFTString, path);
        addField(layer, "pixel_area", OFTInteger64, path);
        if (options.pixelAreaM2 > 0.0) addField(layer, "area_m2", OFTReal, path);
        addField(layer, "parent_id", OFTInteger, path);
        addField(layer, "vertices", OFTInteger, path);
        // One transaction: GeoPackage inserts are slow one by one.
        if (layer->StartTransaction() != OGRERR_NONE)
            throwFileError(path, gdal::lastError("cannot start a transaction"));
        for (const Region& region : regions) {
            OGRFeature feature(layer->GetLayerDefn());
            feature.SetField("region_id", region.id);
            feature.SetField("class_id", static_cast<int>(region.classId));
            for (const LabelCategory& c : options.categories)
                if (c.value == region.classId) feature.SetField("class_name", c.name.c_str());
            feature.SetField("pixel_area", static_cast<GIntBig>(region.pixelArea));
            if (options.pixelAreaM2 > 0.0)
                feature.SetField("area_m2", static_cast<double>(region.pixelArea) * options.pixelAreaM2);
            feature.SetField("parent_id", region.parentId);
            feature.SetField("vertices", static_cast<int>(region.polygon.vertexCount()));
            feature.SetGeometryDirectly(
                (georeference ? toOgrPolygon(region.polygon, *georeference) : toOgrPolygon(region.polygon))
                    .release());
            if (layer->CreateFeature(&feature) != OGRERR_NONE)
                throwFileError(path, gdal::lastError("cannot write region " + std::to_string(region.id)));
        }
        if (layer->CommitTransaction() != OGRERR_NONE)
            throwFileError(path, gdal::lastError("cannot commit the features"));
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

}  // namespace spectramap
