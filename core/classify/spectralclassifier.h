#pragma once
// Pixel-wise classification by spectral similarity: every pixel takes the most similar reference class unless
// even that one is more dissimilar than the threshold, in which case it stays unknown (label 0).
//
// Part of the classifier plugin contract (plugin/classifierplugin.h): a classifier is known to the host only
// by its plugin id, and its scores come in the threshold unit its plugin's metadata declares (smaller = more
// similar).
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "spectral/bandaffine.h"
#include "cube/cube.h"
#include "cube/labelimage.h"

namespace spectramap {

class Feedback;

// One class to compare against, already resampled to the cube's bands (one value per band).
struct ClassReference {
    int classId = 0;  // > 0, the label written for pixels of this class
    std::string name;
    std::vector<double> spectrum;
    std::optional<double> threshold;  // overrides the global threshold for this class
};

struct ClassifierSettings {
    // Largest score still accepted; +infinity accepts every pixel (no rejection).
    double threshold = std::numeric_limits<double>::infinity();
    int threads = 0;                 // 0: one per core
    bool keepClassScores = false;    // also return one score image per class
    bool euclideanUnitNorm = false;  // Euclidean only: compare unit-length spectra instead of raw data
    // Classify scale_b * x_b + shift_b instead of the stored samples x (a frame's radiometric calibration);
    // one value per cube band. Only for classifiers whose takesInputAffine() is true: the host applies it to
    // the cube for the others (FrameClassifier).
    std::optional<BandAffine> inputAffine;
};

// The label image (0 = unknown) with the scores behind it, on the same pixel grid.
struct ClassificationResult : LabelImage {
    std::vector<float> bestScore;    // row-major; NaN where the pixel has no valid spectrum
    std::vector<float> classScores;  // when requested: class-major planes, classScores[k * width*height + i]
    std::vector<int> classIds;       // class id of each score plane / reference, in reference order
};

// The interface every classifier plugin's work object implements (a plain core class; plugins only create
// it).
class SpectralClassifier {
  public:
    virtual ~SpectralClassifier() = default;
    // Which code path does the work, for reports such as `bench` ("avx512"); empty when there is one only.
    virtual std::string implementation() const { return {}; }
    // Whether classify() honours settings.inputAffine (false: the host calibrates the cube first).
    virtual bool takesInputAffine() const { return false; }
    // Throws Error for references that do not match the cube (band count) or are unusable (all zero).
    virtual ClassificationResult classify(const Cube& cube, const std::vector<ClassReference>& references,
                                          const ClassifierSettings& settings,
                                          Feedback* feedback = nullptr) const = 0;
};

}  // namespace spectramap
