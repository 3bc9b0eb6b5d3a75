#include "cube/labelmat.h"

#include "util/error.h"

namespace spectramap {

LabelImage labelImageFromMat(const cv::Mat& labels) {
    if (labels.total() > 0 && labels.type() != CV_16UC1)
        throw Error("a label image must be 16-bit single-channel");
    LabelImage image(labels.cols, labels.rows);
    if (image.pixelCount() > 0) labels.copyTo(labelMat(image));
    return image;
}

}  // namespace spectramap
