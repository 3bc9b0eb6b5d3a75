#pragma once
// A generated label frame for tests and benchmarks: smooth class fields (large natural-looking regions with
// curved boundaries), small elliptical islands and speckle, a few thousand regions on the default size.
#include <opencv2/core.hpp>

namespace spectramap {

struct SyntheticLabelOptions {
    int width = 1886;  // the paper's frame size
    int height = 1886;
    int classCount = 6;
    double featureSizePx = 110.0;  // scale of the smooth class fields
    int islandCount = 1500;        // ellipses with semi-axes of 2 to 14 pixels
    int speckleCount = 1500;       // single pixels and 2x2 blocks
    unsigned seed = 1;
};

// CV_16UC1, labels 0 .. classCount - 1, deterministic for a seed.
cv::Mat generateSyntheticLabels(const SyntheticLabelOptions& options = {});

}  // namespace spectramap
