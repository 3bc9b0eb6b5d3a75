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
// (GDAL's rule, tried in the same sieve, changed 0.25-0.54 % of the classified benchmark frame's pixels
// against today's filter at minima of 17 to 1000 pixels; this rule changes none there.)
//
// One rule of the region filter is left out: a region inside another's hole goes to that enclosing region
// when it is one of its neighbours, even when another neighbour is larger. Who encloses whom is a property of
// the traced rings, not one the raster's contacts show, so keeping it would cost the tracing this pass
// avoids. The results differ only where a small region touches both its enclosing region and a larger
// neighbour, such as a speck at the inner edge of a thin ring that holds a bigger island: today's filter
// gives it to the ring, the sieve to the island. On the generated cases of test_segment_sieve.cpp (random
// speckle, blobby images, the benchmark's textures with and without speckle, five minimum areas) only a
// hand-made case of that shape differs (14 of 2.1 million pixels); on the classified benchmark frame
// (1886 x 1886, 158,705 regions) nothing differs at minima of 17, 60, 280 and 1000 pixels. With the
// largest-neighbour rule, the region filter (AbsorbingNeighbour::Largest) and the sieve agree exactly, which
// the tests check on every case.
//
// Cost: one labelling pass, two passes over the contacts, one decision per small region (a bucket queue by
// area; most specks have a single neighbour) and one pass over the runs to relabel, in flat arrays with no
// allocation per region. A region's contacts are read again when the region that absorbed it is decided,
// and that region has at least doubled by then, so at most log2(minAreaPx) times.
#include <cstdint>

#include "segment/areafilter.h"
#include "segment/regionextraction.h"

namespace spectramap {

// labels: row-major, width * height, edited in place; regions: connectRuns' result for them, best with the
// vertical contacts listed (else they are found again), replaced by the result for the filtered labels
// (region ids in raster order of first pixels, as extraction numbers them). minAreaPx <= 1 changes nothing.
// Throws Error for an image with more contacts than 32-bit indices reach.
AreaFilterResult sieveSmallRegions(std::uint16_t* labels, int width, int height, RegionRuns& regions,
                                   double minAreaPx);

}  // namespace spectramap
