// Raw counts to reflectance: a white reference, the empirical line (least squares over panels), the dark
// level, exposure scaling, and the refusals (white below dark, panels outside the frame, saturation).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "calibrate/empiricalline.h"
#include "calibrate/radiometriccalibration.h"
#include "errors.h"
#include "util/error.h"

namespace spectramap {
namespace {

using test::contains;
using test::errorOf;

constexpr int kBands = 12;

// The sensor: DN = reflectance * response_b * exposure + dark_b (+ noise), as uint16 counts.
struct Sensor {
    std::vector<double> response, dark;
    Sensor() {
        for (int b = 0; b < kBands; ++b) {
            response.push_back(3000.0 + 250.0 * b);  // counts per unit reflectance at 1 ms
            dark.push_back(90.0 + 3.0 * b);
        }
    }
    double dn(int b, double reflectance, double exposureMs) const {
        return reflectance * response[b] * exposureMs + dark[b];
    }
};

// A uint16 frame of one reflectance everywhere, with two panels painted in, at an exposure.
Cube frame(const Sensor& s, double exposureMs, double ground,
           std::vector<std::pair<PixelRect, double>> panels, double noiseDn = 0, unsigned seed = 1) {
    Cube cube(40, 60, kBands, SampleType::UInt16);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noiseDn > 0 ? noiseDn : 1.0);
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) {
            double rho = ground;
            for (const auto& [r, reflectance] : panels)
                if (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height) rho = reflectance;
            for (int b = 0; b < kBands; ++b) {
                const double v = s.dn(b, rho, exposureMs) + (noiseDn > 0 ? noise(rng) : 0.0);
                cube.samples<std::uint16_t>()[(static_cast<std::size_t>(y) * cube.width() + x) * kBands + b] =
                    static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L));
            }
        }
    return cube;
}

Cube darkCube(const Sensor& s) {
    Cube cube(8, 8, kBands, SampleType::UInt16);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            for (int b = 0; b < kBands; ++b)
                cube.samples<std::uint16_t>()[(static_cast<std::size_t>(y) * 8 + x) * kBands + b] =
                    static_cast<std::uint16_t>(std::lround(s.dark[b]));
    return cube;
}

TEST(Calibration, AWhitePanelInTheFrameGivesTheGroundsReflectance) {
    const Sensor sensor;
    const PixelRect white{5, 5, 10, 8};
    const Cube raw = frame(sensor, 2.0, 0.3, {{white, 0.95}});
    const std::vector<double> dark = darkReference(darkCube(sensor));
    const PanelMean panel = panelMean(raw, white);
    EXPECT_EQ(panel.pixels, 80);
    EXPECT_EQ(panel.saturatedPixels, 0);
    const RadiometricCalibration c =
        whiteReferenceCalibration(dark, panel.meanDn, std::vector<double>(kBands, 0.95), 2.0);
    const Cube reflectance = c.apply(raw, 2.0);
    EXPECT_EQ(reflectance.sampleType(), SampleType::Float32);
    for (int b = 0; b < kBands; ++b) {
        EXPECT_NEAR(reflectance.sample(40, 30, b), 0.3, 0.002) << b;  // ground
        EXPECT_NEAR(reflectance.sample(8, 8, b), 0.95, 0.002) << b;   // the panel itself
    }
    // The same reference serves a frame at twice the exposure (a darker moment of the flight).
    const Cube longer = frame(sensor, 4.0, 0.3, {});
    EXPECT_NEAR(c.apply(longer, 4.0).sample(10, 10, 3), 0.3, 0.002);
    EXPECT_TRUE(contains(errorOf([&] { c.apply(longer); }), "no integration time"));
}

