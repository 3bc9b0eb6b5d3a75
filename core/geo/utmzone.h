#pragma once
// The map CRS: the UTM zone of a flight (EPSG 326zz north, 327zz south), through GeographicLib.
#include <optional>

namespace spectramap {

struct UtmPoint {
    double eastingM = 0;
    double northingM = 0;
};

struct UtmZone {
    int zone = 0;  // 1..60
    bool northernHemisphere = true;

    int epsg() const { return (northernHemisphere ? 32600 : 32700) + zone; }
    // The zone of a WGS 84 / UTM EPSG code (32601..32660, 32701..32760); nullopt for any other code.
    static std::optional<UtmZone> fromEpsg(int epsg) {
        if (epsg > 32600 && epsg <= 32660) return UtmZone{epsg - 32600, true};
        if (epsg > 32700 && epsg <= 32760) return UtmZone{epsg - 32700, false};
        return std::nullopt;
    }
    // The standard zone of a point (Norway and Svalbard exceptions included). Throws Error for latitudes
    // outside UTM's -80..84 degrees.
    static UtmZone forPoint(double latitudeDeg, double longitudeDeg);

    // WGS 84 -> this zone, even for a point just outside it (a flight across a zone edge stays in one
    // zone). gammaDeg: meridian convergence (grid north clockwise from true north); scale: point scale k.
    UtmPoint forward(double latitudeDeg, double longitudeDeg, double* gammaDeg = nullptr,
                     double* scale = nullptr) const;
    void reverse(const UtmPoint& p, double& latitudeDeg, double& longitudeDeg) const;
};

}  // namespace spectramap
