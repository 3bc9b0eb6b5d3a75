#pragma once
// Pixel-wise classification by spectral similarity: every pixel takes the most similar reference class unless
// even that one is more dissimilar than the threshold, in which case it stays unknown (label 0).
//
// Scores are kept in natural units (smaller = more similar): SAM in radians, SID in nats, SCM as the angle
// acos(Pearson r) in radians, Euclidean in the cube's data units. See README.md, "Similarity measures".
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cube/cube.h"
#include "cube/labelimage.h"

namespace spectramap {

class Feedback;

enum class SimilarityMeasure { Sam, Sid, Scm, Euclidean };
std::string measureName(SimilarityMeasure measure);  // "sam", "sid", "scm", "euclidean"
std::optional<SimilarityMeasure> measureFromName(const std::string& name);  // case-insensitive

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
    virtual SimilarityMeasure measure() const = 0;
    // Throws Error for references that do not match the cube (band count) or are unusable (all zero).
    virtual ClassificationResult classify(const Cube& cube, const std::vector<ClassReference>& references,
                                          const ClassifierSettings& settings,
                                          Feedback* feedback = nullptr) const = 0;
};

}  // namespace spectramap
