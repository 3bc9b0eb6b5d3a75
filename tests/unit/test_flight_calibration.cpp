// A flight's calibration from what the field team recorded (source/flightcalibration.h): panels in its
// frames (white reference, empirical line), a dark cube, a white-reference cube, exposure changes; the
// flight file carrying it (schema version 2); the pipeline applying it; and the refusals, each naming the
// file and the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>

#include "calibrate/panelsfile.h"
#include "classify/libraryreferences.h"
#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "errors.h"
#include "source/flightcalibration.h"
#include "spectral/pixelpick.h"
#include "testdata.h"
#include "util/error.h"

namespace spectramap {
namespace {

using test::contains;
using test::errorOf;

constexpr int kBands = 10;
constexpr int kWidth = 48, kHeight = 32;
const PixelRect kWhite{4, 4, 8, 8};
const PixelRect kGrey{16, 4, 8, 8};

// The sensor: DN = rho * response_b * exposureMs + dark_b (+ noise), uint8 as the Ultris writes.
struct Sensor {
    std::vector<double> response, dark, wavelengthsNm;
    Sensor() {
        for (int b = 0; b < kBands; ++b) {
            response.push_back(8.0 + 2.5 * b - 0.2 * b * b);  // counts per unit reflectance per ms
            dark.push_back(10.0 + 0.5 * b);
            wavelengthsNm.push_back(450.0 + 50.0 * b);
        }
    }
    double dn(int b, double rho, double exposureMs) const { return rho * response[b] * exposureMs + dark[b]; }
};

struct PaintedPanel {
    PixelRect rect;
    double reflectance;
};

// light: the irradiance relative to the sun of frame 0 (a cloud: 0.5, bluer), per band.
Cube rawFrame(const Sensor& s, double exposureMs, double ground, const std::vector<PaintedPanel>& panels,
              unsigned seed, double noiseDn = 0.8, const std::vector<double>& light = {}) {
    Cube cube(kHeight, kWidth, kBands, SampleType::UInt8);
    cube.metadata().wavelengthsNm = s.wavelengthsNm;
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseDn);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            double rho = ground + 0.1 * std::sin(0.3 * x);
            for (const PaintedPanel& p : panels)
                if (x >= p.rect.x && x < p.rect.x + p.rect.width && y >= p.rect.y && y < p.rect.y + p.rect.height)
                    rho = p.reflectance;
            for (int b = 0; b < kBands; ++b)
                cube.setSample(x, y, b,
                               s.dn(b, rho * (light.empty() ? 1.0 : light[b]), exposureMs) + noise(rng));
        }
    return cube;
}

// A flight of three raw frames (the first shows a white and a grey panel) at exposures 10, 12.5, 8 ms.
struct RawFlight {
    test::TempDir dir;
    Sensor sensor;
    Flight flight;
    const std::vector<double> exposuresMs{10.0, 12.5, 8.0};

    // cloudOnLast: the last frame lies under a cloud (half the light, bluer) and shows the panels again.
    explicit RawFlight(bool withExposure = true, bool cloudOnLast = false) {
        for (int i = 0; i < 3; ++i) {
            const bool cloud = cloudOnLast && i == 2;
            const std::vector<PaintedPanel> panels = i == 0 || cloud
                                                         ? std::vector<PaintedPanel>{{kWhite, 0.95}, {kGrey, 0.30}}
                                                         : std::vector<PaintedPanel>{};
            std::vector<double> light;
            if (cloud)
                for (int b = 0; b < kBands; ++b) light.push_back(0.5 * (1.15 - 0.03 * b));
            const std::string name = "frame_" + std::to_string(i) + ".img";
            writeCubeEnvi(rawFrame(sensor, exposuresMs[i], 0.35, panels, 7 + i, 0.8, light), dir / name);
            FlightFrame frame;
            frame.id = i;
            frame.cube = name;
            frame.timeUtcMs = 1713457800000LL + 1000 * i;
            frame.pose = {30.6, -96.4, 130, 40, 0, 35};
            if (withExposure) frame.integrationMs = exposuresMs[i];
            flight.frames.push_back(frame);
        }
        flight.camera.widthPx = kWidth;
        flight.camera.heightPx = kHeight;
        flight.camera.bands = kBands;
        flight.camera.fovDeg = 35;
        flight.radiometry.cubeValues = CubeValues::RawCounts;
        saveFlight(flight, dir / "flight.json");
        flight = loadFlight(dir / "flight.json");
    }

