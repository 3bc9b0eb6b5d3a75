#pragma once
// What a cube's sample values measure, as far as its metadata says: the spectral plot's value axis title.
#include <string>

#include "cube/cubemetadata.h"
#include "cube/sampletype.h"

namespace spectramap {

struct ValueUnit {
    enum class Kind { Unknown, Reflectance, Radiance, DigitalNumber, Other };
    Kind kind = Kind::Unknown;
    std::string unit;               // as the source spells it ("uW/(cm2 sr nm)"); may be empty
    double reflectanceScale = 1.0;  // stored value = reflectance x this ("reflectance scale factor")
};

// From the header fields (ENVI "data units", "reflectance scale factor", GDAL "units"): a known unit wins;
// integer samples without one are digital numbers; floats without one are Unknown.
ValueUnit valueUnitOf(const CubeMetadata& metadata, SampleType sampleType);

}  // namespace spectramap
