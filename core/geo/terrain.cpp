#include "geo/terrain.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/inputfile.h"
#include "util/jsontext.h"
#include "util/rastersize.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// Raster formats a DEM comes in (no VRT and no network driver: a user path reads local files only).
const std::vector<std::string> kDemDrivers{"GTiff",   "COG",  "HFA",  "AAIGrid", "EHdr",   "ENVI", "SRTMHGT",
                                           "USGSDEM", "GSAG", "GSBG", "GS7BG",   "netCDF", "PNG"};

// Metres per unit of the band's values: 1 for metres or no unit, feet converted; nullopt for anything else.
std::optional<double> metresPerUnit(std::string unit) {
    std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char c) { return std::tolower(c); });
    if (unit.empty() || unit == "m" || unit == "metre" || unit == "meter" || unit == "metres" ||
        unit == "meters")
        return 1.0;
    if (unit == "ft" || unit == "foot" || unit == "feet" || unit == "international foot") return 0.3048;
    if (unit == "us-ft" || unit == "ftus" || unit == "us survey foot") return 1200.0 / 3937.0;
    return std::nullopt;
}

struct TransformDeleter {
    void operator()(OGRCoordinateTransformation* t) const { OGRCoordinateTransformation::DestroyCT(t); }
};

}  // namespace

FlatTerrain::FlatTerrain(double heightMslM) : heightM_(heightMslM) {
    if (!std::isfinite(heightMslM)) throw Error("flat terrain: the ground height must be a finite number");
}

std::string FlatTerrain::description() const {
    return "flat ground at " + json::number(heightM_) + " m";
}

DemTerrain::~DemTerrain() = default;

DemTerrain::DemTerrain(const fs::path& path, const UtmZone& zone) : path_(path) {
    requireRegularFile(path);
    gdal::DatasetPtr ds = gdal::openReadOnly(path, kDemDrivers);
    if (!ds) throwFileError(path, gdal::lastError("not a raster GDAL can read as a DEM"));
    if (ds->GetRasterCount() < 1) throwFileError(path, "the raster has no band");
    width_ = ds->GetRasterXSize();
    height_ = ds->GetRasterYSize();
    checkRasterCells(width_, height_, path.string() + ": the DEM");
    double transform[6];
    if (ds->GetGeoTransform(transform) != CE_None)
        throwFileError(path, "the DEM has no geotransform (where its cells lie is unknown)");
    if (!GDALInvGeoTransform(transform, inverse_))
        throwFileError(path, "the DEM's geotransform is degenerate (its cells have no area)");
    const OGRSpatialReference* crs = ds->GetSpatialRef();
    if (!crs || crs->IsEmpty()) throwFileError(path, "the DEM has no CRS (its coordinates cannot be placed)");

    GDALRasterBand* band = ds->GetRasterBand(1);
    const auto unit = metresPerUnit(band->GetUnitType() ? band->GetUnitType() : "");
    if (!unit)
        throwFileError(path, std::string("band 1's unit \"") + band->GetUnitType() +
                                 "\" is not metres or feet (heights must be metres above sea level)");
    int hasNoData = 0, hasScale = 0, hasOffset = 0;
    const double noData = band->GetNoDataValue(&hasNoData);
    const double scale = band->GetScale(&hasScale);
    const double offset = band->GetOffset(&hasOffset);

    // Read as doubles row by row, so the no-data value is compared exactly as the file holds it.
    cells_.resize(static_cast<std::size_t>(width_) * height_);
    std::vector<double> row(static_cast<std::size_t>(width_));
    minM_ = std::numeric_limits<double>::infinity();
    maxM_ = -minM_;
    CPLErrorReset();
    for (int y = 0; y < height_; ++y) {
        if (band->RasterIO(GF_Read, 0, y, width_, 1, row.data(), width_, 1, GDT_Float64, 0, 0) != CE_None)
            throwFileError(path, gdal::lastError("cannot read row " + std::to_string(y) + " of the DEM"));
        float* out = cells_.data() + static_cast<std::size_t>(y) * width_;
        for (int x = 0; x < width_; ++x) {
            const double raw = row[x];
            if ((hasNoData && raw == noData) || !std::isfinite(raw)) {
                out[x] = std::numeric_limits<float>::quiet_NaN();
                continue;
            }
            const double metres = (raw * (hasScale ? scale : 1.0) + (hasOffset ? offset : 0.0)) * *unit;
            out[x] = static_cast<float>(metres);
            minM_ = std::min(minM_, double(out[x]));
            maxM_ = std::max(maxM_, double(out[x]));
        }
    }
    if (!(minM_ <= maxM_)) throwFileError(path, "the DEM has no valid cell (all no-data)");

    OGRSpatialReference rasterCrs(*crs);
    rasterCrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference utm;
    utm.importFromEPSG(zone.epsg());
    utm.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation, TransformDeleter> fromRaster;
    if (!rasterCrs.IsSame(&utm)) {
        toRaster_.reset(OGRCreateCoordinateTransformation(&utm, &rasterCrs));
        fromRaster.reset(OGRCreateCoordinateTransformation(&rasterCrs, &utm));
        if (!toRaster_ || !fromRaster)
            throwFileError(path, gdal::lastError("no transformation between the DEM's CRS and UTM zone " +
                                                 std::to_string(zone.zone)));
    }
    // The cell size in metres at the raster's centre: its two sides measured in the zone.
    const double cx = width_ / 2.0, cy = height_ / 2.0;
    double xs[3], ys[3];
    const double cols[3] = {cx, cx + 1, cx}, rows[3] = {cy, cy, cy + 1};
    for (int i = 0; i < 3; ++i) {
        xs[i] = transform[0] + cols[i] * transform[1] + rows[i] * transform[2];
        ys[i] = transform[3] + cols[i] * transform[4] + rows[i] * transform[5];
    }
    if (fromRaster && !fromRaster->Transform(3, xs, ys))
        throwFileError(path, "the DEM's centre cannot be placed in UTM zone " + std::to_string(zone.zone));
    if (fromRaster) buildLattice(*fromRaster, transform);
    cellM_ = std::min(std::hypot(xs[1] - xs[0], ys[1] - ys[0]), std::hypot(xs[2] - xs[0], ys[2] - ys[0]));
    if (!(cellM_ > 0) || !std::isfinite(cellM_)) throwFileError(path, "the DEM's cells have no size");
}

