#pragma once
// Where a ray from the camera first meets the terrain (terrain.h): the georeferencing over a DEM.
//
// The march: between the heights where the ray is above the terrain's highest point and below its lowest
// (and within maxRangeM), the ray is sampled in steps of at most half a DEM cell; the first sample at or
// below the terrain brackets the crossing with the sample before it, and bisection refines it to 0.1 mm
// along the ray. Samples without a height (outside the DEM, no-data holes) are stepped over; a crossing
// whose bracket holds such a sample is refused ("reaches the ground in a no-data hole"), as is a ray that
// starts below the terrain or never meets it.
#include "geo/terrain.h"
#include "geo/utmzone.h"

namespace spectramap {

struct TerrainRay {
    UtmPoint origin;        // the camera, in the map's zone
    double originMslM = 0;  // its altitude above mean sea level
    // Per metre along the ray: grid metres east and north (the point scale included), metres up.
    double east = 0, north = 0, up = -1;
};

struct TerrainHit {
    UtmPoint point;
    double heightMslM = 0;
    double rangeM = 0;  // metres along the ray from the camera
};

inline constexpr double kMaxRayRangeM = 10000;

// Throws Error (without naming the pixel: the caller does) for a camera below the terrain, a ray that does
// not meet the terrain within maxRangeM inside the DEM, and a crossing in a no-data hole.
TerrainHit intersectTerrain(const Terrain& terrain, const TerrainRay& ray, double maxRangeM = kMaxRayRangeM);

}  // namespace spectramap
