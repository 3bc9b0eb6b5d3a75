#include "demo/demoflight.h"

#include <ogr_spatialref.h>

#include <cpl_conv.h>
#include <GeographicLib/UTMUPS.hpp>
#include <algorithm>
#include <array>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <thread>

#include "calibrate/panelsfile.h"
#include "cube/cubewriter.h"
#include "demo/demofieldrecord.h"
#include "demo/demonoise.h"
#include "demo/demopanels.h"
#include "demo/demospectra.h"
#include "demo/demoterrain.h"
#include "demo/materialmodels.h"
#include "demo/rawcamera.h"
#include "demo/texturedscene.h"
#include "flightlog/ulogwriter.h"
#include "geo/framegeoreferencer.h"
#include "spectral/libraryjson.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

using demo_spectra::kGaussianTableSize;
using demo_spectra::kMaxBands;
using demo_spectra::noiseTable;
using demo_spectra::SpectralTables;
using demo_spectra::toDn;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kFirstBandNm = 350.0, kLastBandNm = 1000.0;
constexpr double kSpeedMps = 5.0;
constexpr double kTurnS = 4.0;  // extra time to turn onto the next line
constexpr const char* kStartTimeUtc = "2024-04-18T16:30:00.000Z";
constexpr const char* kCameraModel = "Cubert Ultris X20 Plus (simulated)";

struct FrameAxes {
    double gsdM = 0;  // ground size of one pixel
    double rightE = 1, rightN = 0, forwardE = 0, forwardN = 1;
};

FrameAxes frameAxes(const DemoFlightOptions& options, const DemoFramePlan& frame) {
    FrameAxes axes;
    axes.gsdM = footprintSideM(frame.heightAglM, frame.fovDeg) / options.widthPx;
    const double heading = frame.headingDeg * kDegToRad;
    // Heading is clockwise from north and the image top points along it.
    axes.forwardE = std::sin(heading);
    axes.forwardN = std::cos(heading);
    axes.rightE = std::cos(heading);
    axes.rightN = -std::sin(heading);
    return axes;
}

// What the raw camera adds to a frame (`--raw`): the reflectance tables are then the ones rendered.
struct RawFrameCamera {
    std::vector<float> bandScale;  // DN per unit reflectance at full irradiance (rawcamera.h)
    std::vector<float> darkDn;
    std::vector<DemoPanel> panels;
};

// Where one band of rows goes: DN samples (rows firstRow.. only), the centre labels (the whole frame) and the
// true reflectance (rows firstRow.. only); null: not wanted.
struct RowTargets {
    std::uint8_t* dn = nullptr;
    std::uint8_t* labels = nullptr;
    float* reflectance = nullptr;
};

