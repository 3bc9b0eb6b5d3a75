// Acceptance of issue 19 on the raw demo flight (`demo-data --raw`): the calibration built from its panels
// and dark cube (buildCalibration, what `spectramap-cli calibrate --panels` does) recovers the true
// reflectance, and the reflectance library classifies the calibrated frames; without calibration it does not.
// The figures are printed ("[figures] ...") for the README and the issue.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibrate/panelsfile.h"
#include "classify/libraryreferences.h"
#include "cube/cubereader.h"
#include "demo/demoflight.h"
#include "demo/materialmodels.h"
#include "similarity/classifierfactory.h"
#include "source/flight.h"
#include "source/flightcalibration.h"
#include "spectral/pixelpick.h"
#include "spectral/libraryjson.h"
#include "testdata.h"

namespace fs = std::filesystem;
using namespace spectramap;

namespace {

struct Percentiles {
    double median = 0, p95 = 0;
};

Percentiles percentiles(std::vector<float> values) {
    Percentiles p;
    if (values.empty()) return p;
    auto at = [&](double q) {
        const auto k = static_cast<std::size_t>(q * (values.size() - 1));
        std::nth_element(values.begin(), values.begin() + k, values.end());
        return static_cast<double>(values[k]);
    };
    p.median = at(0.5);
    p.p95 = at(0.95);
    return p;
}

// Pixels with a truth label (panels are 0: not counted) and how many of them got it.
struct Tally {
    std::size_t labelled = 0, correct = 0;
    double overall() const { return labelled ? static_cast<double>(correct) / labelled : 0.0; }
    void add(const Tally& t) { labelled += t.labelled, correct += t.correct; }
};

Tally tally(const LabelImage& predicted, const std::vector<std::uint8_t>& truth) {
    Tally t;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (truth[i] == 0) continue;
        ++t.labelled;
        t.correct += predicted.labels[i] == truth[i];
    }
    return t;
}

// The default raw flight (6 frames of 200 x 200 x 164, the cloud over frames 2 and 3) and its calibration.
class RawDemoCalibration : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new test::TempDir();
        options_.raw = true;
        generateDemoFlight(options_, dir_->path());
        flight_ = new Flight(loadFlight(dir_->path()));
        CalibrationInputs inputs;
        inputs.darkCube = dir_->path() / "dark.img";
        inputs.panels = loadPanelsFile(dir_->path() / kPanelsFileName);
        build_ = new CalibrationBuild(buildCalibration(*flight_, inputs));
        library_ = new SpectralLibrary(loadLibraryJson(flight_->resolve(flight_->library)));
    }
    static void TearDownTestSuite() {
        delete library_;
        delete build_;
        delete flight_;
        delete dir_;
    }
    static DemoFlightOptions options_;
    static test::TempDir* dir_;
    static Flight* flight_;
    static CalibrationBuild* build_;
    static SpectralLibrary* library_;
};
DemoFlightOptions RawDemoCalibration::options_;
test::TempDir* RawDemoCalibration::dir_ = nullptr;
Flight* RawDemoCalibration::flight_ = nullptr;
CalibrationBuild* RawDemoCalibration::build_ = nullptr;
SpectralLibrary* RawDemoCalibration::library_ = nullptr;

}  // namespace