    std::filesystem::path writeDark(int width = kWidth, int bands = kBands) const {
        Cube dark(kHeight, width, bands, SampleType::UInt8);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < width; ++x)
                for (int b = 0; b < bands; ++b) dark.setSample(x, y, b, sensor.dark[b % kBands]);
        const auto path = dir / ("dark_" + std::to_string(width) + "_" + std::to_string(bands) + ".img");
        writeCubeEnvi(dark, path);
        return path;
    }

    PanelsFile panels(bool withGrey = true, bool againOnLast = false) const {
        PanelsFile p;
        p.panels.push_back({"white", 0, kWhite, 0.95, {}});
        if (withGrey) p.panels.push_back({"grey", 0, kGrey, 0.30, {}});
        if (againOnLast) {
            p.panels.push_back({"white again", 2, kWhite, 0.95, {}});
            p.panels.push_back({"grey again", 2, kGrey, 0.30, {}});
        }
        return p;
    }
};

// The calibrated reflectance of the ground column x = 30 (rho 0.35 + 0.1 sin(9)) on a frame.
double meanAbsError(const RawFlight& f, const RadiometricCalibration& c, int frameIndex) {
    const FlightFrame& frame = f.flight.frames[frameIndex];
    const Cube raw = readCube(f.flight.cubePath(frame));
    const Cube rho = c.apply(raw, frame.integrationMs, frame.timeUtcMs);
    double error = 0;
    int n = 0;
    for (int y = 16; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int b = 0; b < kBands; ++b, ++n)
                error += std::abs(rho.sample(x, y, b) - (0.35 + 0.1 * std::sin(0.3 * x)));
    return error / n;
}

TEST(FlightCalibration, TwoPanelsGiveAnEmpiricalLineThatServesEveryExposure) {
    const RawFlight f;
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = f.panels();
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    const StoredCalibration& s = build.calibration;
    EXPECT_EQ(s.method, CalibrationMethod::EmpiricalLine);
    ASSERT_TRUE(s.calibration.referenceIntegrationMs);
    EXPECT_DOUBLE_EQ(*s.calibration.referenceIntegrationMs, 10.0);  // the panels' frame
    ASSERT_EQ(s.rmsResidual.size(), static_cast<std::size_t>(kBands));
    for (int b = 0; b < kBands; ++b) {
        EXPECT_NEAR(s.calibration.gain[b], 1.0 / (f.sensor.response[b] * 10.0), 0.03 * s.calibration.gain[b]);
        EXPECT_NEAR(s.calibration.darkDn[b], f.sensor.dark[b], 0.5);
    }
    EXPECT_TRUE(contains(s.source, "panel \"white\" (frame 0)"));
    EXPECT_TRUE(contains(s.source, "dark"));
    ASSERT_EQ(build.panels.size(), 2u);
    EXPECT_EQ(build.panels[0].pixels, 64);
    // Every frame, whatever its exposure, comes out as the ground's reflectance.
    for (int i = 0; i < 3; ++i) EXPECT_LT(meanAbsError(f, s.calibration, i), 0.02) << "frame " << i;
}

