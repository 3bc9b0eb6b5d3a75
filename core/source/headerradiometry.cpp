#include "source/headerradiometry.h"

#include "cube/valueunit.h"

namespace spectramap {

Radiometry headerRadiometry(const CubeMetadata& metadata, SampleType sampleType) {
    const ValueUnit unit = valueUnitOf(metadata, sampleType);
    Radiometry r;
    // valueUnitOf takes integers without a unit for digital numbers; the header said nothing then.
    if (unit.unit.empty() && unit.kind != ValueUnit::Kind::Reflectance) return r;
    if (unit.kind == ValueUnit::Kind::Reflectance) {
        r.cubeValues = CubeValues::Reflectance;
        r.reflectanceBy = "as the cubes' headers say";
    } else if (unit.kind == ValueUnit::Kind::DigitalNumber) {
        r.cubeValues = CubeValues::RawCounts;
    }
    return r;
}

}  // namespace spectramap
