#pragma once
// A synthetic survey over the demo scene, so the whole pipeline (classify, georeference, stitch, compare with
// truth) can be tried without a drone: frames as ENVI cubes, a flight file, a truth raster and a library of
// one picked pixel per material.
//
// The camera imitates a Cubert Ultris X20 Plus looking straight down: a pinhole with a square footprint of
// side 2 h tan(FOV/2) across the image width, bands evenly spaced 350-1000 nm with FWHM 1.5 x the spacing,
// 8-bit DN = reflectance x illumination x gain + sensor noise (sigma 1.5 DN). Each pixel averages 2 x 2
// ground samples, so pixels on material edges are mixtures as in a real image. Illumination changes a little
// per frame and across each frame (vignetting and a slight gradient).
//
// The flight is a lawn-mower pattern: lines alternate heading 0 / 180 deg, neighbouring footprints overlap by
// options.overlap along and across track, the drone flies 5 m/s. Same options (seed included) give
// byte-identical files.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "cube/cube.h"
#include "cube/labelraster.h"
#include "demo/demoscene.h"
#include "source/flight.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

struct DemoFlightOptions {
    int frames = 6;
    int widthPx = 200, heightPx = 200;
    int bands = 164;
    std::uint64_t seed = 1;
    double heightAglM = 40;
    double fovDeg = 35;
    double overlap = 0.3;  // fraction of a footprint shared with the next frame along and across track
    // The textured ground (demo/texturedscene.h: grass blades, leaf litter, gravel, crop rows, a folded tarp)
    // instead of the demo scene's smooth fields: the speckled classifier output real frames give.
    bool textured = false;
    // Raw camera counts instead of the calibrated-looking DN (demo/rawcamera.h): a passing cloud, the auto
    // exposure's integration times, the sensor's response and dark signal, sets of white and grey reference
    // panels that every frame sees (demo/demopanels.h), a dark cube and a reflectance library; the flight
    // says its cubes are raw and carries no calibration (what `spectramap-cli calibrate` adds). Frames of at
    // least 32 x 32 pixels.
    bool raw = false;
    // Over the hill and bank of demo/demoterrain.h instead of flat ground: every pixel samples the scene
    // where its ray meets that terrain, the drone flies at a constant altitude (90 m + heightAglM above sea
    // level) and the folder also holds what a field team brings home: frames/telemetry.csv (the camera's time
    // and GPS only, its clock cameraLagS behind GPS time), log.ulg (the drone's PX4 log) and dem.tif. Not
    // with raw.
    bool terrain = false;
    double cameraLagS = 2.5;  // options.terrain: camera clock + cameraLagS = GPS time
    // Also write each frame's true reflectance as float32 ENVI cubes in reflectance/ (tests, figures).
    bool writeReflectance = false;
};

// One frame of the plan, in the scene's local metres, plus the pose written to the flight file.
struct DemoFramePlan {
    int id = 0;
    double eastM = 0, northM = 0;  // footprint centre
    double headingDeg = 0;
    double heightAglM = 0;  // above the demo's 90 m plain (pose.heightAglM: above the terrain under it)
    double fovDeg = 0;
    std::int64_t timeUtcMs = 0;
    double illumination = 1.0;  // relative irradiance of this frame (sun angle, haze)
    // The raw camera's (options.raw): the cloud's transmittance over this frame (1: clear) and the auto
    // exposure's integration time.
    double cloudTransmittance = 1.0;
    double integrationMs = 0;
    FramePose pose;
};

// Throws Error for options that make no flight (no frames, non-positive sizes, FOV outside 0..180, ...).
void validateDemoFlightOptions(const DemoFlightOptions& options);
std::vector<DemoFramePlan> planDemoFlight(const DemoFlightOptions& options);

std::vector<double> demoBandCentresNm(int bands);  // evenly spaced 350..1000 nm
double demoBandFwhmNm(int bands);                  // 1.5 x the band spacing

// Local ground point under image position (xPx, yPx), measured from the image's top-left corner in pixels
// (pixel centres at +0.5).
LocalPointM demoImageToGround(const DemoFlightOptions& options, const DemoFramePlan& frame, double xPx,
                              double yPx);

// Renders one frame in memory (uint8, options.bands bands, wavelengths and FWHM in the metadata): raw counts
// with options.raw. centreLabels, when given, receives the material under each pixel centre (row-major; 0
// on a reference panel). trueReflectance, when given, becomes the float32 reflectance of every pixel (the
// ground's, shadows included, before the frame's light and the camera): what a perfect calibration of the
// raw frame recovers. threads 0: one per core.
Cube renderDemoFrame(const DemoFlightOptions& options, const DemoFramePlan& frame,
                     std::vector<std::uint8_t>* centreLabels = nullptr, int threads = 0,
                     Cube* trueReflectance = nullptr);
// Frame index of planDemoFlight(options), for benchmarks.
Cube renderDemoFrame(const DemoFlightOptions& options, int frameIndex = 0);

// The raw camera's lens-cap frame: dark signal and noise, the frames' size and bands (uint8).
Cube renderDemoDarkFrame(const DemoFlightOptions& options);

// The materials' reflectance spectra as a field team's library would hold them (options.raw): each
// material's model at its middle state, every nm over 330-1050 nm like an ASD record, valueUnit
// "reflectance"; only the classes in `classIds`.
SpectralLibrary demoReflectanceLibrary(const std::vector<int>& classIds);

// Class raster of the scene in EPSG:32614 map coordinates, cellM cells, covering every footprint with a
// margin.
LabelRaster renderDemoTruth(const std::vector<DemoFramePlan>& frames, const DemoFlightOptions& options,
                            double cellM = 0.1);

struct DemoFlightResult {
    std::filesystem::path flightFile;   // outDir/flight.json
    std::filesystem::path truthFile;    // outDir/truth.tif
    std::filesystem::path libraryFile;  // outDir/library.json
    // options.raw: outDir/dark.img, outDir/panels.json (with outDir/grey_panel.csv).
    std::filesystem::path darkFile, panelsFile;
    // options.terrain: outDir/frames/telemetry.csv, outDir/log.ulg, outDir/dem.tif.
    std::filesystem::path cameraRecordFile, logFile, demFile;
    std::vector<std::filesystem::path> reflectanceFiles;  // options.writeReflectance: one per frame
    // options.raw: samples of the frames at 255 (saturated; the exposures keep the white panel below it).
    std::size_t saturatedSamples = 0;
    Flight flight;
    SpectralLibrary library;
    std::vector<DemoFramePlan> frames;
};

// Writes outDir/flight.json, outDir/frames/frame_NNN.img (+ .hdr), outDir/truth.tif and outDir/library.json,
// creating outDir if needed. The library holds, per material seen, the pixel deepest inside a patch of it
// over all frames (as a user would click it), with its DN spectrum; with options.raw the materials'
// reflectance spectra instead (demoReflectanceLibrary), and the dark cube and panels file besides; with
// options.terrain the camera record, the drone's log and the DEM besides (the flight names the DEM).
// Throws Error naming the file that failed.
DemoFlightResult generateDemoFlight(const DemoFlightOptions& options, const std::filesystem::path& outDir);

}  // namespace spectramap
