#pragma once
// A label image seen by OpenCV: a CV_16UC1 header over its pixels, no copy. Apart from labelimage.h so that
// the headers that only pass labels on (the classifier interface above all) need no OpenCV.
#include <opencv2/core.hpp>

#include "cube/labelimage.h"

namespace spectramap {

// Valid while the image lives and its size stays; drawing into it edits the image.
inline cv::Mat labelMat(LabelImage& image) {
    return cv::Mat(image.height, image.width, CV_16UC1, image.labels.data());
}
// For reading only (cv::Mat has no const view).
inline cv::Mat labelMat(const LabelImage& image) {
    return labelMat(const_cast<LabelImage&>(image));
}
// A copy of a CV_16UC1 image, continuous or not; throws Error for another type.
LabelImage labelImageFromMat(const cv::Mat& labels);

}  // namespace spectramap