void DemTerrain::buildLattice(OGRCoordinateTransformation& fromRaster, const double* t) {
    // The DEM's extent in the zone, from its border sampled 64 times a side.
    constexpr int kPerSide = 64;
    std::vector<double> xs, ys;
    for (int i = 0; i <= kPerSide; ++i) {
        const double f = double(i) / kPerSide;
        for (const auto& [col, row] : {std::pair{f * width_, 0.0},
                                       {f * width_, double(height_)},
                                       {0.0, f * height_},
                                       {double(width_), f * height_}}) {
            xs.push_back(t[0] + col * t[1] + row * t[2]);
            ys.push_back(t[3] + col * t[4] + row * t[5]);
        }
    }
    std::vector<int> ok(xs.size());
    fromRaster.Transform(static_cast<int>(xs.size()), xs.data(), ys.data(), nullptr, ok.data());
    double e0 = 1e300, e1 = -1e300, n0 = 1e300, n1 = -1e300;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        if (!ok[i] || !std::isfinite(xs[i]) || !std::isfinite(ys[i])) return;  // a border off the zone
        e0 = std::min(e0, xs[i]), e1 = std::max(e1, xs[i]);
        n0 = std::min(n0, ys[i]), n1 = std::max(n1, ys[i]);
    }
    const double padM = 0.01 * std::max(e1 - e0, n1 - n0) + 1;
    e0 -= padM, e1 += padM, n0 -= padM, n1 += padM;
    Lattice l;
    l.spacingM = std::max(25.0, std::max(e1 - e0, n1 - n0) / 1000);
    if (l.spacingM > kMaxLatticeSpacingM) return;
    l.eastM = e0;
    l.northM = n0;
    l.columns = static_cast<int>(std::ceil((e1 - e0) / l.spacingM)) + 1;
    l.rows = static_cast<int>(std::ceil((n1 - n0) / l.spacingM)) + 1;
    const std::size_t nodes = static_cast<std::size_t>(l.columns) * l.rows;
    l.x.resize(nodes);
    l.y.resize(nodes);
    for (int j = 0; j < l.rows; ++j)
        for (int i = 0; i < l.columns; ++i) {
            l.x[std::size_t(j) * l.columns + i] = e0 + i * l.spacingM;
            l.y[std::size_t(j) * l.columns + i] = n0 + j * l.spacingM;
        }
    std::vector<int> success(nodes);
    toRaster_->Transform(static_cast<int>(nodes), l.x.data(), l.y.data(), nullptr, success.data());
    for (std::size_t k = 0; k < nodes; ++k)
        if (!success[k]) l.x[k] = l.y[k] = std::numeric_limits<double>::quiet_NaN();
    lattice_ = std::move(l);
}