TEST(FlightCalibration, PanelsSeenAgainUnderACloudMeasureItsLight) {
    const RawFlight f(true, true);
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = f.panels();
    // From the first frame's panels alone, the cloud's frame comes out at about half its reflectance.
    const CalibrationBuild sunOnly = buildCalibration(f.flight, inputs);
    EXPECT_TRUE(sunOnly.calibration.calibration.illumination.empty());
    EXPECT_GT(meanAbsError(f, sunOnly.calibration.calibration, 2), 0.1);

    inputs.panels = f.panels(true, true);
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    const RadiometricCalibration& c = build.calibration.calibration;
    ASSERT_EQ(c.illumination.size(), 2u);  // the reference frame's light (1) and the cloud's
    EXPECT_EQ(c.illumination[0].frameId, 0);
    EXPECT_EQ(c.illumination[1].frameId, 2);
    for (int b = 0; b < kBands; ++b) EXPECT_NEAR(c.illumination[1].relative[b], 0.5 * (1.15 - 0.03 * b), 0.02) << b;
    for (int i = 0; i < 3; ++i) EXPECT_LT(meanAbsError(f, c, i), 0.02) << "frame " << i;
    EXPECT_TRUE(contains(build.calibration.source, "light measured on the panels of frame 2"));
    ASSERT_FALSE(build.warnings.empty());
    EXPECT_TRUE(contains(build.warnings.back(), "frame 2: the light is 0.51 of the reference"));
    // The flight file keeps the samples; the pipeline's affine map for frame 2 divides by its light.
    saveFlight(withCalibration(f.flight, build.calibration), f.dir / "cloud.json");
    const Flight back = loadFlight(f.dir / "cloud.json");
    EXPECT_EQ(back.radiometry.calibration->calibration.illumination, c.illumination);
    const BandAffine frame2 = c.affineFor(12.5, f.flight.frames[2].timeUtcMs);
    const BandAffine frame0 = c.affineFor(12.5, f.flight.frames[0].timeUtcMs);
    EXPECT_NEAR(frame2.scale[0] * c.illumination[1].relative[0], frame0.scale[0], 1e-12);
}

TEST(FlightCalibration, OnePanelIsAWhiteReferenceAndMissingDarkIsWarned) {
    const RawFlight f;
    CalibrationInputs inputs;
    inputs.panels = f.panels(false);
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    EXPECT_EQ(build.calibration.method, CalibrationMethod::WhiteReference);
    EXPECT_TRUE(build.calibration.rmsResidual.empty());
    ASSERT_FALSE(build.warnings.empty());
    EXPECT_TRUE(contains(build.warnings.back(), "no dark reference"));
    inputs.darkCube = f.writeDark();
    const CalibrationBuild withDark = buildCalibration(f.flight, inputs);
    for (int i = 0; i < 3; ++i)
        EXPECT_LT(meanAbsError(f, withDark.calibration.calibration, i), 0.02) << "frame " << i;
}

TEST(FlightCalibration, WithoutExposureTimesFramesAreNotScaledAndTheErrorShows) {
    const RawFlight f(false);
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = f.panels();
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    EXPECT_FALSE(build.calibration.calibration.referenceIntegrationMs);
    EXPECT_LT(meanAbsError(f, build.calibration.calibration, 0), 0.02);
    EXPECT_GT(meanAbsError(f, build.calibration.calibration, 1), 0.05);  // 12.5 ms read as 10 ms
}

TEST(FlightCalibration, AWhiteReferenceCubeWithItsExposure) {
    const RawFlight f;
    Cube white = rawFrame(f.sensor, 5.0, 0.99, {}, 3, 0.5);
    for (int y = 0; y < kHeight; ++y)  // a uniform panel, no ground texture
        for (int x = 0; x < kWidth; ++x)
            for (int b = 0; b < kBands; ++b) white.setSample(x, y, b, f.sensor.dn(b, 0.99, 5.0));
    writeCubeEnvi(white, f.dir / "white.img");
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.whiteCube = f.dir / "white.img";
    inputs.whiteIntegrationMs = 5.0;
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    EXPECT_EQ(build.calibration.method, CalibrationMethod::WhiteReference);
    EXPECT_DOUBLE_EQ(*build.calibration.calibration.referenceIntegrationMs, 5.0);
    for (int i = 0; i < 3; ++i)
        EXPECT_LT(meanAbsError(f, build.calibration.calibration, i), 0.02) << "frame " << i;
    // Without its exposure while the frames have theirs: which exposure the gain belongs to is unknown.
    inputs.whiteIntegrationMs.reset();
    inputs.panels = f.panels(false);
    EXPECT_TRUE(contains(errorOf([&] { buildCalibration(f.flight, inputs); }), "has no exposure time"));
}

