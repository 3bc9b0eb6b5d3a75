#include "geo/rastergeoreference.h"

#include <ogr_spatialref.h>

#include <cmath>

#include "util/error.h"

namespace spectramap {

namespace {

OGRSpatialReference readCrs(const std::string& wkt) {
    OGRSpatialReference srs;
    if (srs.importFromWkt(wkt.c_str()) != OGRERR_NONE)
        throw Error("the raster's CRS is not well-known text that GDAL reads");
    return srs;
}

// m^2 per square degree (or other angular unit) at latitudeDeg on the CRS's ellipsoid.
double angularCellAreaM2(const OGRSpatialReference& srs, double latitudeDeg) {
    OGRErr err = OGRERR_NONE;
    const double a = srs.GetSemiMajor(&err);
    const double invFlattening = srs.GetInvFlattening(&err);
    const double f = invFlattening > 0 ? 1.0 / invFlattening : 0.0;
    const double e2 = f * (2 - f);
    const double phi = latitudeDeg * M_PI / 180;
    const double w = 1 - e2 * std::sin(phi) * std::sin(phi);
    const double meridionalM = a * (1 - e2) / std::pow(w, 1.5);  // per radian of latitude
    const double primeVerticalM = a / std::sqrt(w);              // per radian of longitude, over cos(lat)
    const double radiansPerUnit = srs.GetAngularUnits();
    return meridionalM * primeVerticalM * std::cos(phi) * radiansPerUnit * radiansPerUnit;
}

}  // namespace

std::optional<RasterGeoreference> rasterGeoreference(const GeoReference& geo, int widthPx, int heightPx) {
    if (!geo.hasGeoTransform) return std::nullopt;
    RasterGeoreference out;
    out.geoTransform = geo.geoTransform;
    out.projectionWkt = geo.projectionWkt;
    const auto& t = geo.geoTransform;
    const double unitArea = std::abs(t[1] * t[5] - t[2] * t[4]);
    if (!(unitArea > 0) || !std::isfinite(unitArea))
        throw Error("the raster's geotransform gives its pixels no area");
    if (geo.projectionWkt.empty()) {
        out.pixelAreaM2 = unitArea;  // no CRS: the units are taken as metres
        return out;
    }
    const OGRSpatialReference srs = readCrs(geo.projectionWkt);
    if (srs.IsGeographic()) {
        out.crs = RasterCrsKind::Geographic;
        const double latitude = out.yOf(widthPx / 2.0, heightPx / 2.0) * srs.GetAngularUnits() * 180 / M_PI;
        if (!(std::abs(latitude) <= 90))
            throw Error("the geographic raster's centre lies at latitude " + std::to_string(latitude));
        out.pixelAreaM2 = unitArea * angularCellAreaM2(srs, latitude);
    } else {
        out.crs = srs.IsProjected() ? RasterCrsKind::Projected : RasterCrsKind::Other;
        const double metresPerUnit = srs.GetLinearUnits();
        out.pixelAreaM2 = unitArea * metresPerUnit * metresPerUnit;
    }
    return out;
}

std::string crsLabel(const std::string& projectionWkt) {
    if (projectionWkt.empty()) return "no CRS";
    OGRSpatialReference srs;
    if (srs.importFromWkt(projectionWkt.c_str()) != OGRERR_NONE) return "an unreadable CRS";
    srs.AutoIdentifyEPSG();
    const char* authority = srs.GetAuthorityName(nullptr);
    const char* code = srs.GetAuthorityCode(nullptr);
    if (authority && code) return std::string(authority) + ":" + code;
    const char* name = srs.GetName();
    return name ? name : "an unnamed CRS";
}

}  // namespace spectramap