void renderRows(const DemoFlightOptions& options, const DemoFramePlan& frame, const DemoScene& scene,
                const SpectralTables& tables, const SpectralTables* reflectanceTables,
                const RawFrameCamera* raw, const FrameGeoreferencer* terrainView, int firstRow, int endRow,
                const RowTargets& target) {
    const FrameAxes axes = frameAxes(options, frame);
    const int width = options.widthPx, height = options.heightPx, bands = options.bands;
    const float* noise0 = noiseTable().data();
    std::vector<float> mixed(bands), rho(bands);
    // A slight irradiance gradient across the frame, its direction fixed per frame.
    const double gradientAngle =
        2 * std::numbers::pi * demo_noise::unit(demo_noise::hash(options.seed, 77, frame.id));
    const double gradientX = 0.03 * std::cos(gradientAngle), gradientY = 0.03 * std::sin(gradientAngle);
    std::vector<float> mixBase(kDemoTableRows), mixDelta(kDemoTableRows);
    std::array<int, 4> present{};
    int count = 0;
    std::array<int, 4> materials{};
    GroundTexture texture;

    const DemoUtmOrigin& origin = DemoScene::origin();
    auto ground = [&](double xPx, double yPx) {
        if (terrainView) {  // where the pixel's ray meets the terrain
            const UtmPoint p = terrainView->toMap(xPx, yPx);
            return LocalPointM{p.eastingM - origin.eastingM, p.northingM - origin.northingM};
        }
        const double u = (xPx - width / 2.0) * axes.gsdM, v = (height / 2.0 - yPx) * axes.gsdM;
        return LocalPointM{frame.eastM + u * axes.rightE + v * axes.forwardE,
                           frame.northM + u * axes.rightN + v * axes.forwardN};
    };
    // The material (or panel) at a ground point: panels lie on top of everything.
    auto materialAt = [&](const LocalPointM& p) {
        const int panel = raw ? demoPanelAt(raw->panels, p.eastM, p.northM) : 0;
        return panel ? panel : scene.material(p.eastM, p.northM);
    };
    // The table weights of the pixel's 2 x 2 ground samples, each lit by `irradiance`.
    auto accumulate = [&](double irradiance) {
        count = 0;
        unsigned seen = 0;
        for (const int m : materials) {
            if (!(seen & (1u << m))) present[count++] = m;
            seen |= 1u << m;
            const double weight = 0.25 * irradiance * DemoScene::brightness(m, texture.shade);
            mixBase[m] += static_cast<float>(weight);
            mixDelta[m] += static_cast<float>(weight * texture.variant);
        }
    };
    auto clearMix = [&] {
        for (int i = 0; i < count; ++i) mixBase[present[i]] = mixDelta[present[i]] = 0.f;
    };
    // The accumulated mixture through the given tables, added to `start` (the noise, or nothing) in values.
    auto mixInto = [&](const SpectralTables& t, const float* start, float* values) {
        if (start)
            std::copy(start, start + bands, values);
        else
            std::fill(values, values + bands, 0.f);
        for (int i = 0; i < count; ++i) {
            const int m = present[i];
            const float a = mixBase[m], c = mixDelta[m];
            const float* base = t.baseOf(m);
            const float* delta = t.deltaOf(m);
            for (int b = 0; b < bands; ++b) values[b] += a * base[b] + c * delta[b];
        }
    };
    // A raw pixel from its reflectance: the light of the frame at this point, the sensor, dark and noise.
    auto writeRaw = [&](const float* reflectance, double irradiance, const float* noise,
                        std::uint8_t* pixel) {
        const float irr = static_cast<float>(irradiance);
        const float* scale = raw->bandScale.data();
        const float* dark = raw->darkDn.data();
        for (int b = 0; b < bands; ++b)
            pixel[b] = toDn(reflectance[b] * (irr * scale[b]) + dark[b] + noise[b]);
    };

    const std::vector<float> sky = demo_spectra::skyLightFactor(bands);
    for (int y = firstRow; y < endRow; ++y) {
        for (int x = 0; x < width; ++x) {
            const double nx = (x + 0.5) / width * 2 - 1, ny = (y + 0.5) / height * 2 - 1;
            const double irradiance = frame.illumination * (1 + gradientX * nx + gradientY * ny) *
                                      (1 - 0.04 * (nx * nx + ny * ny) / 2);
            const float* noise =
                noise0 + (demo_noise::hash(options.seed, frame.id, (std::uint64_t(y) << 32) | x) &
                          (kGaussianTableSize - 1));
            const std::size_t rowPixel = static_cast<std::size_t>(y - firstRow) * width + x;
            std::uint8_t* pixel = target.dn + rowPixel * bands;
            float* trueReflectance = target.reflectance ? target.reflectance + rowPixel * bands : nullptr;
            if (options.textured) {
                // Texture at the pixel scale: one ground sample per pixel (the texture itself mixes).
                const LocalPointM centre = ground(x + 0.5, y + 0.5);
                const TexturedGround g = texturedGroundAt(centre.eastM, -centre.northM, options.seed);
                const int panel = raw ? demoPanelAt(raw->panels, centre.eastM, centre.northM) : 0;
                if (target.labels)
                    target.labels[static_cast<std::size_t>(y) * width + x] =
                        static_cast<std::uint8_t>(panel ? 0 : g.material);
                if (!raw)
                    demo_spectra::writePixel(
                        tables, g.material, static_cast<float>(irradiance * g.brightness),
                        static_cast<float>(g.variant), g.shadowed ? sky.data() : nullptr, noise, pixel);
                if (!raw && !trueReflectance) continue;
                // The reflectance the camera sees: a shadowed pixel is lit by the sky alone.
                float* values = trueReflectance ? trueReflectance : rho.data();
                const float brightness = panel ? 1.f : static_cast<float>(g.brightness);
                const float c = brightness * static_cast<float>(panel ? 0.0 : g.variant);
                const float* base = reflectanceTables->baseOf(panel ? panel : g.material);
                const float* delta = reflectanceTables->deltaOf(panel ? panel : g.material);
                const bool shadowed = !panel && g.shadowed;
                for (int b = 0; b < bands; ++b)
                    values[b] = (brightness * base[b] + c * delta[b]) * (shadowed ? sky[b] : 1.f);
                if (raw) writeRaw(values, irradiance, noise, pixel);
                continue;
            }
            // 2 x 2 ground samples per pixel: edge pixels become mixtures.
            for (int sy = 0; sy < 2; ++sy)
                for (int sx = 0; sx < 2; ++sx)
                    materials[sy * 2 + sx] = materialAt(ground(x + 0.25 + 0.5 * sx, y + 0.25 + 0.5 * sy));
            const LocalPointM centre = ground(x + 0.5, y + 0.5);
            if (target.labels) {
                const int m = materialAt(centre);
                target.labels[static_cast<std::size_t>(y) * width + x] =
                    static_cast<std::uint8_t>(m > kDemoMaterialCount ? 0 : m);  // panels are no class
            }
            texture = scene.texture(centre.eastM, centre.northM);
            if (raw || trueReflectance) {
                // Reflectance: the mixture under unit light.
                float* values = trueReflectance ? trueReflectance : rho.data();
                accumulate(1.0);
                mixInto(*reflectanceTables, nullptr, values);
                clearMix();
                if (raw) {
                    writeRaw(values, irradiance, noise, pixel);
                    continue;
                }
            }
            accumulate(irradiance);
            if (count == 1) {
                // Most pixels are pure: one fused, vectorisable pass.
                const int m = present[0];
                const float a = mixBase[m], c = mixDelta[m];
                const float* base = tables.baseOf(m);
                const float* delta = tables.deltaOf(m);
                for (int b = 0; b < bands; ++b) pixel[b] = toDn(a * base[b] + c * delta[b] + noise[b]);
            } else {
                mixInto(tables, noise, mixed.data());
                for (int b = 0; b < bands; ++b) pixel[b] = toDn(mixed[b]);
            }
            clearMix();
        }
    }
}

