// The raw demo flight (`demo-data --raw`): the camera's DN model (dark level, exposure, the cloud), the
// reference panels and the files a field team brings home (flight v2 with exposures, panels.json, dark cube,
// reflectance library).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <string>
#include <utility>

#include "calibrate/panelsfile.h"
#include "calibrate/radiometriccalibration.h"
#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "demo/demoflight.h"
#include "demo/demopanels.h"
#include "demo/rawcamera.h"
#include "source/flight.h"
#include "spectral/libraryjson.h"
#include "testdata.h"
#include "util/error.h"

namespace fs = std::filesystem;
using namespace spectramap;

namespace {

DemoFlightOptions rawOptions() {
    DemoFlightOptions options;
    options.raw = true;
    options.widthPx = options.heightPx = 96;
    options.bands = 60;
    options.frames = 6;
    return options;
}

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Per band, the counts above dark per unit of true reflectance over the frame: the light times the sensor
// the pixels saw.
std::vector<double> lightPerBand(const Cube& raw, const Cube& reflectance, const std::vector<double>& dark) {
    std::vector<double> signal(raw.bands(), 0.0), rhoSum(raw.bands(), 0.0);
    const std::uint8_t* dn = raw.samples<std::uint8_t>();
    const float* rho = reflectance.samples<float>();
    for (std::size_t i = 0; i < raw.sampleCount(); ++i) {
        const int b = static_cast<int>(i % raw.bands());
        signal[b] += dn[i] - dark[b];
        rhoSum[b] += rho[i];
    }
    for (int b = 0; b < raw.bands(); ++b) signal[b] /= rhoSum[b];
    return signal;
}

double meanOf(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
}

}  // namespace

TEST(RawCamera, SiliconResponseIsWeakInTheUvBlueAndPastNineHundredNm) {
    double peak = 0, peakNm = 0;
    for (double nm = 350; nm <= 1000; nm += 1)
        if (demo_raw::sensorResponse(nm) > peak) peak = demo_raw::sensorResponse(nm), peakNm = nm;
    EXPECT_NEAR(peak, 1.0, 1e-6);
    EXPECT_GT(peakNm, 500);
    EXPECT_LT(peakNm, 850);
    for (double nm : {350.0, 380.0, 400.0, 420.0, 905.0, 950.0, 1000.0}) {
        EXPECT_LT(demo_raw::sensorResponse(nm), peak / 5) << nm;
        EXPECT_GT(demo_raw::sensorResponse(nm), peak / 16) << nm;
    }
    const std::vector<double> dark = demo_raw::darkLevelDn(demoBandCentresNm(164));
    EXPECT_GE(*std::min_element(dark.begin(), dark.end()), 8.0);
    EXPECT_LE(*std::max_element(dark.begin(), dark.end()), 16.0);
    EXPECT_GT(*std::max_element(dark.begin(), dark.end()) - *std::min_element(dark.begin(), dark.end()), 3.0);
}

TEST(RawCamera, CloudPassesOverTheMiddleThirdAndTheAutoExposureLengthens) {
    const auto plan = planDemoFlight(rawOptions());
    ASSERT_EQ(plan.size(), 6u);
    double longestClearMs = 0;
    for (const DemoFramePlan& f : plan) {
        const bool cloudy = f.id == 2 || f.id == 3;
        if (cloudy) {
            EXPECT_GE(f.cloudTransmittance, 0.45) << f.id;
            EXPECT_LE(f.cloudTransmittance, 0.6) << f.id;
            EXPECT_DOUBLE_EQ(f.integrationMs, demo_raw::kLongestIntegrationMs) << f.id;
        } else {
            EXPECT_EQ(f.cloudTransmittance, 1.0) << f.id;
            // Clear frames: the exposure follows the frame's light (0.96-1.04), in 0.1 ms steps.
            EXPECT_NEAR(f.integrationMs, demo_raw::kReferenceIntegrationMs / f.illumination, 0.051) << f.id;
            longestClearMs = std::max(longestClearMs, f.integrationMs);
        }
    }
    EXPECT_GT(plan[2].integrationMs, longestClearMs);
    // Two frames: the second is under the cloud; one frame: none.
    DemoFlightOptions two = rawOptions();
    two.frames = 2;
    EXPECT_EQ(planDemoFlight(two)[0].cloudTransmittance, 1.0);
    EXPECT_LT(planDemoFlight(two)[1].cloudTransmittance, 1.0);
}

