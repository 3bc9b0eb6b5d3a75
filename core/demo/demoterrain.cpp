#include "demo/demoterrain.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "demo/demoscene.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/gdalsupport.h"

namespace spectramap {

namespace {
constexpr double kHillHeightM = 4, kHillSigmaM = 9, kHillEastM = -8, kHillNorthM = -12;
constexpr double kBankHeightM = 3, kBankNorthM = 11, kBankWidthM = 2, kBankWestEndM = -6, kBankFadeM = 4;
constexpr double kDemMarginM = 10;

double smoothstep(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3 - 2 * t);
}
}  // namespace

double demoTerrainHeightMslM(double eastM, double northM) {
    const double de = eastM - kHillEastM, dn = northM - kHillNorthM;
    const double hill = kHillHeightM * std::exp(-(de * de + dn * dn) / (2 * kHillSigmaM * kHillSigmaM));
    const double across = smoothstep((northM - kBankNorthM) / kBankWidthM + 0.5);
    const double along = smoothstep((eastM - kBankWestEndM) / kBankFadeM + 0.5);
    return DemoScene::kGroundElevationM + hill + kBankHeightM * across * along;
}

std::optional<double> DemoTerrain::heightMslM(const UtmPoint& point) const {
    const DemoUtmOrigin& origin = DemoScene::origin();
    return demoTerrainHeightMslM(point.eastingM - origin.eastingM, point.northingM - origin.northingM);
}

double DemoTerrain::minHeightMslM() const {
    return DemoScene::kGroundElevationM;
}
double DemoTerrain::maxHeightMslM() const {
    return DemoScene::kGroundElevationM + kHillHeightM + kBankHeightM;
}

void writeDemoDem(const LabelRaster& area, const std::filesystem::path& path) {
    if (!area.geo.hasGeoTransform) throw Error("demo DEM: the area has no georeference");
    const auto& gt = area.geo.geoTransform;
    const double west = gt[0] - kDemMarginM, north = gt[3] + kDemMarginM;
    const double east = gt[0] + area.width * gt[1] + kDemMarginM;
    const double south = gt[3] + area.height * gt[5] - kDemMarginM;
    const int width = static_cast<int>(std::ceil((east - west) / kDemoDemCellM));
    const int height = static_cast<int>(std::ceil((north - south) / kDemoDemCellM));
    const DemoUtmOrigin& origin = DemoScene::origin();
    std::vector<float> cells(static_cast<std::size_t>(width) * height);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c)
            cells[static_cast<std::size_t>(r) * width + c] = static_cast<float>(
                demoTerrainHeightMslM(west + (c + 0.5) * kDemoDemCellM - origin.eastingM,
                                      north - (r + 0.5) * kDemoDemCellM - origin.northingM));

    gdal::ensureInitialised();
    StagedOutput staged(path);
    {
        auto ds = gdal::create("GTiff", staged.tempPath(), width, height, 1, GDT_Float32,
                               {"COMPRESS=DEFLATE", "TILED=YES"});
        double transform[6] = {west, kDemoDemCellM, 0, north, 0, -kDemoDemCellM};
        ds->SetGeoTransform(transform);
        ds->SetProjection(area.geo.projectionWkt.c_str());
        GDALRasterBand* band = ds->GetRasterBand(1);
        band->SetUnitType("m");
        CPLErrorReset();
        if (band->RasterIO(GF_Write, 0, 0, width, height, cells.data(), width, height, GDT_Float32, 0, 0,
                           nullptr) != CE_None)
            throwFileError(path, gdal::lastError("writing the heights failed (disk full?)"));
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

}  // namespace spectramap
