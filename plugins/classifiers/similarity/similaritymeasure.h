#pragma once
// The four similarity measures of the built-in classifier plugins (SAM, SID, SCM, Euclidean). Private to
// this kernel library and the plugins that link it: the host knows classifiers only by plugin id.
//
// Scores are kept in natural units (smaller = more similar): SAM in radians, SID in nats, SCM as the angle
// acos(Pearson r) in radians, Euclidean in the cube's data units.
#include <optional>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"

namespace spectramap {

enum class SimilarityMeasure { Sam, Sid, Scm, Euclidean };
std::string measureName(SimilarityMeasure measure);  // "sam", "sid", "scm", "euclidean"
std::optional<SimilarityMeasure> measureFromName(const std::string& name);  // case-insensitive

// sortedValidatedReferences (classify/referenceset.h), then what the measure needs: no all-zero spectrum for
// SAM/SID (and Euclidean on unit-length spectra, checked where it normalises), no constant one for SCM.
std::vector<ClassReference> sortedValidatedReferences(SimilarityMeasure measure, const Cube& cube,
                                                      const std::vector<ClassReference>& references);

}  // namespace spectramap