TEST(RawDemoFrame, RejectsFramesTooSmallForThePanels) {
    DemoFlightOptions options = rawOptions();
    options.widthPx = 24;
    EXPECT_THROW(validateDemoFlightOptions(options), Error);
    options.raw = false;
    EXPECT_NO_THROW(validateDemoFlightOptions(options));
}

TEST(RawDemoFrame, DarkCubeShowsTheDarkLevelTheFramesSitOn) {
    const DemoFlightOptions options = rawOptions();
    const std::vector<double> dark = demo_raw::darkLevelDn(demoBandCentresNm(options.bands));
    const Cube darkCube = renderDemoDarkFrame(options);
    EXPECT_EQ(darkCube.width(), options.widthPx);
    EXPECT_EQ(darkCube.bands(), options.bands);
    const std::vector<double> measured = darkReference(darkCube);
    for (int b = 0; b < options.bands; ++b) EXPECT_NEAR(measured[b], dark[b], 0.15) << b;
    // In a frame, the darkest pixel of a band (water in the NIR, where the sensor is weak) is near the dark
    // level, never well below it.
    const auto plan = planDemoFlight(options);
    const Cube frame = renderDemoFrame(options, plan[0]);
    const int nir = options.bands - 1;
    int darkest = 255;
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            darkest = std::min<int>(darkest, frame.spectrum<std::uint8_t>(x, y)[nir]);
    EXPECT_GE(darkest, dark[nir] - 6);
    EXPECT_LE(darkest, dark[nir] + 3);
}

TEST(RawDemoFrame, CountsScaleWithTheIntegrationTime) {
    const DemoFlightOptions options = rawOptions();
    DemoFramePlan frame = planDemoFlight(options)[0];
    const std::vector<double> dark = demo_raw::darkLevelDn(demoBandCentresNm(options.bands));
    Cube rho;
    const Cube full = renderDemoFrame(options, frame, nullptr, 0, &rho);
    const double fullMs = frame.integrationMs;
    frame.integrationMs = fullMs / 2;
    Cube rhoHalf;
    const Cube half = renderDemoFrame(options, frame, nullptr, 0, &rhoHalf);
    // The ground does not change with the exposure; the signal above dark halves.
    ASSERT_EQ(rho.sampleCount(), rhoHalf.sampleCount());
    EXPECT_TRUE(
        std::equal(rho.samples<float>(), rho.samples<float>() + rho.sampleCount(), rhoHalf.samples<float>()));
    const std::vector<double> a = lightPerBand(full, rho, dark), b = lightPerBand(half, rho, dark);
    EXPECT_NEAR(meanOf(b) / meanOf(a), 0.5, 0.01);
    // Per pixel and band the counts follow DN = rho * scale + dark (+ noise, the frame's vignetting and
    // gradient within a few percent).
    const std::vector<float> scale = demo_raw::rawBandScale(
        demoBandCentresNm(options.bands), {frame.illumination, frame.cloudTransmittance, fullMs});
    const std::uint8_t* dn = full.samples<std::uint8_t>();
    const float* r = rho.samples<float>();
    int checked = 0, within = 0;
    for (std::size_t i = 0; i < full.sampleCount(); ++i) {
        const int band = static_cast<int>(i % full.bands());
        const double expected = r[i] * scale[band] + dark[band];
        if (expected < 60 || expected > 250) continue;
        ++checked;
        within += std::abs(dn[i] - expected) < 0.06 * (expected - dark[band]) + 4.5;
    }
    ASSERT_GT(checked, 10000);
    EXPECT_GT(within, 0.99 * checked);
}

TEST(RawDemoFrame, CloudFramesAreDarkerAndBluerForTheirExposure) {
    const DemoFlightOptions options = rawOptions();
    const auto plan = planDemoFlight(options);
    const auto centres = demoBandCentresNm(options.bands);
    const std::vector<double> dark = demo_raw::darkLevelDn(centres);
    std::vector<std::vector<double>> light;  // per frame, per band, per ms of exposure
    std::vector<double> counts;              // per frame: counts per unit reflectance, at its exposure
    for (const DemoFramePlan& f : plan) {
        Cube rho;
        const Cube raw = renderDemoFrame(options, f, nullptr, 0, &rho);
        std::vector<double> l = lightPerBand(raw, rho, dark);
        counts.push_back(meanOf(l));
        for (double& v : l) v /= f.integrationMs;
        light.push_back(l);
    }
    const int blue = 15, red = 45;  // ~515 and ~845 nm of 60 bands
    for (int clear : {0, 1, 4, 5})
        for (int cloudy : {2, 3}) {
            // Less light per ms under the cloud (0.45-0.6 of it), and fewer counts even with the longer
            // exposure.
            EXPECT_LT(meanOf(light[cloudy]) / meanOf(light[clear]), 0.65) << cloudy << " vs " << clear;
            EXPECT_GT(meanOf(light[cloudy]) / meanOf(light[clear]), 0.4) << cloudy << " vs " << clear;
            EXPECT_LT(counts[cloudy], 0.9 * counts[clear]) << cloudy << " vs " << clear;
            // Bluer: the blue band keeps more of its light than the NIR one.
            EXPECT_GT(light[cloudy][blue] / light[clear][blue], 1.1 * light[cloudy][red] / light[clear][red]);
        }
    EXPECT_LT(std::abs(meanOf(light[0]) / meanOf(light[1]) - 1), 0.08);  // clear frames: the same light
}