TEST(Calibration, TheEmpiricalLineRecoversGainAndOffsetAndReportsResiduals) {
    const Sensor sensor;
    const PixelRect dark5{2, 2, 8, 8}, grey50{20, 2, 8, 8}, white95{40, 2, 8, 8};
    const Cube raw = frame(sensor, 1.0, 0.2, {{dark5, 0.05}, {grey50, 0.5}, {white95, 0.95}}, 4.0);
    std::vector<PanelObservation> panels;
    for (const auto& [rect, rho] : {std::pair{dark5, 0.05}, std::pair{grey50, 0.5}, std::pair{white95, 0.95}})
        panels.push_back(
            {"panel " + std::to_string(rho), panelMean(raw, rect).meanDn, std::vector<double>(kBands, rho)});
    // Without a dark reference the offset takes the dark level.
    const EmpiricalLineFit fit = empiricalLine(panels);
    for (int b = 0; b < kBands; ++b) {
        EXPECT_NEAR(fit.calibration.gain[b], 1.0 / sensor.response[b], 0.002 / sensor.response[b]) << b;
        EXPECT_NEAR(fit.calibration.offset[b], -sensor.dark[b] / sensor.response[b], 0.003) << b;
        EXPECT_GT(fit.rmsResidual[b], 0.0) << "three noisy panels do not lie exactly on a line";
        EXPECT_LT(fit.maxResidual[b], 0.005) << b;
    }
    EXPECT_NEAR(fit.calibration.apply(raw).sample(50, 30, 6), 0.2, 0.005);

    // Two panels: the line is exact.
    panels.pop_back();
    const EmpiricalLineFit two = empiricalLine(panels, darkReference(darkCube(sensor)));
    for (int b = 0; b < kBands; ++b) EXPECT_NEAR(two.rmsResidual[b], 0.0, 1e-12);
}

TEST(Calibration, RefusesWhatCannotCalibrate) {
    const Sensor sensor;
    const std::vector<double> dark = sensor.dark;
    std::vector<double> white(kBands, 5000.0);
    white[3] = dark[3];       // at the dark level
    white[7] = dark[7] - 10;  // below it
    EXPECT_TRUE(
        contains(errorOf([&] { whiteReferenceCalibration(dark, white, std::vector<double>(kBands, 0.9)); }),
                 "at or below the dark level in bands 3, 7"));
    EXPECT_TRUE(contains(errorOf([&] {
                             whiteReferenceCalibration(dark, std::vector<double>(kBands, 5000.0),
                                                       std::vector<double>(kBands - 1, 0.9));
                         }),
                         "the panel reflectance 11"));

    const Cube raw = frame(sensor, 1.0, 0.2, {});
    EXPECT_TRUE(contains(errorOf([&] {
                             panelMean(raw, PixelRect{55, 10, 10, 10});
                         }),
                         "is not inside the 60 x 40 px frame"));
    EXPECT_TRUE(contains(errorOf([&] { panelMean(raw, PixelRect{5, 5, 0, 3}); }), "empty"));

    // Panels of one reflectance: no line.
    PanelObservation a{"a", panelMean(raw, PixelRect{0, 0, 4, 4}).meanDn, std::vector<double>(kBands, 0.2)};
    PanelObservation b{"b", panelMean(raw, PixelRect{10, 10, 4, 4}).meanDn, std::vector<double>(kBands, 0.5)};
    EXPECT_TRUE(contains(errorOf([&] { empiricalLine({a, b}); }), "do not differ in bands 0, 1, 2"));
    EXPECT_TRUE(contains(errorOf([&] { empiricalLine({a}); }), "at least two panels"));

    RadiometricCalibration wrong = whiteReferenceCalibration(dark, std::vector<double>(kBands, 5000.0),
                                                             std::vector<double>(kBands, 0.9));
    Cube fewer(4, 4, kBands - 2, SampleType::UInt16);
    EXPECT_TRUE(contains(errorOf([&] { wrong.apply(fewer); }), "the cube has 10 bands, the calibration 12"));
}

TEST(Calibration, SaturatedPanelPixelsAreLeftOutAndCounted) {
    const Sensor sensor;
    const PixelRect panel{10, 10, 10, 10};
    // Exposure so long that the white panel clips in the upper bands of a third of its pixels.
    Cube raw = frame(sensor, 1.0, 0.2, {{panel, 0.9}});
    for (int y = 10; y < 20; ++y)
        for (int x = 10; x < 13; ++x)
            raw.samples<std::uint16_t>()[(static_cast<std::size_t>(y) * raw.width() + x) * kBands + kBands -
                                         1] = 65535;
    const PanelMean mean = panelMean(raw, panel);
    EXPECT_EQ(mean.saturatedPixels, 30);
    EXPECT_EQ(mean.pixels, 70);
    EXPECT_NEAR(mean.meanDn[kBands - 1], sensor.dn(kBands - 1, 0.9, 1.0), 1.0)
        << "the mean of the clean pixels";
    for (int y = 10; y < 20; ++y)
        for (int x = 10; x < 20; ++x)
            raw.samples<std::uint16_t>()[(static_cast<std::size_t>(y) * raw.width() + x) * kBands] = 65535;
    EXPECT_TRUE(contains(errorOf([&] { panelMean(raw, panel); }), "100 saturated of 100"));
}

}  // namespace
}  // namespace spectramap