TEST(FlightCalibration, APanelSpectrumFileIsResampledAndMustCoverTheBands) {
    const RawFlight f;
    {
        std::ofstream csv(f.dir / "grey.csv");
        csv << "name";
        for (int nm = 400; nm <= 1000; nm += 10) csv << "," << nm;
        csv << "\ngrey panel";
        for (int nm = 400; nm <= 1000; nm += 10) csv << ",0.30";
        csv << "\n";
    }
    PanelsFile panels = f.panels();
    panels.panels[1].reflectance.reset();
    panels.panels[1].reflectanceFile = "grey.csv";
    savePanelsFile(panels, f.dir / "panels.json");
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = loadPanelsFile(f.dir / "panels.json");
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    ASSERT_EQ(build.panels.size(), 2u);
    for (double r : build.panels[1].reflectance) EXPECT_NEAR(r, 0.30, 1e-9);

    {
        std::ofstream csv(f.dir / "short.csv");  // 400-700 nm: the sensor's bands reach 900 nm
        csv << "name";
        for (int nm = 400; nm <= 700; nm += 10) csv << "," << nm;
        csv << "\nshort";
        for (int nm = 400; nm <= 700; nm += 10) csv << ",0.30";
        csv << "\n";
    }
    inputs.panels.panels[1].reflectanceFile = "short.csv";
    const std::string error = errorOf([&] { buildCalibration(f.flight, inputs); });
    EXPECT_TRUE(contains(error, "short.csv"));
    EXPECT_TRUE(contains(error, "does not cover bands 6, 7, 8, 9 (750-900 nm)"));
}

TEST(FlightCalibration, BadInputsAreClearErrorsOrWarnings) {
    const RawFlight f;
    CalibrationInputs inputs;
    EXPECT_TRUE(contains(errorOf([&] { buildCalibration(f.flight, inputs); }), "needs a white-reference cube"));

    inputs.panels = f.panels();
    inputs.panels.panels[0].rect = {40, 4, 12, 8};  // past the right edge
    std::string error = errorOf([&] { buildCalibration(f.flight, inputs); });
    EXPECT_TRUE(contains(error, "panel \"white\" (frame 0)"));
    EXPECT_TRUE(contains(error, "not inside the 48 x 32 px frame"));

    inputs.panels = f.panels();
    inputs.panels.panels[1].frameId = 9;
    EXPECT_TRUE(contains(errorOf([&] { buildCalibration(f.flight, inputs); }), "the flight has no frame 9"));

    // Dark above the white panel's counts in some bands (a dark cube of another exposure, or of daylight).
    inputs.panels = f.panels(false);
    {
        Cube bright(kHeight, kWidth, kBands, SampleType::UInt8);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x)
                for (int b = 0; b < kBands; ++b) bright.setSample(x, y, b, b < 2 ? 250 : f.sensor.dark[b]);
        writeCubeEnvi(bright, f.dir / "bright_dark.img");
    }
    inputs.darkCube = f.dir / "bright_dark.img";
    error = errorOf([&] { buildCalibration(f.flight, inputs); });
    EXPECT_TRUE(contains(error, "at or below the dark level in bands 0, 1"));

    // A dark cube with another band count is refused; one of another size is used with a warning.
    inputs.darkCube = f.writeDark(kWidth, kBands + 2);
    error = errorOf([&] { buildCalibration(f.flight, inputs); });
    EXPECT_TRUE(contains(error, "dark_48_12.img"));
    EXPECT_TRUE(contains(error, "has 12 bands, the flight's camera 10"));
    inputs.darkCube = f.writeDark(20, kBands);
    const CalibrationBuild build = buildCalibration(f.flight, inputs);
    ASSERT_FALSE(build.warnings.empty());
    EXPECT_TRUE(contains(build.warnings.front(), "the dark cube is 20 x 32 px, the frames 48 x 32 px"));
}