TEST_F(RawDemoCalibration, PanelsGiveAnEmpiricalLineWithSmallResiduals) {
    const StoredCalibration& c = build_->calibration;
    EXPECT_EQ(c.method, CalibrationMethod::EmpiricalLine);
    // The first frame's white and grey panels fit the line; the others (every frame shows a set) measure
    // the light of their frames.
    int references = 0;
    for (const PanelReport& p : build_->panels) {
        EXPECT_EQ(p.saturatedPixels, 0) << p.name;
        if (p.reference) {
            ++references;
            EXPECT_EQ(p.frameId, flight_->frames[0].id) << p.name;
        }
    }
    EXPECT_EQ(references, 2);
    const std::vector<DemoFramePlan> plan = planDemoFlight(options_);
    const auto& light = c.calibration.illumination;
    ASSERT_EQ(light.size(), plan.size());
    for (std::size_t i = 0; i < light.size(); ++i) {
        EXPECT_EQ(light[i].frameId, plan[i].id);
        double mean = 0;
        for (const double v : light[i].relative) mean += v / light[i].relative.size();
        std::printf("[figures] light of frame %d relative to frame 0's: %.3f (cloud transmittance %.3f)\n",
                    light[i].frameId, mean, plan[i].cloudTransmittance);
        if (plan[i].cloudTransmittance < 1)
            EXPECT_NEAR(mean, plan[i].cloudTransmittance, 0.1) << light[i].frameId;
        else
            EXPECT_NEAR(mean, 1.0, 0.15) << light[i].frameId;
    }
    ASSERT_TRUE(c.calibration.referenceIntegrationMs.has_value());
    EXPECT_DOUBLE_EQ(*c.calibration.referenceIntegrationMs, *flight_->frames[0].integrationMs);
    // Two panels: the line goes through both, so the residuals are zero (reported, not hidden).
    ASSERT_EQ(c.rmsResidual.size(), static_cast<std::size_t>(options_.bands));
    const double worst = *std::max_element(c.rmsResidual.begin(), c.rmsResidual.end());
    std::printf("[figures] empirical line over the white and grey panels: worst per-band rms residual %.2g\n",
                worst);
    EXPECT_LT(worst, 1e-6);
}

TEST_F(RawDemoCalibration, RecoversTheReflectanceOnFramesWithAndWithoutTheCloud) {
    const RadiometricCalibration& calibration = build_->calibration.calibration;
    const std::vector<DemoFramePlan> plan = planDemoFlight(options_);
    std::vector<float> clearErrors, cloudErrors, rawErrors;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        const FlightFrame& frame = flight_->frames[i];
        const Cube raw = readCube(flight_->cubePath(frame));
        Cube truth;
        renderDemoFrame(options_, plan[i], nullptr, 0, &truth);
        const Cube recovered = calibration.apply(raw, frame.integrationMs, frame.timeUtcMs);
        std::vector<float> errors(recovered.sampleCount());
        const float* r = recovered.samples<float>();
        const float* t = truth.samples<float>();
        for (std::size_t k = 0; k < errors.size(); ++k) errors[k] = std::abs(r[k] - t[k]);
        const Percentiles p = percentiles(errors);
        std::printf(
            "[figures] frame %d (%s, %.1f ms): |recovered - true reflectance| median %.4f, p95 %.4f\n",
            frame.id, plan[i].cloudTransmittance < 1 ? "cloud" : "clear", *frame.integrationMs, p.median,
            p.p95);
        auto& pool = plan[i].cloudTransmittance < 1 ? cloudErrors : clearErrors;
        pool.insert(pool.end(), errors.begin(), errors.end());
    }
    const Percentiles clear = percentiles(clearErrors), cloud = percentiles(cloudErrors);
    std::printf("[figures] clear frames: median %.4f, p95 %.4f; cloud frames: median %.4f, p95 %.4f\n",
                clear.median, clear.p95, cloud.median, cloud.p95);
    EXPECT_LE(clear.median, 0.02);
    EXPECT_LE(clear.p95, 0.12);  // the noise in the weak UV-blue and NIR bands
    // Under the cloud: the panels seen there measured its light, each frame is divided by its own.
    EXPECT_LE(cloud.median, 0.02);
    EXPECT_LE(cloud.p95, 0.15);  // fewer counts under the cloud: noisier
}