std::string projectionWkt(int epsg) {
    OGRSpatialReference srs;
    if (srs.importFromEPSG(epsg) != OGRERR_NONE)
        throw Error("cannot build the EPSG:" + std::to_string(epsg) +
                    " projection (is PROJ's proj.db installed?)");
    char* wkt = nullptr;
    if (srs.exportToWkt(&wkt) != OGRERR_NONE || !wkt) {
        CPLFree(wkt);
        throw Error("cannot describe the EPSG:" + std::to_string(epsg) + " projection");
    }
    std::string text(wkt);
    CPLFree(wkt);
    return text;
}

std::string frameFileName(int id) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.img", id);
    return name;
}

struct Pick {
    int frame = -1;
    int x = -1, y = -1;
    float depthPx = 0;  // distance to the nearest other material (or the image edge)
};

// For each material, the pixel deepest inside a patch of it in this frame, where deeper than the best so far.
void updatePicks(const std::vector<std::uint8_t>& labels, int width, int height, int frameIndex,
                 std::array<Pick, kDemoMaterialCount + 1>& picks) {
    for (int m = 1; m <= kDemoMaterialCount; ++m) {
        cv::Mat mask(height, width, CV_8U, cv::Scalar(0));
        bool any = false;
        // The outermost pixels stay 0 so the image edge counts as a boundary: users click well inside a
        // frame.
        for (int y = 1; y < height - 1; ++y)
            for (int x = 1; x < width - 1; ++x)
                if (labels[static_cast<std::size_t>(y) * width + x] == m) {
                    mask.at<std::uint8_t>(y, x) = 255;
                    any = true;
                }
        if (!any) continue;
        cv::Mat distance;
        cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        for (int y = 0; y < height; ++y) {
            const float* row = distance.ptr<float>(y);
            for (int x = 0; x < width; ++x)
                if (row[x] > picks[m].depthPx) picks[m] = {frameIndex, x, y, row[x]};
        }
    }
}

}  // namespace

void validateDemoFlightOptions(const DemoFlightOptions& o) {
    auto fail = [](const std::string& problem) { throw Error("demo flight: " + problem); };
    if (o.frames < 1 || o.frames > 10000) fail("frames must be 1..10000, not " + std::to_string(o.frames));
    if (o.widthPx < 8 || o.heightPx < 8 || o.widthPx > 20000 || o.heightPx > 20000)
        fail("frame size must be 8..20000 pixels a side, not " + std::to_string(o.widthPx) + " x " +
             std::to_string(o.heightPx));
    if (o.bands < 2 || o.bands > kMaxBands) fail("bands must be 2..2000, not " + std::to_string(o.bands));
    if (!(o.heightAglM > 0 && o.heightAglM < 10000)) fail("heightAglM must be > 0 (and below 10 km)");
    if (!(o.fovDeg > 0 && o.fovDeg < 180)) fail("fovDeg must be between 0 and 180 (exclusive)");
    if (!(o.overlap >= 0 && o.overlap < 0.95)) fail("overlap must be in [0, 0.95)");
    if (o.raw && o.terrain) fail("the terrain demo has no raw mode");
    if (!(o.cameraLagS > -3600 && o.cameraLagS < 3600)) fail("cameraLagS must be within an hour");
    if (o.raw && (o.widthPx < 32 || o.heightPx < 32))
        fail("raw frames must be at least 32 x 32 pixels (the reference panels need whole pixels), not " +
             std::to_string(o.widthPx) + " x " + std::to_string(o.heightPx));
}

