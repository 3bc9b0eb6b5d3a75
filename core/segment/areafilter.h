#pragma once
// The paper's area filter (Eq. 1): regions smaller than a minimum ground area are absorbed by a neighbour,
// and the label image, runs, regions and boundary graph are updated together so raster and polygons agree.
#include <cstdint>

#include "segment/regionextraction.h"

namespace spectramap {

// The ground footprint of a nadir frame. The frame covers (2 h tan(fovX / 2)) x (2 h tan(fovY / 2)) metres at
// height h above ground; for the paper's square sensor fovX == fovY, so A = (2 h tan(FOV / 2))^2. Each pixel
// covers A / (W H).
struct FrameGeometry {
    int widthPx = 0;
    int heightPx = 0;
    double heightAglM = 0.0;
    double fovXDeg = 0.0;  // across the image width
    double fovYDeg = 0.0;  // across the image height

    static FrameGeometry square(int widthPx, int heightPx, double heightAglM, double fovDeg) {
        return {widthPx, heightPx, heightAglM, fovDeg, fovDeg};
    }
    double groundWidthM() const;
    double groundHeightM() const;
    double frameAreaM2() const { return groundWidthM() * groundHeightM(); }
    double pixelAreaM2() const;
    // Throws Error unless the sizes, height and fields of view are usable (0 < FOV < 180 degrees).
    void validate() const;
};

struct AreaFilterResult {
    int regionsBefore = 0;
    int regionsAfter = 0;
    int regionsAbsorbed = 0;            // regions below the minimum merged into a neighbour
    std::int64_t pixelsRelabelled = 0;  // pixels whose label changed
};

// Which neighbour of several takes a small region.
enum class AbsorbingNeighbour {
    ParentOrLargest,  // its enclosing (parent) region if that is a neighbour, else the largest
    Largest,          // the largest, as the raster sieve decides (sievefilter.h)
};

// The region-level area filter on a traced map, the reference the raster sieve (sievefilter.h, used by
// extractFilteredRegions) is checked against. Absorbs every region with fewer than minAreaPx pixels,
// smallest first: into its only neighbour if it has one (it is surrounded), else into its enclosing
// (parent) region if that is a neighbour (the paper: "the area occupied by the eliminated contour is
// classified as the parent contour's class"), else into its largest neighbour (ties: the longer shared
// boundary, then the lower id). A region grown by absorption that still falls short is considered again.
// Same-class regions that come to touch merge, as a fresh extraction of the filtered labels would have them.
// Region ids are renumbered in raster order of first pixels.
AreaFilterResult filterSmallRegions(RegionMap& map, double minAreaPx,
                                    AbsorbingNeighbour rule = AbsorbingNeighbour::ParentOrLargest);
// The same with the minimum in square metres on the ground (the frame must match the map's size).
AreaFilterResult filterSmallRegions(RegionMap& map, const FrameGeometry& frame, double minAreaM2);
// minAreaM2 on the ground as pixels of that frame (validated).
double minAreaInPixels(const FrameGeometry& frame, double minAreaM2);
// The same for pixels of a known ground area (a georeferenced raster's), pixelAreaM2 > 0.
double minAreaInPixels(double pixelAreaM2, double minAreaM2);

// Labels to filtered regions: one labelling pass, the raster sieve (sievefilter.h: the rules above with
// AbsorbingNeighbour::Largest), then only the regions that remain are traced. minAreaPx <= 1 filters
// nothing. filter.regionsBefore counts the regions of the unfiltered labels.
struct FilteredRegionMap {
    RegionMap map;
    AreaFilterResult filter;
    double extractMs = 0;  // labelling the regions, and tracing those that remain after the sieve
    double filterMs = 0;   // the sieve: contacts, merging, relabelling
};
// The sieve edits the labels, which then become the map's own: pass an rvalue to spare the copy.
FilteredRegionMap extractFilteredRegions(LabelImage labels, double minAreaPx);

}  // namespace spectramap
