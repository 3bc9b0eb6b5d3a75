#include "map/rasterize.h"

#include <gdal_alg.h>

#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/rastersize.h"

namespace spectramap {

std::vector<std::uint16_t> rasterizeGeometries(const std::vector<const OGRGeometry*>& geometries,
                                               const std::vector<double>& values, int width, int height,
                                               const std::array<double, 6>& geoTransform) {
    gdal::ensureInitialised();
    checkRasterCells(width, height, "rasterize");
    if (geometries.size() != values.size()) throw Error("rasterize: one value per geometry is needed");
    GDALDriver* mem = GetGDALDriverManager()->GetDriverByName("MEM");
    if (!mem) throw Error("GDAL has no MEM driver");
    gdal::DatasetPtr ds(mem->Create("", width, height, 1, GDT_UInt16, nullptr));
    if (!ds) throw Error(gdal::lastError("cannot create an in-memory raster"));
    std::array<double, 6> gt = geoTransform;
    ds->SetGeoTransform(gt.data());
    // GDAL's C API takes non-const handles but only reads the geometries.
    std::vector<OGRGeometryH> handles;
    for (const OGRGeometry* g : geometries)
        handles.push_back(OGRGeometry::ToHandle(const_cast<OGRGeometry*>(g)));
    int band = 1;
    if (!handles.empty() &&
        GDALRasterizeGeometries(ds.get(), 1, &band, static_cast<int>(handles.size()), handles.data(), nullptr,
                                nullptr, const_cast<double*>(values.data()), nullptr, nullptr,
                                nullptr) != CE_None)
        throw Error(gdal::lastError("rasterizing the map failed"));
    std::vector<std::uint16_t> labels(static_cast<std::size_t>(width) * height);
    if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, width, height, labels.data(), width, height, GDT_UInt16,
                                       0, 0) != CE_None)
        throw Error(gdal::lastError("reading the rasterized map failed"));
    return labels;
}

}  // namespace spectramap