std::optional<double> DemTerrain::heightMslM(const UtmPoint& point) const {
    double x = point.eastingM, y = point.northingM;
    if (!lattice_.x.empty()) {
        const Lattice& l = lattice_;
        const double u = (x - l.eastM) / l.spacingM, v = (y - l.northM) / l.spacingM;
        // Outside the lattice is outside the DEM.
        if (!(u >= 0 && v >= 0 && u <= l.columns - 1 && v <= l.rows - 1)) return std::nullopt;
        const int i = std::min(static_cast<int>(u), l.columns - 2),
                  j = std::min(static_cast<int>(v), l.rows - 2);
        const double fu = u - i, fv = v - j;
        const std::size_t k = std::size_t(j) * l.columns + i;
        const auto lerp = [&](const std::vector<double>& a) {
            return (1 - fv) * ((1 - fu) * a[k] + fu * a[k + 1]) +
                   fv * ((1 - fu) * a[k + l.columns] + fu * a[k + l.columns + 1]);
        };
        const double lx = lerp(l.x), ly = lerp(l.y);
        if (std::isfinite(lx) && std::isfinite(ly)) return heightAtRasterXY(lx, ly);
    }
    if (toRaster_) {
        std::lock_guard lock(transformMutex_);
        if (!toRaster_->Transform(1, &x, &y)) return std::nullopt;
    }
    return heightAtRasterXY(x, y);
}

std::optional<double> DemTerrain::heightAtRasterXY(double x, double y) const {
    const double col = inverse_[0] + x * inverse_[1] + y * inverse_[2];
    const double row = inverse_[3] + x * inverse_[4] + y * inverse_[5];
    if (!(col >= 0 && col <= width_ && row >= 0 && row <= height_)) return std::nullopt;
    // Cell centres sit at +0.5; clamping extends the edge cells over the raster's outer half cell.
    const double u = std::clamp(col - 0.5, 0.0, double(width_ - 1));
    const double v = std::clamp(row - 0.5, 0.0, double(height_ - 1));
    const int i0 = std::min(static_cast<int>(u), width_ - 1), j0 = std::min(static_cast<int>(v), height_ - 1);
    const int i1 = std::min(i0 + 1, width_ - 1), j1 = std::min(j0 + 1, height_ - 1);
    const double fx = u - i0, fy = v - j0;
    const float* r0 = cells_.data() + static_cast<std::size_t>(j0) * width_;
    const float* r1 = cells_.data() + static_cast<std::size_t>(j1) * width_;
    const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    const float h[4] = {r0[i0], r0[i1], r1[i0], r1[i1]};
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
        if (w[k] == 0) continue;
        if (std::isnan(h[k])) return std::nullopt;
        sum += w[k] * h[k];
    }
    return sum;
}

UtmZone demCentreZone(const fs::path& path) {
    requireRegularFile(path);
    gdal::DatasetPtr ds = gdal::openReadOnly(path, kDemDrivers);
    if (!ds) throwFileError(path, gdal::lastError("not a raster GDAL can read as a DEM"));
    double transform[6];
    if (ds->GetGeoTransform(transform) != CE_None)
        throwFileError(path, "the DEM has no geotransform (where its cells lie is unknown)");
    const OGRSpatialReference* crs = ds->GetSpatialRef();
    if (!crs || crs->IsEmpty()) throwFileError(path, "the DEM has no CRS (its coordinates cannot be placed)");
    const double column = 0.5 * ds->GetRasterXSize(), row = 0.5 * ds->GetRasterYSize();
    double x = transform[0] + column * transform[1] + row * transform[2];
    double y = transform[3] + column * transform[4] + row * transform[5];
    OGRSpatialReference rasterCrs(*crs);
    rasterCrs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReference wgs84;
    wgs84.importFromEPSG(4326);
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    std::unique_ptr<OGRCoordinateTransformation, TransformDeleter> toWgs84(
        OGRCreateCoordinateTransformation(&rasterCrs, &wgs84));
    if (!toWgs84 || !toWgs84->Transform(1, &x, &y) || !std::isfinite(x) || !std::isfinite(y))
        throwFileError(path, gdal::lastError("the DEM's centre cannot be placed on the earth"));
    return UtmZone::forPoint(y, x);
}

}  // namespace spectramap