std::vector<double> demoBandCentresNm(int bands) {
    std::vector<double> centres(std::max(bands, 0));
    for (int b = 0; b < bands; ++b)
        centres[b] =
            bands == 1 ? kFirstBandNm : kFirstBandNm + (kLastBandNm - kFirstBandNm) * b / (bands - 1);
    return centres;
}

double demoBandFwhmNm(int bands) {
    return bands > 1 ? 1.5 * (kLastBandNm - kFirstBandNm) / (bands - 1) : 1.5 * (kLastBandNm - kFirstBandNm);
}

namespace {
double gridConvergenceDeg(const GeoPointDeg& point) {
    int zone = 0;
    bool northp = true;
    double x = 0, y = 0, gamma = 0, k = 1;
    GeographicLib::UTMUPS::Forward(point.latitudeDeg, point.longitudeDeg, zone, northp, x, y, gamma, k,
                                   DemoScene::origin().zone);
    return gamma;
}
}  // namespace

std::vector<DemoFramePlan> planDemoFlight(const DemoFlightOptions& options) {
    validateDemoFlightOptions(options);
    // Lines of roughly 1.5 x as many frames as there are lines: 6 frames -> 2 lines of 3, 12 -> 3 of 4.
    const int lines = std::max(1, static_cast<int>(std::lround(std::sqrt(options.frames / 1.5))));
    const int perLine = (options.frames + lines - 1) / lines;
    const double acrossExtentM = footprintSideM(options.heightAglM, options.fovDeg);
    const double alongExtentM = acrossExtentM * options.heightPx / options.widthPx;  // image top along track
    const double alongStepM = alongExtentM * (1 - options.overlap);
    const double acrossStepM = acrossExtentM * (1 - options.overlap);
    const std::int64_t startMs = *parseUtcTime(kStartTimeUtc);

    std::vector<DemoFramePlan> plan;
    double timeS = 0;
    for (int line = 0; line < lines && static_cast<int>(plan.size()) < options.frames; ++line) {
        const bool northbound = line % 2 == 0;
        const int count = std::min(perLine, options.frames - static_cast<int>(plan.size()));
        if (line > 0) timeS += acrossStepM / kSpeedMps + kTurnS;
        for (int j = 0; j < count; ++j) {
            if (j > 0) timeS += alongStepM / kSpeedMps;
            DemoFramePlan f;
            f.id = static_cast<int>(plan.size());
            f.eastM = (line - (lines - 1) / 2.0) * acrossStepM;
            f.northM = (northbound ? j - (perLine - 1) / 2.0 : (perLine - 1) / 2.0 - j) * alongStepM;
            f.headingDeg = northbound ? 0.0 : 180.0;
            f.heightAglM = options.heightAglM;
            f.fovDeg = options.fovDeg;
            f.timeUtcMs = startMs + std::llround(timeS * 1000);
            // Thin cloud and sun angle: a few percent per frame.
            f.illumination = 0.96 + 0.08 * demo_noise::unit(demo_noise::hash(options.seed, 31, f.id));
            const demo_raw::FrameLight light =
                demo_raw::planFrameLight(options.seed, f.id, options.frames, f.illumination);
            f.cloudTransmittance = light.cloudTransmittance;
            f.integrationMs = light.integrationMs;
            const GeoPointDeg geo = DemoScene::toGeographic(f.eastM, f.northM);
            f.pose.latitudeDeg = geo.latitudeDeg;
            f.pose.longitudeDeg = geo.longitudeDeg;
            f.pose.altitudeM = DemoScene::kGroundElevationM + f.heightAglM;
            f.pose.heightAglM =
                options.terrain ? f.pose.altitudeM - demoTerrainHeightMslM(f.eastM, f.northM) : f.heightAglM;
            // Telemetry headings are from true north; the frames are laid out on the UTM grid, which is
            // turned by the meridian convergence gamma (grid north clockwise from true north): true = grid +
            // gamma.
            f.pose.headingDeg = std::fmod(f.headingDeg + gridConvergenceDeg(geo) + 360.0, 360.0);
            f.pose.fovDeg = f.fovDeg;
            plan.push_back(f);
        }
    }
    return plan;
}

