#include "suzukitopology.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

namespace spectramap {

std::vector<SuzukiRegionTopology> suzukiRegionTopology(const RegionMap& map) {
    const int n = map.regionCount();
    std::vector<SuzukiRegionTopology> out(static_cast<std::size_t>(n));
    if (n == 0) return out;
    const cv::Mat ids = map.regionIdImage();
    struct Hole {
        int region;
        std::vector<cv::Point> contour;
        cv::Rect box;
        double area;
    };
    std::vector<Hole> holes;
    std::vector<cv::Point> firstPixel(static_cast<std::size_t>(n), cv::Point(-1, -1));
    for (int y = 0; y < map.height; ++y)
        for (int k = map.rowStart[y]; k < map.rowStart[y + 1]; ++k)
            if (firstPixel[map.runs[k].region].x < 0) firstPixel[map.runs[k].region] = {map.runs[k].x0, y};

    for (int r = 0; r < n; ++r) {
        const RegionInfo& info = map.regions[r];
        const cv::Rect box(info.minX, info.minY, info.maxX - info.minX + 1, info.maxY - info.minY + 1);
        // The mask with a one-pixel zero margin, so borders on the frame edge are followed like any other.
        cv::Mat mask(box.height + 2, box.width + 2, CV_8UC1, cv::Scalar(0));
        mask(cv::Rect(1, 1, box.width, box.height)).setTo(1, ids(box) == r);
        std::vector<std::vector<cv::Point>> contours;
        std::vector<cv::Vec4i> hierarchy;
        cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE,
                         cv::Point(box.x - 1, box.y - 1));
        for (std::size_t c = 0; c < contours.size(); ++c) {
            if (hierarchy[c][3] < 0) {
                out[r].outerBorder = contours[c];
                continue;
            }
            ++out[r].holes;
            holes.push_back(
                {r, contours[c], cv::boundingRect(contours[c]), std::abs(cv::contourArea(contours[c]))});
        }
    }
    // A region lies inside the hole borders of all its ancestors; the smallest of them is its parent's.
    for (int r = 0; r < n; ++r) {
        const cv::Point p = firstPixel[r];
        double best = -1.0;
        for (const Hole& h : holes) {
            if (h.region == r || !h.box.contains(p)) continue;
            if ((best < 0 || h.area < best) && cv::pointPolygonTest(h.contour, p, false) > 0) {
                best = h.area;
                out[r].parent = h.region;
            }
        }
    }
    return out;
}

}  // namespace spectramap
