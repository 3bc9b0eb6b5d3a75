#pragma once
// The optimised classifier for all four measures: one pass over the cube in row chunks on all cores; per
// pixel the dot products with every class at once (dotkernel.h), then a small per-measure epilogue in double.
#include "similarity/kernels/dotkernel.h"
#include "similarity/similaritymeasure.h"

namespace spectramap {

class SimilarityClassifier : public SpectralClassifier {
  public:
    // integer: uint8 cubes take the int16 kernel for SAM, SCM and Euclidean (false: the float kernel, for
    // comparison).
    explicit SimilarityClassifier(SimilarityMeasure measure, kernels::KernelIsa isa = kernels::bestIsa(),
                                  bool integer = true)
        : measure_(measure), isa_(isa), integer_(integer) {}
    SimilarityMeasure measure() const { return measure_; }
    std::string implementation() const override;
    // settings.inputAffine is folded into the reference rows (uint8 on the integer kernel) or applied in the
    // float kernel's registers: never a pass over the cube.
    bool takesInputAffine() const override { return true; }
    ClassificationResult classify(const Cube& cube, const std::vector<ClassReference>& references,
                                  const ClassifierSettings& settings,
                                  Feedback* feedback = nullptr) const override;

  private:
    SimilarityMeasure measure_;
    kernels::KernelIsa isa_;
    bool integer_;
};

}  // namespace spectramap