LocalPointM demoImageToGround(const DemoFlightOptions& options, const DemoFramePlan& frame, double xPx,
                              double yPx) {
    const FrameAxes axes = frameAxes(options, frame);
    const double u = (xPx - options.widthPx / 2.0) * axes.gsdM,
                 v = (options.heightPx / 2.0 - yPx) * axes.gsdM;
    return {frame.eastM + u * axes.rightE + v * axes.forwardE,
            frame.northM + u * axes.rightN + v * axes.forwardN};
}

namespace {

Cube emptyFrame(const DemoFlightOptions& options, SampleType type, const std::string& description) {
    Cube cube(options.heightPx, options.widthPx, options.bands, type, false);
    cube.metadata().wavelengthsNm = demoBandCentresNm(options.bands);
    cube.metadata().fwhmNm.assign(options.bands, demoBandFwhmNm(options.bands));
    cube.metadata().description = description;
    return cube;
}

int renderThreads(const DemoFlightOptions& options, int threads) {
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return std::clamp(threads, 1, std::max(1, options.heightPx / 8));
}

demo_raw::FrameLight frameLight(const DemoFramePlan& frame) {
    demo_raw::FrameLight light;
    light.illumination = frame.illumination;
    light.cloudTransmittance = frame.cloudTransmittance;
    light.integrationMs = frame.integrationMs;
    return light;
}

}  // namespace

namespace {

// renderDemoFrame with the flight's panels already laid (a raw flight's; computed from its whole plan).
Cube renderFrame(const DemoFlightOptions& options, const DemoFramePlan& frame,
                 const std::vector<DemoPanel>& panels, std::vector<std::uint8_t>* centreLabels, int threads,
                 Cube* trueReflectance) {
    if (!(frame.heightAglM > 0) || !(frame.fovDeg > 0 && frame.fovDeg < 180))
        throw Error("demo frame " + std::to_string(frame.id) + ": height and FOV must be positive");
    if (options.raw && !(frame.integrationMs > 0))
        throw Error("demo frame " + std::to_string(frame.id) + ": a raw frame needs its integration time");
    const DemoScene scene(options.seed);
    const SpectralTables tables = demo_spectra::buildTables(options.bands);
    const bool wantReflectance = options.raw || trueReflectance;
    const SpectralTables reflectanceTables =
        wantReflectance ? demo_spectra::buildReflectanceTables(options.bands) : SpectralTables{};
    Cube cube =
        emptyFrame(options, SampleType::UInt8,
                   (options.raw ? "Spectramap raw demo frame " : "Spectramap demo frame ") +
                       std::to_string(frame.id) + " (synthetic, seed " + std::to_string(options.seed) + ")");
    if (centreLabels) centreLabels->assign(cube.pixelCount(), 0);
    if (trueReflectance)
        *trueReflectance =
            emptyFrame(options, SampleType::Float32,
                       "True reflectance of Spectramap demo frame " + std::to_string(frame.id) +
                           " (synthetic, seed " + std::to_string(options.seed) + ")");

    RawFrameCamera raw;
    if (options.raw) {
        const auto centres = demoBandCentresNm(options.bands);
        raw.bandScale = demo_raw::rawBandScale(centres, frameLight(frame));
        const std::vector<double> dark = demo_raw::darkLevelDn(centres);
        raw.darkDn.assign(dark.begin(), dark.end());
        raw.panels = panels;
    }
    // Over the terrain, the frame as the pipeline georeferences it: the pose's true-north heading and
    // altitude, the ray marched to the terrain.
    std::optional<FrameGeoreferencer> terrainView;
    if (options.terrain) {
        const DemoUtmOrigin& origin = DemoScene::origin();
        terrainView.emplace(CameraModel::fromFov(options.widthPx, options.heightPx, frame.fovDeg),
                            CameraPose::fromFrame(frame.pose),
                            UtmZone{origin.zone, origin.northernHemisphere}, HeadingReference::TrueNorth,
                            std::make_shared<DemoTerrain>());
    }
    threads = renderThreads(options, threads);
    std::uint8_t* data = cube.samples<std::uint8_t>();
    float* reflectance = trueReflectance ? trueReflectance->samples<float>() : nullptr;
    const std::size_t rowSamples = static_cast<std::size_t>(options.widthPx) * options.bands;
    auto work = [&](int t) {
        const int first = options.heightPx * t / threads, end = options.heightPx * (t + 1) / threads;
        RowTargets target;
        target.dn = data + first * rowSamples;
        target.labels = centreLabels ? centreLabels->data() : nullptr;
        target.reflectance = reflectance ? reflectance + first * rowSamples : nullptr;
        renderRows(options, frame, scene, tables, wantReflectance ? &reflectanceTables : nullptr,
                   options.raw ? &raw : nullptr, terrainView ? &*terrainView : nullptr, first, end, target);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& thread : pool) thread.join();
    return cube;
}

}  // namespace