TEST_F(RawDemoCalibration, ReflectanceLibraryClassifiesCalibratedFramesNotRawOnes) {
    const RadiometricCalibration& calibration = build_->calibration.calibration;
    const std::vector<DemoFramePlan> plan = planDemoFlight(options_);
    for (const SimilarityMeasure measure : {SimilarityMeasure::Sam, SimilarityMeasure::Sid}) {
        const auto classifier = makeClassifier(measure);
        Tally clear, cloud, all, raw;
        for (std::size_t i = 0; i < plan.size(); ++i) {
            const FlightFrame& frame = flight_->frames[i];
            const Cube rawFrame = readCube(flight_->cubePath(frame));
            std::vector<std::uint8_t> truth;  // the material under each pixel centre, 0 on the panels
            renderDemoFrame(options_, plan[i], &truth);
            const auto references = referencesForCube(*library_, rawFrame);
            // Calibrated as the pipeline does: folded into the classifier where it takes the band map.
            ClassifierSettings settings;
            Cube reflectance;
            const Cube* input = &rawFrame;
            if (classifier->takesInputAffine()) {
                settings.inputAffine = calibration.affineFor(frame.integrationMs, frame.timeUtcMs);
            } else {
                reflectance = calibration.apply(rawFrame, frame.integrationMs, frame.timeUtcMs);
                input = &reflectance;
            }
            const Tally calibrated = tally(classifier->classify(*input, references, settings), truth);
            const Tally uncalibrated = tally(classifier->classify(rawFrame, references, {}), truth);
            std::printf("[figures] %s frame %d (%s): accuracy calibrated %.3f, raw %.3f\n",
                        measureName(measure).c_str(), frame.id,
                        plan[i].cloudTransmittance < 1 ? "cloud" : "clear", calibrated.overall(),
                        uncalibrated.overall());
            (plan[i].cloudTransmittance < 1 ? cloud : clear).add(calibrated);
            all.add(calibrated);
            raw.add(uncalibrated);
        }
        std::printf(
            "[figures] %s over the flight: calibrated %.3f (clear frames %.3f, cloud frames %.3f), "
            "raw %.3f\n",
            measureName(measure).c_str(), all.overall(), clear.overall(), cloud.overall(), raw.overall());
        EXPECT_GE(all.overall(), 0.95) << measureName(measure);
        EXPECT_GE(clear.overall(), 0.95) << measureName(measure);
        // Under the cloud the bluer light makes some soil look like concrete: lower, still most pixels.
        EXPECT_GE(cloud.overall(), 0.9) << measureName(measure);
        EXPECT_LT(raw.overall(), 0.3) << measureName(measure);
    }
}

namespace {

// Where a user would click a material on a frame: a pixel whose surroundings (up to 10 px each way) are all
// that material, the widest such patch first; nullopt where the frame does not show it.
std::optional<std::pair<int, int>> clickFor(const std::vector<std::uint8_t>& labels, int width, int height,
                                            int material) {
    for (int r = 10; r >= 1; --r)
        for (int y = r; y < height - r; ++y)
            for (int x = r; x < width - r; ++x) {
                bool pure = true;
                for (int dy = -r; dy <= r && pure; ++dy)
                    for (int dx = -r; dx <= r && pure; ++dx)
                        pure = labels[static_cast<std::size_t>(y + dy) * width + x + dx] == material;
                if (pure) return std::make_pair(x, y);
            }
    return std::nullopt;
}

// One click per material of the frame, its spectrum from `cube` (raw or calibrated): the pixel, or the mean of
// the windowPx x windowPx pixels around it (the workstation's pick window).
SpectralLibrary clickedLibrary(const Cube& cube, const std::vector<std::uint8_t>& labels, const char* unit,
                               int windowPx = 1) {
    SpectralLibrary library;
    for (int m = 1; m <= kDemoMaterialCount; ++m) {
        const auto click = clickFor(labels, cube.width(), cube.height(), m);
        if (!click) continue;
        const MaterialModel& model = demoMaterial(m);
        SpectralClass cls{m, model.name, model.colour, model.instanceLabel, {}};
        ReferenceSpectrum spectrum;
        spectrum.wavelengthsNm = cube.metadata().wavelengthsNm;
        spectrum.values = pickSpectrum(cube, click->first, click->second, windowPx).values;
        spectrum.valueUnit = unit;
        cls.spectra.push_back(std::move(spectrum));
        library.addClass(std::move(cls));
    }
    return library;
}

// Accuracy over the pixels whose truth is one of the library's classes.
Tally tallyOver(const LabelImage& predicted, std::vector<std::uint8_t> truth,
                const SpectralLibrary& library) {
    for (std::uint8_t& t : truth)
        if (!library.findById(t)) t = 0;
    return tally(predicted, truth);
}

}  // namespace