TEST(FlightCalibration, SaturatedPanelPixelsAreLeftOutAndReported) {
    RawFlight f;
    // Frame 0 again, its white panel half blown out.
    Cube raw = readCube(f.flight.cubePath(f.flight.frames[0]));
    for (int y = kWhite.y; y < kWhite.y + 4; ++y)
        for (int x = kWhite.x; x < kWhite.x + kWhite.width; ++x) raw.setSample(x, y, 3, 255);
    writeCubeEnvi(raw, f.flight.cubePath(f.flight.frames[0]));
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = f.panels();
    CalibrationBuild build = buildCalibration(f.flight, inputs);
    EXPECT_EQ(build.panels[0].saturatedPixels, 32);
    EXPECT_EQ(build.panels[0].pixels, 32);
    ASSERT_FALSE(build.warnings.empty());
    EXPECT_TRUE(contains(build.warnings.front(), "panel \"white\" (frame 0): 32 of 64 pixels are saturated"));
    // All of it: nothing left to average is an error.
    for (int y = kWhite.y; y < kWhite.y + kWhite.height; ++y)
        for (int x = kWhite.x; x < kWhite.x + kWhite.width; ++x) raw.setSample(x, y, 3, 255);
    writeCubeEnvi(raw, f.flight.cubePath(f.flight.frames[0]));
    EXPECT_TRUE(contains(errorOf([&] { buildCalibration(f.flight, inputs); }), "64 saturated of 64"));
}

TEST(FlightCalibration, TheFlightFileCarriesItAndVersionOneStillReads) {
    const RawFlight f;
    CalibrationInputs inputs;
    inputs.darkCube = f.writeDark();
    inputs.panels = f.panels();
    const Flight calibrated = withCalibration(f.flight, buildCalibration(f.flight, inputs).calibration);
    EXPECT_EQ(flightSchemaVersionNeeded(calibrated), 2);
    saveFlight(calibrated, f.dir / "calibrated.json");
    const Flight back = loadFlight(f.dir / "calibrated.json");
    ASSERT_TRUE(back.radiometry.calibration);
    EXPECT_EQ(back.radiometry.cubeValues, CubeValues::RawCounts);
    EXPECT_EQ(back.radiometry.calibration->calibration.gain, calibrated.radiometry.calibration->calibration.gain);
    EXPECT_EQ(back.radiometry.calibration->rmsResidual, calibrated.radiometry.calibration->rmsResidual);
    EXPECT_EQ(back.frames[1].integrationMs, std::optional<double>(12.5));

    // A flight with nothing of version 2 is still written as version 1.
    Flight plain = back;
    plain.radiometry = {};
    for (FlightFrame& frame : plain.frames) frame.integrationMs.reset();
    EXPECT_EQ(flightSchemaVersionNeeded(plain), 1);
    EXPECT_TRUE(contains(flightToJson(plain), "\"version\": 1,"));

    // Reflectance cubes with a calibration would be calibrated twice.
    Flight twice = back;
    twice.radiometry.cubeValues = CubeValues::Reflectance;
    twice.radiometry.reflectanceBy = "Cuvis SDK";
    const std::string error = errorOf([&] { saveFlight(twice, f.dir / "twice.json"); });
    EXPECT_TRUE(contains(error, "reflectance already (Cuvis SDK)"));
    EXPECT_TRUE(contains(error, "would apply twice"));

    // A frame without the exposure its calibration scales by is named.
    Flight noExposure = back;
    noExposure.frames[2].integrationMs.reset();
    EXPECT_TRUE(contains(errorOf([&] { saveFlight(noExposure, f.dir / "x.json"); }),
                         "frame 2: has no integrationMs"));
}

