#pragma once
// Label images for the segmentation tests: drawn as text (one character per pixel) or random.
#include <opencv2/core.hpp>

#include "cube/labelmat.h"
#include "segment/regionextraction.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace spectramap::test {

// The tests draw their label images with OpenCV: the regions of one (copied into a LabelImage).
inline RegionMap regionsOf(const cv::Mat& labels) {
    return extractRegions(labelImageFromMat(labels));
}

// '0'-'9' are labels 0-9, 'a'-'z' labels 10-35.
inline cv::Mat labelsFromArt(const std::vector<std::string>& rows) {
    const int h = static_cast<int>(rows.size());
    const int w = h ? static_cast<int>(rows[0].size()) : 0;
    cv::Mat labels(h, w, CV_16UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const char c = rows[y][x];
            labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(c >= 'a' ? c - 'a' + 10 : c - '0');
        }
    return labels;
}

// Independent random labels: many one-pixel regions, diagonal touches and checkerboard vertices.
inline cv::Mat randomLabels(int w, int h, int classes, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, classes - 1);
    cv::Mat labels(h, w, CV_16UC1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(pick(rng));
    return labels;
}

// Blobby random labels: a coarse random grid upsampled by nearest neighbour, then a few random rectangles.
inline cv::Mat blobbyLabels(int w, int h, int classes, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, classes - 1);
    cv::Mat labels(h, w, CV_16UC1);
    const int cell = 5;
    std::vector<int> coarse(static_cast<std::size_t>((w / cell + 2) * (h / cell + 2)));
    for (int& c : coarse) c = pick(rng);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(
                coarse[static_cast<std::size_t>((y / cell) * (w / cell + 2) + x / cell)]);
    std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), size(1, 6);
    for (int k = 0; k < w * h / 40; ++k) {
        const int x0 = px(rng), y0 = py(rng), sw = size(rng), sh = size(rng);
        const int v = pick(rng);
        for (int y = y0; y < std::min(h, y0 + sh); ++y)
            for (int x = x0; x < std::min(w, x0 + sw); ++x)
                labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(v);
    }
    return labels;
}

}  // namespace spectramap::test