TEST(RawDemoFrame, EveryFrameSeesAPanelSetUnsaturatedAndNoClass) {
    const DemoFlightOptions options = rawOptions();
    const auto plan = planDemoFlight(options);
    const std::vector<DemoPanel> panels = demoPanels(options, plan);
    ASSERT_GE(panels.size(), 2u);
    const std::vector<DemoPanelView> views = demoPanelViews(options, plan, panels);
    ASSERT_FALSE(views.empty());
    EXPECT_EQ(views.front().frameId, plan[0].id);  // the reference set: on the first frame
    const std::vector<double> dark = demo_raw::darkLevelDn(demoBandCentresNm(options.bands));
    for (const DemoFramePlan& f : plan) {
        SCOPED_TRACE("frame " + std::to_string(f.id));
        std::vector<std::uint8_t> labels;
        Cube rho;
        const Cube frame = renderDemoFrame(options, f, &labels, 0, &rho);
        int white = 0, grey = 0;
        for (const DemoPanelView& v : views) {
            if (v.frameId != f.id) continue;
            const DemoPanel& p = panels[v.panel];
            SCOPED_TRACE(p.name());
            (p.table == kDemoWhitePanel ? white : grey) += 1;
            ASSERT_GE(v.rectPx.width, 3);
            ASSERT_GE(v.rectPx.height, 3);
            const PanelMean mean = panelMean(frame, v.rectPx);
            EXPECT_EQ(mean.saturatedPixels, 0);
            EXPECT_EQ(mean.pixels, v.rectPx.width * v.rectPx.height);
            for (int y = v.rectPx.y; y < v.rectPx.y + v.rectPx.height; ++y)
                for (int x = v.rectPx.x; x < v.rectPx.x + v.rectPx.width; ++x) {
                    EXPECT_EQ(labels[static_cast<std::size_t>(y) * frame.width() + x], 0);
                    EXPECT_NEAR(rho.spectrum<float>(x, y)[20], p.table == kDemoWhitePanel ? 0.95 : 0.30,
                                0.015);
                }
            const int peakBand = 35;
            EXPECT_GT(mean.meanDn[peakBand] - dark[peakBand], p.table == kDemoWhitePanel ? 100 : 30);
            // The white panel is the brightest thing and still under 255 in every band and pixel.
            EXPECT_LT(*std::max_element(mean.meanDn.begin(), mean.meanDn.end()), 240);
        }
        EXPECT_GE(white, 1);
        EXPECT_EQ(white, grey);
    }
}

TEST(RawDemoFrame, RenderIsIndependentOfThreadCount) {
    DemoFlightOptions options = rawOptions();
    options.textured = true;
    const DemoFramePlan frame = planDemoFlight(options)[2];  // under the cloud
    Cube rhoOne, rhoMany;
    const Cube one = renderDemoFrame(options, frame, nullptr, 1, &rhoOne);
    const Cube many = renderDemoFrame(options, frame, nullptr, 5, &rhoMany);
    EXPECT_TRUE(std::equal(one.samples<std::uint8_t>(), one.samples<std::uint8_t>() + one.sampleCount(),
                           many.samples<std::uint8_t>()));
    EXPECT_TRUE(std::equal(rhoOne.samples<float>(), rhoOne.samples<float>() + rhoOne.sampleCount(),
                           rhoMany.samples<float>()));
}