Cube renderDemoFrame(const DemoFlightOptions& options, const DemoFramePlan& frame,
                     std::vector<std::uint8_t>* centreLabels, int threads, Cube* trueReflectance) {
    validateDemoFlightOptions(options);
    const std::vector<DemoPanel> panels =
        options.raw ? demoPanels(options, planDemoFlight(options)) : std::vector<DemoPanel>{};
    return renderFrame(options, frame, panels, centreLabels, threads, trueReflectance);
}

Cube renderDemoDarkFrame(const DemoFlightOptions& options) {
    validateDemoFlightOptions(options);
    Cube cube = emptyFrame(
        options, SampleType::UInt8,
        "Spectramap raw demo dark frame (lens cap, synthetic, seed " + std::to_string(options.seed) + ")");
    const std::vector<double> dark = demo_raw::darkLevelDn(demoBandCentresNm(options.bands));
    const float* noise0 = noiseTable().data();
    std::uint8_t* data = cube.samples<std::uint8_t>();
    const int bands = options.bands;
    for (int y = 0; y < options.heightPx; ++y)
        for (int x = 0; x < options.widthPx; ++x) {
            const float* noise =
                noise0 + (demo_noise::hash(options.seed, 0xda7cull, (std::uint64_t(y) << 32) | x) &
                          (kGaussianTableSize - 1));
            std::uint8_t* pixel = data + (static_cast<std::size_t>(y) * options.widthPx + x) * bands;
            for (int b = 0; b < bands; ++b) pixel[b] = toDn(static_cast<float>(dark[b]) + noise[b]);
        }
    return cube;
}

SpectralLibrary demoReflectanceLibrary(const std::vector<int>& classIds) {
    SpectralLibrary library;
    library.name = "Spectramap demo reflectance library";
    library.description =
        "The demo materials' reflectance models at their middle state, 330-1050 nm every nm, as a field "
        "spectrometer (ASD) record would give them; values are reflectance fractions.";
    constexpr int kFirstNm = 330, kLastNm = 1050;
    for (const MaterialModel& m : demoMaterials()) {
        if (std::find(classIds.begin(), classIds.end(), m.classId) == classIds.end()) continue;
        SpectralClass cls{m.classId, m.name, m.colour, m.instanceLabel, {}};
        ReferenceSpectrum spectrum;
        for (int nm = kFirstNm; nm <= kLastNm; ++nm) {
            spectrum.wavelengthsNm.push_back(nm);
            // The frames mix the two states linearly (demo_spectra tables): the middle of that line.
            spectrum.values.push_back(0.5 * (m.reflectance(nm, 0.0) + m.reflectance(nm, 1.0)));
        }
        spectrum.valueUnit = "reflectance";
        spectrum.provenance.kind = Provenance::Kind::Manual;
        spectrum.provenance.note = "demo material model " + m.name + ", middle state";
        cls.spectra.push_back(std::move(spectrum));
        library.addClass(std::move(cls));
    }
    return library;
}

Cube renderDemoFrame(const DemoFlightOptions& options, int frameIndex) {
    const auto plan = planDemoFlight(options);
    if (frameIndex < 0 || frameIndex >= static_cast<int>(plan.size()))
        throw Error("demo flight has no frame " + std::to_string(frameIndex));
    return renderDemoFrame(options, plan[frameIndex]);
}

