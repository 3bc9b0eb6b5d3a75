#include "bench/syntheticlabels.h"

#include <opencv2/imgproc.hpp>

#include <random>

#include "util/error.h"

namespace spectramap {

cv::Mat generateSyntheticLabels(const SyntheticLabelOptions& options) {
    if (options.width <= 0 || options.height <= 0 || options.classCount <= 0 || options.classCount > 65536)
        throw Error("synthetic labels: bad size or class count");
    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int w = options.width, h = options.height;
    const int gw = std::max(2, static_cast<int>(w / options.featureSizePx) + 3);
    const int gh = std::max(2, static_cast<int>(h / options.featureSizePx) + 3);
    cv::Mat labels(h, w, CV_16UC1, cv::Scalar(0));
    cv::Mat best(h, w, CV_32FC1, cv::Scalar(-1e9));
    cv::Mat coarse(gh, gw, CV_32FC1), field;
    for (int k = 0; k < options.classCount; ++k) {
        for (int y = 0; y < gh; ++y)
            for (int x = 0; x < gw; ++x) coarse.at<float>(y, x) = unit(rng);
        cv::resize(coarse, field, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
        const cv::Mat better = field > best;
        field.copyTo(best, better);
        labels.setTo(k, better);
    }
    std::uniform_int_distribution<int> px(0, w - 1), py(0, h - 1), cls(0, options.classCount - 1);
    std::uniform_real_distribution<double> axis(2.0, 14.0), angle(0.0, 180.0);
    for (int i = 0; i < options.islandCount; ++i)
        cv::ellipse(labels,
                    cv::RotatedRect(cv::Point2f(px(rng), py(rng)), cv::Size2f(2 * axis(rng), 2 * axis(rng)),
                                    angle(rng)),
                    cv::Scalar(cls(rng)), cv::FILLED, cv::LINE_8);
    for (int i = 0; i < options.speckleCount; ++i) {
        const int x = px(rng), y = py(rng), size = 1 + (i % 2);
        labels(cv::Rect(x, y, std::min(size, w - x), std::min(size, h - y))).setTo(cls(rng));
    }
    return labels;
}

}  // namespace spectramap