TEST(RawDemoFrame, PanelsFitFramesOfAnyShape) {
    DemoFlightOptions options = rawOptions();
    for (const auto& [width, height] : {std::pair{32, 32}, std::pair{4000, 32}, std::pair{32, 400}}) {
        options.widthPx = width, options.heightPx = height;
        const auto plan = planDemoFlight(options);
        const auto views = demoPanelViews(options, plan, demoPanels(options, plan));
        ASSERT_GE(views.size(), 2u) << width << "x" << height;
        EXPECT_EQ(views[0].frameId, 0) << width << "x" << height;
        EXPECT_EQ(views[1].frameId, 0) << width << "x" << height;
        for (const DemoPanelView& v : views) {
            EXPECT_GE(v.rectPx.x, 0) << width << "x" << height;
            EXPECT_GE(v.rectPx.y, 0) << width << "x" << height;
            EXPECT_GE(v.rectPx.width, 3) << width << "x" << height;
            EXPECT_GE(v.rectPx.height, 3) << width << "x" << height;
            EXPECT_LE(v.rectPx.x + v.rectPx.width, width) << width << "x" << height;
            EXPECT_LE(v.rectPx.y + v.rectPx.height, height) << width << "x" << height;
        }
    }
}

// A small raw flight (3 frames, true reflectance written), generated once for the tests that read it.
class RawDemoFlightFiles : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        DemoFlightOptions options = rawOptions();
        options.frames = 3;
        options.writeReflectance = true;
        folder_ = std::make_unique<test::TempDir>();
        flight_ = std::make_unique<DemoFlightResult>(generateDemoFlight(options, folder_->path()));
    }
    static void TearDownTestSuite() {
        flight_.reset();
        folder_.reset();
    }
    static const fs::path& dir() { return folder_->path(); }
    static const DemoFlightResult& result() { return *flight_; }

  private:
    static inline std::unique_ptr<test::TempDir> folder_;
    static inline std::unique_ptr<DemoFlightResult> flight_;
};

TEST_F(RawDemoFlightFiles, FlightIsRawWithAnExposureOnEveryFrameAndNoCalibration) {
    const Flight flight = loadFlight(dir());
    EXPECT_EQ(flightSchemaVersionNeeded(flight), 2);
    EXPECT_EQ(flight.radiometry.cubeValues, CubeValues::RawCounts);
    EXPECT_FALSE(flight.radiometry.calibration.has_value());
    ASSERT_EQ(flight.frames.size(), 3u);
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        ASSERT_TRUE(flight.frames[i].integrationMs.has_value()) << i;
        EXPECT_DOUBLE_EQ(*flight.frames[i].integrationMs, result().frames[i].integrationMs);
    }
    EXPECT_GT(*flight.frames[1].integrationMs, *flight.frames[0].integrationMs);  // frame 1 of 3: the cloud
    EXPECT_EQ(result().saturatedSamples, 0u);
}

TEST_F(RawDemoFlightFiles, PanelsFileListsEveryFramesPanelsTheFirstFramesFirst) {
    const PanelsFile panels = loadPanelsFile(result().panelsFile);
    ASSERT_GE(panels.panels.size(), 2u);
    const Flight& flight = result().flight;
    EXPECT_EQ(panels.panels[0].frameId, flight.frames[0].id);
    EXPECT_EQ(panels.panels[1].frameId, flight.frames[0].id);
    std::set<int> framesWithPanels;
    for (const PanelSpec& p : panels.panels) {
        SCOPED_TRACE(p.name);
        framesWithPanels.insert(p.frameId);
        const Cube frame = readCube(flight.cubePath(flight.frames.at(p.frameId)));
        const auto& meta = frame.metadata();
        EXPECT_EQ(panelMean(frame, p.rect).saturatedPixels, 0);
        const std::vector<double> r =
            panelReflectanceOnBands(p, panels, meta.wavelengthsNm, meta.fwhmNm, frame.bands());
        ASSERT_EQ(static_cast<int>(r.size()), frame.bands());
        const bool white = p.name.starts_with("white");
        EXPECT_EQ(p.reflectance.has_value(), white);
        if (!white) EXPECT_EQ(p.reflectanceFile, fs::path(kDemoGreyPanelFile));
        for (int b = 0; b < frame.bands(); ++b) EXPECT_NEAR(r[b], white ? 0.95 : 0.30, 0.03) << "band " << b;
    }
    EXPECT_EQ(framesWithPanels.size(), flight.frames.size());  // every frame can measure its light
}

TEST_F(RawDemoFlightFiles, DarkCubeMatchesTheFrames) {
    const Cube dark = readCube(result().darkFile);
    EXPECT_EQ(dark.width(), 96);
    EXPECT_EQ(dark.height(), 96);
    EXPECT_EQ(dark.bands(), 60);
    const std::vector<double> level = darkReference(dark);
    EXPECT_GT(*std::min_element(level.begin(), level.end()), 7.5);
    EXPECT_LT(*std::max_element(level.begin(), level.end()), 16.5);
}

