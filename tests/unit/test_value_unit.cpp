// The unit of a cube's values, from what its header says (the spectral plot's value axis).
#include <gtest/gtest.h>

#include "cube/cubereader.h"
#include "cube/valueunit.h"
#include "enviwriter.h"
#include "testdata.h"

using namespace spectramap;

namespace {

CubeMetadata withField(const std::string& key, const std::string& value) {
    CubeMetadata meta;
    meta.sourceFields[key] = value;
    return meta;
}

// A 2 x 2 x 3 ENVI cube of the given data type with extra header lines, read back through the real reader.
ValueUnit unitOfEnvi(const test::TempDir& dir, int dataType, const std::string& extra) {
    const auto path = dir / "cube.img";
    const int bytes = dataType == 1 ? 1 : dataType == 4 ? 4 : 2;
    test::writeRaw(path, std::vector<char>(static_cast<std::size_t>(2 * 2 * 3 * bytes), 0));
    test::writeText(dir / "cube.hdr", test::enviHeader(2, 2, 3, dataType, "bsq", extra));
    const Cube cube = readCube(path);
    return valueUnitOf(cube.metadata(), cube.sampleType());
}

}  // namespace

TEST(ValueUnit, ReflectanceScaleFactorMeansReflectance) {
    const ValueUnit unit = valueUnitOf(withField("reflectance_scale_factor", "10000"), SampleType::UInt16);
    EXPECT_EQ(unit.kind, ValueUnit::Kind::Reflectance);
    EXPECT_DOUBLE_EQ(unit.reflectanceScale, 10000);
}

TEST(ValueUnit, DataUnitsNameRadianceOrReflectance) {
    const ValueUnit radiance = valueUnitOf(withField("data units", "uW/(cm2 sr nm)"), SampleType::Float32);
    EXPECT_EQ(radiance.kind, ValueUnit::Kind::Radiance);
    EXPECT_EQ(radiance.unit, "uW/(cm2 sr nm)");
    EXPECT_EQ(valueUnitOf(withField("Data_Units", "Reflectance"), SampleType::Float32).kind,
              ValueUnit::Kind::Reflectance);
    const ValueUnit other = valueUnitOf(withField("units", "K"), SampleType::Float32);
    EXPECT_EQ(other.kind, ValueUnit::Kind::Other);
    EXPECT_EQ(other.unit, "K");
}

TEST(ValueUnit, WithoutAUnitIntegersAreDigitalNumbersAndFloatsUnknown) {
    EXPECT_EQ(valueUnitOf({}, SampleType::UInt16).kind, ValueUnit::Kind::DigitalNumber);
    EXPECT_EQ(valueUnitOf({}, SampleType::Float32).kind, ValueUnit::Kind::Unknown);
    CubeMetadata converted;
    converted.sourceSampleType = "Int32";  // stored as int32, held as float32
    EXPECT_EQ(valueUnitOf(converted, SampleType::Float32).kind, ValueUnit::Kind::DigitalNumber);
    converted.sourceSampleType = "Float64";
    EXPECT_EQ(valueUnitOf(converted, SampleType::Float32).kind, ValueUnit::Kind::Unknown);
}

TEST(ValueUnit, ReadFromARealEnviHeader) {
    test::TempDir dir;
    const ValueUnit scaled = unitOfEnvi(dir, 12, "reflectance scale factor = 10000\n");
    EXPECT_EQ(scaled.kind, ValueUnit::Kind::Reflectance);
    EXPECT_DOUBLE_EQ(scaled.reflectanceScale, 10000);
    EXPECT_EQ(unitOfEnvi(dir, 12, "").kind, ValueUnit::Kind::DigitalNumber);
    EXPECT_EQ(unitOfEnvi(dir, 4, "").kind, ValueUnit::Kind::Unknown);
}