TEST(PanelsFile, RefusesWhatANoteCannotMean) {
    const test::TempDir dir;
    auto errorFor = [&](const std::string& panel) {
        return errorOf([&] {
            panelsFromJson("{\"format\":\"spectramap-panels\",\"version\":1,\"panels\":[" + panel + "]}",
                           dir / "panels.json");
        });
    };
    EXPECT_TRUE(contains(errorFor("{\"name\":\"w\",\"frame\":0,\"x\":0,\"y\":0,\"width\":4,\"height\":4}"),
                         "exactly one of \"reflectance\""));
    EXPECT_TRUE(contains(errorFor("{\"name\":\"w\",\"frame\":0,\"x\":0,\"y\":0,\"width\":4,\"height\":4,"
                                  "\"reflectance\":95}"),
                         "a percentage? 95 % is 0.95"));
    EXPECT_TRUE(contains(errorFor("{\"name\":\"w\",\"frame\":0,\"x\":0,\"y\":0,\"width\":0,\"height\":4,"
                                  "\"reflectance\":0.9}"),
                         "panel \"w\": the rectangle 0 x 4 px is empty"));
    EXPECT_TRUE(contains(errorOf([&] { panelsFromJson("{\"format\":\"x\"}", dir / "p.json"); }),
                         "not a panels file"));
    const PanelsFile round =
        panelsFromJson(panelsToJson(PanelsFile{{{"white", 3, {1, 2, 3, 4}, 0.95, {}},
                                                {"grey", 3, {9, 2, 3, 4}, std::nullopt, "grey.csv"}},
                                               {}}),
                       dir / "p.json");
    ASSERT_EQ(round.panels.size(), 2u);
    EXPECT_EQ(round.panels[1].reflectanceFile, "grey.csv");
    EXPECT_EQ(round.panels[0].rect.height, 4);
}

TEST(LibraryReferences, ReflectanceReferencesTakeTheCubesReflectanceScale) {
    Cube cube(1, 1, 3, SampleType::Int16);
    cube.metadata().sourceFields["reflectance scale factor"] = "10000";
    SpectralLibrary library;
    SpectralClass grass;
    grass.id = 1;
    grass.name = "grass";
    ReferenceSpectrum s;
    s.values = {0.1, 0.2, 0.3};
    s.valueUnit = "reflectance";
    grass.spectra.push_back(s);
    library.addClass(grass);
    const std::vector<ClassReference> refs = referencesForCube(library, cube);
    ASSERT_EQ(refs.size(), 1u);
    EXPECT_NEAR(refs[0].spectrum[2], 3000.0, 1e-9);
    // Picked DN spectra are on the cube's own scale already.
    SpectralLibrary picked;
    grass.spectra[0].valueUnit = "DN";
    picked.addClass(grass);
    EXPECT_NEAR(referencesForCube(picked, cube)[0].spectrum[2], 0.3, 1e-12);
}

}  // namespace
}  // namespace spectramap

namespace spectramap {
namespace {

TEST(PixelPick, AWindowAveragesThePixelsWithDataClippedToTheCube) {
    Cube cube(4, 5, 2, SampleType::Float32);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x) {
            cube.setSample(x, y, 0, 10 * y + x);
            cube.setSample(x, y, 1, 1.0);
        }
    EXPECT_EQ(pickSpectrum(cube, 2, 1).values, (std::vector<double>{12.0, 1.0}));
    const PixelPick three = pickSpectrum(cube, 2, 1, 3);
    EXPECT_EQ(three.pixelsUsed, 9);
    EXPECT_DOUBLE_EQ(three.values[0], 12.0);
    // At a corner the window is clipped; a pixel without data is left out.
    cube.setSample(1, 0, 0, std::numeric_limits<double>::quiet_NaN());
    const PixelPick corner = pickSpectrum(cube, 0, 0, 3);
    EXPECT_EQ(corner.pixelsUsed, 3);  // (0,0), (0,1), (1,1)
    EXPECT_DOUBLE_EQ(corner.values[0], (0.0 + 10.0 + 11.0) / 3);
    EXPECT_TRUE(contains(errorOf([&] { pickSpectrum(cube, 0, 0, 2); }), "odd number of pixels"));
    EXPECT_TRUE(contains(errorOf([&] { pickSpectrum(cube, 5, 0, 1); }), "outside the 5 x 4 cube"));
    EXPECT_TRUE(contains(errorOf([&] { pickSpectrum(cube, 1, 0, 1); }), "holds data"));
}

}  // namespace
}  // namespace spectramap