// The third figure: a library clicked on frame 0 (crop, grass and soil are there) applied to the later
// frames, raw and calibrated. SAM ignores the cloud's frame-wide scale and the clicked spectra carry the
// sensor's response, so the raw clicks hold up under the cloud too. Calibrated, one pixel carries the weak
// bands' noise multiplied by their gain (and doubled under the cloud's half light); the 3 x 3 pick window
// keeps it out.
TEST_F(RawDemoCalibration, LibraryClickedOnTheFirstFrameStillClassifiesTheCloudFrames) {
    const RadiometricCalibration& calibration = build_->calibration.calibration;
    const std::vector<DemoFramePlan> plan = planDemoFlight(options_);
    const Cube raw0 = readCube(flight_->cubePath(flight_->frames[0]));
    std::vector<std::uint8_t> truth0;
    renderDemoFrame(options_, plan[0], &truth0);
    const Cube calibrated0 =
        calibration.apply(raw0, flight_->frames[0].integrationMs, flight_->frames[0].timeUtcMs);
    // raw one pixel, calibrated one pixel, raw 3 x 3, calibrated 3 x 3
    const std::vector<SpectralLibrary> libraries{
        clickedLibrary(raw0, truth0, "DN"), clickedLibrary(calibrated0, truth0, "reflectance"),
        clickedLibrary(raw0, truth0, "DN", 3), clickedLibrary(calibrated0, truth0, "reflectance", 3)};
    ASSERT_GE(libraries[0].size(), 3u);
    const auto classifier = makeClassifier(SimilarityMeasure::Sam);
    std::vector<Tally> clear(4), cloud(4);
    for (std::size_t i = 1; i < plan.size(); ++i) {
        const FlightFrame& frame = flight_->frames[i];
        const Cube rawFrame = readCube(flight_->cubePath(frame));
        std::vector<std::uint8_t> truth;
        renderDemoFrame(options_, plan[i], &truth);
        const bool cloudy = plan[i].cloudTransmittance < 1;
        const Cube calibrated = calibration.apply(rawFrame, frame.integrationMs, frame.timeUtcMs);
        for (std::size_t k = 0; k < libraries.size(); ++k) {
            const Cube& cube = k % 2 == 0 ? rawFrame : calibrated;
            (cloudy ? cloud : clear)[k].add(
                tallyOver(classifier->classify(cube, referencesForCube(libraries[k], cube), {}), truth, libraries[k]));
        }
    }
    std::printf(
        "[figures] SAM, library clicked on frame 0 (%zu classes), clear / cloud frames: one pixel raw %.3f / %.3f, "
        "calibrated %.3f / %.3f; 3 x 3 window raw %.3f / %.3f, calibrated %.3f / %.3f\n",
        libraries[0].size(), clear[0].overall(), cloud[0].overall(), clear[1].overall(), cloud[1].overall(),
        clear[2].overall(), cloud[2].overall(), clear[3].overall(), cloud[3].overall());
    EXPECT_GT(cloud[0].labelled, 10000u);
    for (std::size_t k : {0u, 2u, 3u}) {
        EXPECT_GE(clear[k].overall(), 0.95) << "library " << k;
        EXPECT_GE(cloud[k].overall(), 0.95) << "library " << k;
    }
    // One noisy pixel per class, calibrated: under the cloud a fifth of the grass falls nearer the crop click.
    EXPECT_GE(clear[1].overall(), 0.9);
    EXPECT_GE(cloud[1].overall(), 0.75);
    EXPECT_GT(cloud[3].overall(), cloud[1].overall() + 0.1) << "the window is what mends it";
}
