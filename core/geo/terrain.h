#pragma once
// The ground under a flight: heights above mean sea level queried in the map's UTM zone. A DEM/DSM raster
// (DemTerrain: any GDAL raster in any CRS, band 1) or one constant height (FlatTerrain: the take-off
// elevation), behind one interface, so "no DEM" and "a DEM" are the same code path in the ray march
// (terrainray.h).
//
// Vertical datum: a DEM's values are taken as metres above mean sea level as the file holds them (its band
// scale and offset applied, feet converted when the band says so); no geoid model is applied, so the DEM
// and the frames' altitudeM must share a vertical datum (GPS altitudes over the EGM96/EGM2008 geoid, as
// drones and SRTM/Copernicus DEMs give them).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "geo/utmzone.h"

class OGRCoordinateTransformation;

namespace spectramap {

class Terrain {
  public:
    virtual ~Terrain() = default;
    // Metres above mean sea level at a point of the map's zone; nullopt outside the terrain or in a no-data
    // hole.
    virtual std::optional<double> heightMslM(const UtmPoint& point) const = 0;
    // The lowest and highest height anywhere (bounds the ray march).
    virtual double minHeightMslM() const = 0;
    virtual double maxHeightMslM() const = 0;
    // The longest step (m) a ray march may take without stepping over a cell: half the cell size.
    virtual double marchStepM() const = 0;
    // For messages: the DEM file, or "flat ground at 123.4 m".
    virtual std::string description() const = 0;
};

class FlatTerrain final : public Terrain {
  public:
    explicit FlatTerrain(double heightMslM);
    std::optional<double> heightMslM(const UtmPoint&) const override { return heightM_; }
    double minHeightMslM() const override { return heightM_; }
    double maxHeightMslM() const override { return heightM_; }
    double marchStepM() const override { return 1e9; }  // one sample finds a plane
    std::string description() const override;

  private:
    double heightM_;
};

// A DEM read whole into memory (float heights; 4 bytes a cell, at most kMaxRasterCells cells).
//
// Heights between cell centres are bilinear in the four surrounding centres; in the outer half cell of the
// raster (outside the outermost centres) the edge cells' values are extended. A point outside the raster,
// or one whose interpolation takes a no-data cell (the band's no-data value or NaN) with a non-zero
// weight, has no height. Rotated (non north-up) geotransforms are supported through the inverse transform.
class DemTerrain final : public Terrain {
  public:
    // Throws Error naming the file: not a raster GDAL reads, no CRS, no geotransform, a band whose unit is
    // neither metres nor feet, or no valid cell at all.
    DemTerrain(const std::filesystem::path& path, const UtmZone& zone);
    ~DemTerrain() override;

    std::optional<double> heightMslM(const UtmPoint& point) const override;
    double minHeightMslM() const override { return minM_; }
    double maxHeightMslM() const override { return maxM_; }
    double marchStepM() const override { return 0.5 * cellM_; }
    std::string description() const override { return path_.string(); }

    int widthCells() const { return width_; }
    int heightCells() const { return height_; }
    // The smaller side of a cell in metres, measured at the raster's centre.
    double cellSizeM() const { return cellM_; }
    // The height at a point of the raster's own CRS (after axis order OAMS_TRADITIONAL_GIS_ORDER: x east).
    std::optional<double> heightAtRasterXY(double x, double y) const;
    // The maximum node spacing of the transform lattice (below).
    static constexpr double kMaxLatticeSpacingM = 1000;

  private:
    std::filesystem::path path_;
    int width_ = 0, height_ = 0;
    std::vector<float> cells_;  // row-major, NaN where no data
    double inverse_[6]{};       // raster CRS -> pixel-corner (column, row)
    double cellM_ = 1;
    double minM_ = 0, maxM_ = 0;
    // UTM -> raster CRS; null when the raster is in the zone's own CRS. GDAL's transforms are not
    // thread-safe, so calls are serialised.
    std::unique_ptr<OGRCoordinateTransformation> toRaster_;
    mutable std::mutex transformMutex_;
    // The same transform sampled on a lattice over the DEM's extent in the zone and interpolated
    // bilinearly between its nodes (a PROJ call per height made a hilly frame's georeferencing 10 x
    // slower). Nodes are at most kMaxLatticeSpacingM apart, where a map projection's curvature moves an
    // interpolated point by well under a micrometre; empty when the raster is in the zone's CRS or too
    // large for such a lattice (then every height is transformed).
    struct Lattice {
        double eastM = 0, northM = 0, spacingM = 0;
        int columns = 0, rows = 0;
        std::vector<double> x, y;  // raster CRS at each node, row-major from (eastM, northM); NaN: failed
    } lattice_;
    void buildLattice(OGRCoordinateTransformation& fromRaster, const double* geoTransform);
};

// The UTM zone of a DEM's centre: the map's zone when the terrain is all that is known before the first
// frame (a live camera). Throws Error naming the file, as DemTerrain does.
UtmZone demCentreZone(const std::filesystem::path& path);

}  // namespace spectramap
