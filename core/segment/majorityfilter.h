#pragma once
// The post-classification majority filter (ENVI's "majority analysis"): each pixel takes the most frequent
// label of the k x k window around it, so isolated misclassified pixels in a class take their surroundings'
// label before the regions are traced. Ties keep the pixel's own label when it is among the most frequent,
// else the lowest label of them. Unknown (0) is a label like any other, so a run does not invent classes
// where most pixels stayed unknown. Windows are clipped at the image border.
//
// Cost: a sliding per-column histogram, O(W H k) label updates plus a scan of the labels in use per pixel.
#include "cube/labelimage.h"

namespace spectramap {

// kernelPx: odd, >= 3 (1 returns the labels unchanged). Throws Error for an even or negative size.
LabelImage majorityFilter(const LabelImage& labels, int kernelPx);

}  // namespace spectramap