LabelRaster renderDemoTruth(const std::vector<DemoFramePlan>& frames, const DemoFlightOptions& options,
                            double cellM) {
    if (frames.empty()) throw Error("demo truth: no frames to cover");
    if (!(cellM > 0)) throw Error("demo truth: the cell size must be > 0");
    double minE = std::numeric_limits<double>::max(), maxE = -minE, minN = minE, maxN = -minE;
    for (const DemoFramePlan& f : frames) {
        for (const auto& [cx, cy] : std::array<std::pair<int, int>, 4>{{{0, 0}, {1, 0}, {0, 1}, {1, 1}}}) {
            const LocalPointM p = demoImageToGround(options, f, cx * options.widthPx, cy * options.heightPx);
            minE = std::min(minE, p.eastM), maxE = std::max(maxE, p.eastM);
            minN = std::min(minN, p.northM), maxN = std::max(maxN, p.northM);
        }
    }
    // A margin for georeferencing error, then snap to the cell grid (the origin is in whole metres).
    constexpr double kMarginM = 2.0;
    const double west = std::floor((minE - kMarginM) / cellM) * cellM;
    const double north = std::ceil((maxN + kMarginM) / cellM) * cellM;
    const int width = static_cast<int>(std::ceil((maxE + kMarginM - west) / cellM - 1e-9));
    const int height = static_cast<int>(std::ceil((north - (minN - kMarginM)) / cellM - 1e-9));

    const DemoScene scene;
    // A raw flight's reference panels are no class: unlabelled, so no accuracy counts them.
    const std::vector<DemoPanel> panels =
        options.raw ? demoPanels(options, frames) : std::vector<DemoPanel>{};
    LabelRaster raster;
    raster.width = width;
    raster.height = height;
    raster.labels.resize(static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            raster.at(x, y) = static_cast<std::uint16_t>(
                demoPanelAt(panels, west + (x + 0.5) * cellM, north - (y + 0.5) * cellM) ? 0
                : options.textured
                    ? texturedGroundAt(west + (x + 0.5) * cellM, -(north - (y + 0.5) * cellM), options.seed)
                          .material
                    : scene.material(west + (x + 0.5) * cellM, north - (y + 0.5) * cellM));
    for (const MaterialModel& m : demoMaterials()) raster.categories.push_back({m.classId, m.name, m.colour});
    const DemoUtmOrigin& origin = DemoScene::origin();
    raster.geo.geoTransform = {origin.eastingM + west, cellM, 0, origin.northingM + north, 0, -cellM};
    raster.geo.hasGeoTransform = true;
    raster.geo.projectionWkt = projectionWkt(origin.epsg);
    return raster;
}

namespace {

// The DN library a user would click: per material, the pixel deepest inside a patch of it.
SpectralLibrary pickedLibrary(const DemoFlightOptions& options, const Flight& flight,
                              const std::array<Pick, kDemoMaterialCount + 1>& picks,
                              const std::array<std::vector<double>, kDemoMaterialCount + 1>& pickedSpectra) {
    SpectralLibrary library;
    library.name = "Spectramap demo library";
    library.description = "One picked pixel per material from the demo flight (seed " +
                          std::to_string(options.seed) + "), values in DN.";
    const auto centres = demoBandCentresNm(options.bands);
    const std::vector<double> fwhm(options.bands, demoBandFwhmNm(options.bands));
    for (const MaterialModel& m : demoMaterials()) {
        const Pick& pick = picks[m.classId];
        if (pick.frame < 0) continue;  // not seen in any frame: a user could not have picked it
        SpectralClass cls{m.classId, m.name, m.colour, m.instanceLabel, {}};
        ReferenceSpectrum spectrum;
        spectrum.wavelengthsNm = centres;
        spectrum.fwhmNm = fwhm;
        spectrum.values = pickedSpectra[m.classId];
        spectrum.valueUnit = "DN";
        spectrum.provenance.kind = Provenance::Kind::PickedPixel;
        spectrum.provenance.file = flight.frames[pick.frame].cube.generic_string();
        spectrum.provenance.frame = flight.frames[pick.frame].id;
        spectrum.provenance.x = pick.x;
        spectrum.provenance.y = pick.y;
        char note[96];
        std::snprintf(note, sizeof note, "demo pick, %.1f px inside the patch", pick.depthPx);
        spectrum.provenance.note = note;
        cls.spectra.push_back(std::move(spectrum));
        library.addClass(std::move(cls));
    }
    return library;
}

// What a field team brings home over the terrain: the camera's record, the drone's log and the DEM; the
// flight (the true poses) names the DEM.
void writeFieldRecord(const DemoFlightOptions& options, const std::vector<DemoFramePlan>& plan,
                      const LabelRaster& truth, const fs::path& outDir, DemoFlightResult& result) {
    result.demFile = outDir / "dem.tif";
    writeDemoDem(truth, result.demFile);
    result.flight.dem = "dem.tif";
    result.cameraRecordFile = outDir / "frames" / "telemetry.csv";
    writeDemoCameraRecord(result.flight, result.cameraRecordFile, options.cameraLagS);
    // The take-off, on the terrain before the first frame (the flat-ground fallback's ground).
    const DemoFramePlan& first = plan.front();
    const double heading = first.headingDeg * kDegToRad;
    const double takeoffGroundM =
        demoTerrainHeightMslM(first.eastM - kDemoTakeoffBeforeFirstFrameM * std::sin(heading),
                              first.northM - kDemoTakeoffBeforeFirstFrameM * std::cos(heading));
    result.logFile = outDir / "log.ulg";
    writeULog(demoDroneLog(result.flight, takeoffGroundM), result.logFile);
}

void createFolder(const fs::path& folder) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throwFileError(folder, "cannot create the folder: " + ec.message());
}

}  // namespace

