#pragma once
// Pixel-corner coordinates of one frame -> map coordinates (UTM metres), on flat ground or on a terrain.
//
// The ray through an image point is tilted by pitch and roll and turned from the image axes (right, forward =
// image top) to east/north by the heading. Flat ground (no terrain): it is cut with the ground plane
// heightAglM below the camera; a pinhole maps ground-plane lines to image lines, so mapping polygon vertices
// maps the polygons exactly. Over a terrain (terrain.h) it is marched to its first meeting with the terrain
// (terrainray.h) from the camera's altitude above sea level; the camera's height above ground is its altitude
// minus the terrain under it (the pose's heightAglM is not read), and straight image edges become curves on
// the ground: polygons must be densified before their vertices are mapped (kTerrainVertexSpacingPx).
//
// Heading reference: a drone's heading is from true north, but UTM grid north differs from it by the
// meridian convergence (about 1.3 degrees over the demo site, up to ~3 degrees at zone edges), and UTM
// distances carry the point scale k (0.9996..1.001). TrueNorth applies both at the frame centre; GridNorth
// takes the heading as a grid bearing and metres as grid metres (what the synthetic demo generator does).
#include <array>
#include <memory>
#include <vector>

#include "geo/cameramodel.h"
#include "geo/terrain.h"
#include "geo/utmzone.h"

namespace spectramap {

enum class HeadingReference { TrueNorth, GridNorth };

// Over a terrain, a polygon edge gets a vertex at least every this many pixels before it is mapped: the
// ground between two mapped vertices is then taken as straight over 8 px (a few GSD), under the sub-pixel
// error of the polygon approximation for terrain that is smooth over that distance.
inline constexpr double kTerrainVertexSpacingPx = 8.0;
// A densified vertex this close to the straight line through its kept neighbours is dropped: a tenth of
// the map's 1 mm snapping grid (SemanticMap::kGridM).
inline constexpr double kTerrainCollinearM = 1e-4;

// A point of the image in pixel-corner coordinates.
struct ImagePointPx {
    double x = 0, y = 0;
};

class FrameGeoreferencer {
  public:
    // Throws Error for an invalid camera or a pose without positive height. With a terrain: the pose needs
    // its altitudeMslM, the terrain a height under the camera, and the camera must be above it.
    FrameGeoreferencer(const CameraModel& camera, const CameraPose& pose, const UtmZone& zone,
                       HeadingReference reference = HeadingReference::TrueNorth,
                       std::shared_ptr<const Terrain> terrain = nullptr);

    const UtmZone& zone() const { return zone_; }
    const CameraModel& camera() const { return camera_; }
    const Terrain* terrain() const { return terrain_.get(); }
    // The camera's nadir point (under the camera) in map coordinates.
    UtmPoint nadir() const { return nadir_; }
    // Map coordinates of an image point in pixel-corner coordinates. Throws Error naming the image point for
    // a ray that does not reach the ground (above the horizon when tilted; off the DEM over a terrain).
    UtmPoint toMap(double xPx, double yPx) const;
    // Appends the ground path of the image segment (x0, y0) -> (x1, y1) without its end point, so a ring's
    // edges chain: on flat ground its start alone (a line maps to a line); over a terrain a vertex at
    // least every kTerrainVertexSpacingPx, less those within kTerrainCollinearM of the line through the
    // vertices kept around them (planar ground keeps no more vertices than flat ground).
    void appendGroundPath(std::vector<UtmPoint>& out, double x0, double y0, double x1, double y1) const;
    // The ground path of a closed image ring (its vertices in order, not closed), edge by edge as
    // appendGroundPath, each vertex's ray marched once (it ends one edge and starts the next).
    void appendGroundRing(std::vector<UtmPoint>& out, const std::vector<ImagePointPx>& ring) const;
    // The image's four corners on the ground: top-left, top-right, bottom-right, bottom-left (clockwise in
    // the image, so clockwise on the map too).
    std::array<UtmPoint, 4> footprint() const;
    // The ground the frame sees: its image border's ground path, the four corners in footprint()'s order
    // with appendGroundPath's vertices between them. Exactly footprint() on flat ground (and on planar
    // terrain); over a curved terrain the curved edges, so the map does not give the frame ground it does
    // not see (or take from it ground it sees).
    std::vector<UtmPoint> groundOutline() const;  // appendGroundRing of the corners
    // The ground centre of the image (the nadir for a nadir camera).
    UtmPoint centre() const { return toMap(camera_.cxPx(), camera_.cyPx()); }
    // Ground sampling distance at the image centre: metres per pixel across the width (mean of both axes);
    // over a terrain, that of flat ground at the point the optical axis meets it.
    double gsdM() const;
    // The camera's height above the ground under it: the pose's heightAglM on flat ground, its altitude
    // minus the terrain over a terrain.
    double heightAglM() const { return heightAglM_; }
    // The camera's height above the ground where its optical axis meets it: what scales the frame (GSD,
    // the area filter's pixel areas). heightAglM on flat ground.
    double axisHeightM() const { return axisHeightM_; }
    // Grid bearing of the image top used (heading minus convergence for TrueNorth).
    double gridHeadingDeg() const { return gridHeadingDeg_; }

  private:
    struct Ray {
        double right, forward, down;
    };
    Ray cameraRay(double xPx, double yPx) const;
    UtmPoint onFlatGround(double xPx, double yPx, double heightBelowM) const;
    UtmPoint onTerrain(double xPx, double yPx, double* hitHeightMslM = nullptr) const;

    CameraModel camera_;
    CameraPose pose_;
    UtmZone zone_;
    std::shared_ptr<const Terrain> terrain_;
    UtmPoint nadir_;
    double gridHeadingDeg_ = 0;
    double scale_ = 1;  // grid metres per ground metre
    double heightAglM_ = 0, axisHeightM_ = 0;
};

}  // namespace spectramap
