#pragma once
// The area filter on the raster, before any boundary is traced (a sieve, as GDAL's and ENVI's): its cost is
// linear in pixels whatever the number of regions, so speckled classifier output with hundreds of thousands
// of specks costs little more than a smooth frame. One labelling pass (connectRuns) gives each 4-connected
// region its area and its contacts with its neighbours (shared boundary length in pixel edges); regions
// below the minimum are merged into a neighbour, smallest first (ties: the lower id), and the raster and
// its runs are relabelled once. Region extraction then traces only the regions that remain.
//
// Which neighbour takes a region is today's region-level rule (filterSmallRegions), not GDAL's longest
// shared boundary, so that results stay those of the region filter: the only neighbour if there is one,
// else the largest neighbour (ties: the longer shared boundary, then the lower id). A region grown by
// absorption that is still short is considered again, and same-class regions that come to touch merge.
//
// One rule of the region filter is left out: a region inside another's hole goes to that enclosing region
// when it is one of its neighbours. Who encloses whom is a global property of the boundary topology (the
// rings of the traced graph), not one the raster's contacts show, so it would cost the tracing this pass
// avoids. The two filters decide differently only for a small region that touches its enclosing region and
// a larger neighbour that the enclosing region does not hold in the same hole... TODO
#include <cstdint>

#include "segment/areafilter.h"
#include "segment/regionextraction.h"

namespace spectramap {

// labels: row-major, width * height, edited in place; regions: connectRuns' result for them, replaced by
// the result for the filtered labels (region ids in raster order of first pixels, as extraction numbers
// them). minAreaPx <= 1 changes nothing.
AreaFilterResult sieveSmallRegions(std::uint16_t* labels, int width, int height, RegionRuns& regions,
                                   double minAreaPx);

}  // namespace spectramap