DemoFlightResult generateDemoFlight(const DemoFlightOptions& options, const fs::path& outDir) {
    const std::vector<DemoFramePlan> plan = planDemoFlight(options);
    createFolder(outDir / "frames");
    const std::vector<DemoPanel> panels = options.raw ? demoPanels(options, plan) : std::vector<DemoPanel>{};
    if (options.writeReflectance) createFolder(outDir / "reflectance");

    DemoFlightResult result;
    result.frames = plan;
    result.flightFile = outDir / kFlightFileName;
    result.truthFile = outDir / "truth.tif";
    result.libraryFile = outDir / "library.json";

    Flight& flight = result.flight;
    flight.name = std::string("Spectramap demo flight (") + (options.raw ? "raw counts, " : "") +
                  (options.textured ? "textured, " : "") + (options.terrain ? "hill and bank, " : "") +
                  "seed " + std::to_string(options.seed) + ")";
    flight.camera.model = kCameraModel;
    flight.camera.widthPx = options.widthPx;
    flight.camera.heightPx = options.heightPx;
    flight.camera.bands = options.bands;
    flight.camera.fovDeg = options.fovDeg;
    flight.truth = "truth.tif";
    flight.library = "library.json";
    flight.file = result.flightFile;
    // Raw counts and no calibration yet: `spectramap-cli calibrate` adds it from the panels and dark cube.
    if (options.raw) flight.radiometry.cubeValues = CubeValues::RawCounts;

    // Render, write and remember the best pick per material; only one frame is in memory at a time.
    std::array<Pick, kDemoMaterialCount + 1> picks{};
    std::array<std::vector<double>, kDemoMaterialCount + 1> pickedSpectra;
    std::array<bool, kDemoMaterialCount + 1> seen{};
    for (std::size_t i = 0; i < plan.size(); ++i) {
        const DemoFramePlan& f = plan[i];
        std::vector<std::uint8_t> labels;
        Cube reflectance;
        const Cube cube =
            renderFrame(options, f, panels, &labels, 0, options.writeReflectance ? &reflectance : nullptr);
        const fs::path relative = fs::path("frames") / frameFileName(f.id);
        writeCubeEnvi(cube, outDir / relative);
        if (options.writeReflectance) {
            result.reflectanceFiles.push_back(outDir / "reflectance" / frameFileName(f.id));
            writeCubeEnvi(reflectance, result.reflectanceFiles.back());
        }
        for (const std::uint8_t label : labels) seen[label] = true;
        if (options.raw) {
            const std::uint8_t* dn = cube.samples<std::uint8_t>();
            result.saturatedSamples += static_cast<std::size_t>(std::count(dn, dn + cube.sampleCount(), 255));
        }

        if (!options.raw) {
            const auto before = picks;
            updatePicks(labels, options.widthPx, options.heightPx, static_cast<int>(i), picks);
            for (int m = 1; m <= kDemoMaterialCount; ++m)
                if (picks[m].frame != before[m].frame || picks[m].x != before[m].x ||
                    picks[m].y != before[m].y)
                    pickedSpectra[m] = cube.spectrumAsDouble(picks[m].x, picks[m].y);
        }

        FlightFrame frame;
        frame.id = f.id;
        frame.cube = relative;
        frame.timeUtcMs = f.timeUtcMs;
        frame.pose = f.pose;
        if (options.raw) frame.integrationMs = f.integrationMs;
        flight.frames.push_back(frame);
    }

    // The texture varies at the centimetre scale: a finer truth keeps it.
    const LabelRaster truth = renderDemoTruth(plan, options, options.textured ? 0.02 : 0.1);
    writeLabelRaster(truth, result.truthFile);
    if (options.terrain) writeFieldRecord(options, plan, truth, outDir, result);

    if (options.raw) {
        // What the field team brings home besides the frames: the lens-cap frame and the panels' notes.
        result.darkFile = outDir / "dark.img";
        writeCubeEnvi(renderDemoDarkFrame(options), result.darkFile);
        writeDemoGreyPanelCsv(outDir / kDemoGreyPanelFile);
        result.panelsFile = outDir / kPanelsFileName;
        savePanelsFile(demoPanelsFile(panels, demoPanelViews(options, plan, panels)), result.panelsFile);
        std::vector<int> classIds;
        for (int m = 1; m <= kDemoMaterialCount; ++m)
            if (seen[m]) classIds.push_back(m);
        result.library = demoReflectanceLibrary(classIds);
    } else {
        result.library = pickedLibrary(options, flight, picks, pickedSpectra);
    }
    saveLibraryJson(result.library, result.libraryFile);

    // Last, so a folder with a flight file is a complete flight.
    saveFlight(flight, result.flightFile);
    return result;
}

}  // namespace spectramap