TEST_F(RawDemoFlightFiles, LibraryIsFinelySampledReflectanceNotFrames) {
    const SpectralLibrary library = loadLibraryJson(result().libraryFile);
    // The materials the frames show, as a field team would bring the records of what is there.
    DemoFlightOptions options = rawOptions();
    options.frames = 3;
    std::set<int> seen;
    for (const DemoFramePlan& f : result().frames) {
        std::vector<std::uint8_t> labels;
        renderDemoFrame(options, f, &labels);
        seen.insert(labels.begin(), labels.end());
    }
    seen.erase(0);
    std::set<int> ids;
    for (const SpectralClass& cls : library.classes()) ids.insert(cls.id);
    EXPECT_EQ(ids, seen);
    for (const SpectralClass& cls : library.classes()) {
        ASSERT_EQ(cls.spectra.size(), 1u);
        const ReferenceSpectrum& s = cls.spectra[0];
        EXPECT_EQ(s.valueUnit, "reflectance");
        EXPECT_EQ(s.wavelengthsNm.size(), 721u);  // 330-1050 nm every nm
        EXPECT_NE(s.provenance.kind, Provenance::Kind::PickedPixel);
        for (double v : s.values) {
            EXPECT_GT(v, 0.0);
            EXPECT_LT(v, 1.0);
        }
    }
}

TEST_F(RawDemoFlightFiles, TruthLeavesThePanelsUnlabelled) {
    const LabelRaster truth = readLabelRaster(result().truthFile);
    DemoFlightOptions options = rawOptions();
    options.frames = 3;
    const std::vector<DemoPanel> panels = demoPanels(options, result().frames);
    ASSERT_GE(panels.size(), 2u);
    for (const DemoPanel& p : panels) {
        const double cx = (p.westM + p.eastM) / 2, cy = (p.southM + p.northM) / 2;
        const auto& gt = truth.geo.geoTransform;
        const int col = static_cast<int>((DemoScene::origin().eastingM + cx - gt[0]) / gt[1]);
        const int row = static_cast<int>((DemoScene::origin().northingM + cy - gt[3]) / gt[5]);
        EXPECT_EQ(truth.at(col, row), 0) << p.name();
        // Just outside the panel: ground.
        const int outside =
            static_cast<int>((DemoScene::origin().northingM + p.southM - 0.5 - gt[3]) / gt[5]);
        EXPECT_GT(truth.at(col, outside), 0) << p.name();
    }
}

TEST_F(RawDemoFlightFiles, ReflectanceCubesHoldTheTruth) {
    ASSERT_EQ(result().reflectanceFiles.size(), 3u);
    const Cube rho = readCube(result().reflectanceFiles[0]);
    EXPECT_EQ(rho.sampleType(), SampleType::Float32);
    DemoFlightOptions options = rawOptions();
    options.frames = 3;
    Cube expected;
    renderDemoFrame(options, result().frames[0], nullptr, 0, &expected);
    ASSERT_EQ(rho.sampleCount(), expected.sampleCount());
    EXPECT_TRUE(std::equal(rho.samples<float>(), rho.samples<float>() + rho.sampleCount(),
                           expected.samples<float>()));
}

TEST(RawDemoFlight, SameOptionsGiveIdenticalFiles) {
    DemoFlightOptions options = rawOptions();
    options.widthPx = options.heightPx = 48;
    options.bands = 30;
    options.frames = 2;
    options.textured = true;
    test::TempDir a, b;
    generateDemoFlight(options, a.path());
    generateDemoFlight(options, b.path());
    for (const char* name : {"flight.json", "truth.tif", "library.json", "panels.json", "grey_panel.csv",
                             "dark.img", "dark.hdr", "frames/frame_000.img", "frames/frame_001.img"}) {
        const std::string bytes = readBytes(a.path() / name);
        EXPECT_FALSE(bytes.empty()) << name;
        EXPECT_EQ(bytes, readBytes(b.path() / name)) << name;
    }
}

TEST(RawDemoFlight, PlainDemoKeepsItsVersionOneFlight) {
    DemoFlightOptions options;
    options.widthPx = options.heightPx = 40;
    options.bands = 20;
    options.frames = 2;
    test::TempDir dir;
    const DemoFlightResult result = generateDemoFlight(options, dir.path());
    EXPECT_EQ(flightSchemaVersionNeeded(result.flight), 1);
    EXPECT_TRUE(result.flight.radiometry.empty());
    EXPECT_FALSE(fs::exists(dir.path() / "panels.json"));
    EXPECT_FALSE(fs::exists(dir.path() / "dark.img"));
    EXPECT_EQ(result.library.classes().front().spectra.front().valueUnit, "DN");
}
