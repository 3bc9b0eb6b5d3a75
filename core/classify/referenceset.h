#pragma once
// Checks a set of class references against a cube and puts them in class-id order (ties go to the lower id,
// and score planes come out in this order). For every classifier plugin: what each measure further needs of a
// spectrum (not all zero, not constant) is the plugin's own check, after this one.
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"

namespace spectramap {

// Throws Error when: no references; a spectrum's length differs from the cube's band count; a duplicate or
// out-of-range class id; a non-finite value; a negative threshold.
std::vector<ClassReference> sortedValidatedReferences(const Cube& cube,
                                                      const std::vector<ClassReference>& references);
// "class \"grass\" (id 2)", how errors name a reference.
std::string referenceLabel(const ClassReference& ref);

}  // namespace spectramap
