#pragma once
// Label image -> regions (Section III-B of the paper: contours with their hierarchy, turned into polygons).
//
// A region is a 4-connected component of equal labels (pixels sharing an edge). Two pixels of one class that
// touch only at a corner are two regions whose polygons touch at that point: 8-connectivity would give
// polygons pinched at a point, which are not valid OGC polygons. Every label value is a class, 0 included.
//
// Geometry is in pixel-corner coordinates (pixel (x, y) covers [x, x+1] x [y, y+1]): each region's polygon is
// exactly the union of its pixels, its outer ring and holes are chains of boundary arcs shared with the
// neighbours (see boundarygraph.h), so adjacent polygons neither overlap nor leave gaps, and a region
// touching the frame is closed along the frame border.
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

#include "cube/labelimage.h"
#include "segment/boundarygraph.h"
#include "segment/gridgeometry.h"

namespace spectramap {

struct RegionInfo {
    std::uint16_t classId = 0;
    std::int64_t pixelArea = 0;
    int parent = -1;  // the region whose hole holds this one; -1 when it lies in no other region's hole
    int minX = 0, minY = 0, maxX = 0, maxY = 0;  // bounding box of its pixels (inclusive)
};

// One region with its polygon, as handed to writers and the GUI.
struct Region {
    int id = 0;
    std::uint16_t classId = 0;
    std::int64_t pixelArea = 0;
    int parentId = -1;
    GridPolygon polygon;  // outer ring first, then holes; pixel-corner coordinates
};

// The regions of one label image: the labels themselves (the base), runs, region attributes and the shared
// boundary graph, kept consistent with each other (the area filter edits all of them together).
struct RegionMap : LabelImage {
    std::vector<PixelRun> runs;          // row-major; row y at [rowStart[y], rowStart[y + 1])
    std::vector<std::int32_t> rowStart;  // height + 1 entries
    std::vector<RegionInfo> regions;     // ids in raster order of each region's first pixel
    BoundaryGraph graph;

    int regionCount() const { return static_cast<int>(regions.size()); }
    int regionAt(int x, int y) const;
    // The polygon of one region, from the graph's arcs or from approximated arcs.
    GridPolygon polygon(int region, const ArcPoints* arcPoints = nullptr) const {
        return assemblePolygon(graph, region, arcPoints);
    }
    std::vector<Region> toRegions(const ArcPoints* arcPoints = nullptr) const;
    // A region id per pixel (CV_32SC1).
    cv::Mat regionIdImage() const;
};

// Two runs of consecutive rows (indices into the runs) that share pixel edges and differ in label.
struct RunContact {
    std::int32_t above = 0;
    std::int32_t below = 0;
};

// Runs of equal labels per row (row y at [rowStart[y], rowStart[y + 1])) joined into 4-connected regions,
// numbered in raster order of their first pixel; returns the region count. The first step of extraction,
// without the boundary tracing. With verticalContacts, also every pair of runs of different labels in
// consecutive rows that share pixel edges, in raster order (the walk that joins the runs finds them anyway).
int connectRuns(const std::uint16_t* labels, int width, int height, std::vector<PixelRun>& runs,
                std::vector<std::int32_t>& rowStart, std::vector<RunContact>* verticalContacts = nullptr);

// The 4-connected regions of a label image as runs (connectRuns' result), before any boundary is traced.
struct RegionRuns {
    std::vector<PixelRun> runs;
    std::vector<std::int32_t> rowStart;
    int regionCount = 0;
    std::vector<RunContact> verticalContacts;  // only when asked for (then verticalContactsListed)
    bool verticalContactsListed = false;
};
// Throws Error when the label count does not match the size.
RegionRuns connectRuns(const LabelImage& labels, bool withVerticalContacts = false);

// The regions of a label image (a classification result, a label raster, ...), which the map keeps: pass an
// rvalue (std::move, or a label image made for it) and it is taken over without a copy. Throws Error when
// the label count does not match the size.
RegionMap extractRegions(LabelImage labels);
// The same when the runs are known already (they must be connectRuns' result for these labels): traces only.
RegionMap extractRegions(LabelImage labels, RegionRuns runs);

// Recomputes region attributes (area, bounding box, class, parents) from runs, labels and graph.
void refreshRegionInfo(RegionMap& map);

}  // namespace spectramap
