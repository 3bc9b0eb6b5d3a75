#pragma once
// The ground of the terrain demo (`demo-data --terrain`): the demo scene's 90 m plain with a smooth hill and
// a bank, so the frames' footprints and the polygons move the way they do over real fields (at 40 m over a
// 3 m bank the footprint shrinks by 7.5 %).
//
//   hill   a Gaussian 4 m high, sigma 9 m, centred at local (-8, -12) (over the crop field)
//   bank   the ground steps up 3 m north of y = 11 (a smoothstep 2 m wide, so a DEM samples it), for
//          x > -6 only: it fades out over 4 m towards the west, across part of the site
//
// The surface is analytic (DemoTerrain, used to render the frames) and written as a GeoTIFF DEM in the
// scene's UTM zone (writeDemoDem, what the field team's survey would give); the DEM's cells are fine enough
// (0.25 m) that its bilinear heights stay within a few centimetres of the surface.
#include <filesystem>
#include <string>

#include "cube/labelraster.h"
#include "geo/terrain.h"

namespace spectramap {

inline constexpr double kDemoDemCellM = 0.25;

// Metres above sea level at a local point of the demo scene (metres east/north of its origin).
double demoTerrainHeightMslM(double eastM, double northM);

// The same surface behind the Terrain interface, in the scene's UTM zone (thread-safe).
class DemoTerrain final : public Terrain {
  public:
    std::optional<double> heightMslM(const UtmPoint& point) const override;
    double minHeightMslM() const override;
    double maxHeightMslM() const override;
    double marchStepM() const override { return 0.5 * kDemoDemCellM; }
    std::string description() const override { return "the demo's hill and bank"; }
};

// Writes the surface over the extent of `area` (the truth raster) plus a 10 m margin as a float32 GeoTIFF
// in the same CRS, kDemoDemCellM cells. Throws Error naming the file.
void writeDemoDem(const LabelRaster& area, const std::filesystem::path& path);

}  // namespace spectramap
