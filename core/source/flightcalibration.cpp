#include "source/flightcalibration.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <QString>

#include "calibrate/empiricalline.h"
#include "cube/cubereader.h"
#include "source/flightframecube.h"
#include "util/error.h"
#include "util/jsontext.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// One reference seen by the camera: a panel in a frame or the white-reference cube.
struct Observation {
    PanelReport report;
    std::optional<double> integrationMs;
    std::string where;  // for messages: "panel \"white\" (frame 0)", "the white-reference cube w.img"
};

Cube readReferenceCube(const fs::path& path, const Flight& flight, const char* what) {
    Cube cube = readCube(path);
    if (cube.bands() != flight.camera.bands)
        throwFileError(path, std::string("the ") + what + " has " + std::to_string(cube.bands()) +
                                 " bands, the flight's camera " + std::to_string(flight.camera.bands));
    return cube;
}

std::string sizeText(int width, int height) {
    return std::to_string(width) + " x " + std::to_string(height) + " px";
}

const FlightFrame& frameById(const Flight& flight, int id, const PanelsFile& panels, const PanelSpec& panel) {
    if (const FlightFrame* frame = flight.findFrame(id)) return *frame;
    throwFileError(panels.file.empty() ? fs::path("panels") : panels.file,
                   "panel \"" + panel.name + "\": the flight has no frame " + std::to_string(id));
}

void noteSaturation(const Observation& o, std::vector<std::string>& warnings) {
    if (o.report.saturatedPixels > 0)
        warnings.push_back(o.where + ": " + std::to_string(o.report.saturatedPixels) + " of " +
                           std::to_string(o.report.saturatedPixels + o.report.pixels) +
                           " pixels are saturated and were left out");
}

std::vector<Observation> observePanels(const Flight& flight, const PanelsFile& panels,
                                       SessionFrameReader* sessions) {
    std::vector<Observation> out;
    std::map<int, Cube> frames;  // each frame read once, however many panels it shows
    for (const PanelSpec& panel : panels.panels) {
        const FlightFrame& frame = frameById(flight, panel.frameId, panels, panel);
        auto it = frames.find(frame.id);
        if (it == frames.end())
            it = frames.emplace(frame.id, readFlightFrameCube(flight, frame, sessions)).first;
        const Cube& cube = it->second;
        Observation o;
        o.where = "panel \"" + panel.name + "\" (frame " + std::to_string(frame.id) + ")";
        o.integrationMs = frame.integrationMs;
        PanelMean mean;
        try {
            mean = panelMean(cube, panel.rect);
        } catch (const Error& e) {
            throwFileError(panels.file.empty() ? fs::path(flightFrameOrigin(flight, frame)) : panels.file,
                           o.where + ": " + e.what());
        }
        o.report.name = panel.name;
        o.report.frameId = frame.id;
        o.report.pixels = mean.pixels;
        o.report.saturatedPixels = mean.saturatedPixels;
        o.report.meanDn = std::move(mean.meanDn);
        o.report.reflectance = panelReflectanceOnBands(panel, panels, cube.metadata().wavelengthsNm,
                                                       cube.metadata().fwhmNm, cube.bands());
        out.push_back(std::move(o));
    }
    return out;
}

Observation observeWhiteCube(const Flight& flight, const CalibrationInputs& inputs) {
    const Cube cube = readReferenceCube(inputs.whiteCube, flight, "white-reference cube");
    Observation o;
    o.where = "the white-reference cube " + inputs.whiteCube.filename().string();
    o.integrationMs = inputs.whiteIntegrationMs;
    PanelMean mean;
    try {
        mean = cubeMean(cube);
    } catch (const Error& e) {
        throwFileError(inputs.whiteCube, e.what());
    }
    o.report.name = "white reference";
    o.report.pixels = mean.pixels;
    o.report.saturatedPixels = mean.saturatedPixels;
    o.report.meanDn = std::move(mean.meanDn);
    PanelSpec spec;
    spec.name = o.report.name;
    if (inputs.whiteReflectanceFile.empty())
        spec.reflectance = inputs.whiteReflectance;
    else
        spec.reflectanceFile = inputs.whiteReflectanceFile;
    o.report.reflectance = panelReflectanceOnBands(spec, PanelsFile{}, cube.metadata().wavelengthsNm,
                                                   cube.metadata().fwhmNm, cube.bands());
    return o;
}

// The light of every frame with panels other than the reference's, relative to the reference: per band the
// mean over its panels of (calibrated reflectance - offset) / (known reflectance - offset), with the
// reference's own light (1) as a sample too. Empty when no later frame shows a panel.
std::vector<IlluminationSample> measureLight(const Flight& flight, const RadiometricCalibration& c,
                                             const std::vector<const Observation*>& reference,
                                             const std::vector<const Observation*>& later,
                                             std::vector<std::string>& warnings) {
    std::vector<IlluminationSample> samples;
    if (later.empty()) return samples;
    const int bands = c.bands();
    if (reference.front()->report.frameId >= 0) {
        const FlightFrame& frame = *flight.findFrame(reference.front()->report.frameId);
        samples.push_back({frame.id, frame.timeUtcMs, std::vector<double>(bands, 1.0)});
    }
    std::map<int, std::vector<const Observation*>> byFrame;
    for (const Observation* o : later) byFrame[o->report.frameId].push_back(o);
    for (const auto& entry : byFrame) {
        const FlightFrame& frame = *flight.findFrame(entry.first);
        IlluminationSample sample{frame.id, frame.timeUtcMs, std::vector<double>(bands, 0.0)};
        for (const Observation* o : entry.second) {
            std::vector<int> dark;
            for (int b = 0; b < bands; ++b) {
                const double measured = c.reflectance(b, o->report.meanDn[b], o->integrationMs) - c.offset[b];
                const double expected = o->report.reflectance[b] - c.offset[b];
                if (!(measured > 0) || !(expected > 0)) dark.push_back(b);
                sample.relative[b] += measured / expected / entry.second.size();
            }
            if (!dark.empty())
                throw Error(o->where + ": the panel is at or below the dark level in " + bandList(dark) +
                            ", so the light there cannot be measured");
        }
        double mean = 0;
        for (double v : sample.relative) mean += v / bands;
        if (std::abs(mean - 1) > 0.1)
            warnings.push_back("frame " + std::to_string(frame.id) + ": the light is " +
                               QString::number(mean, 'f', 2).toStdString() + " of the reference's" +
                               (mean < 1 ? " (a cloud?)" : "") +
                               "; frames nearest to it in time are corrected by it");
        samples.push_back(std::move(sample));
    }
    std::sort(samples.begin(), samples.end(), [](const IlluminationSample& a, const IlluminationSample& b) {
        return a.timeUtcMs < b.timeUtcMs;
    });
    return samples;
}

}  // namespace

CalibrationBuild buildCalibration(const Flight& flight, const CalibrationInputs& inputs) {
    if (inputs.whiteCube.empty() && inputs.panels.panels.empty())
        throw Error("a calibration needs a white-reference cube or at least one panel in the frames");
    if (!(inputs.whiteReflectance > 0 && inputs.whiteReflectance <= 1.5))
        throw Error("the white panel's reflectance " + json::number(inputs.whiteReflectance) +
                    " is not a fraction in (0, 1.5] (a percentage? 99 % is 0.99)");
    CalibrationBuild build;
    const int bands = flight.camera.bands;

    std::vector<double> darkDn(bands, 0.0);
    std::string source;
    if (!inputs.darkCube.empty()) {
        const Cube dark = readReferenceCube(inputs.darkCube, flight, "dark cube");
        if (dark.width() != flight.camera.widthPx || dark.height() != flight.camera.heightPx)
            build.warnings.push_back(inputs.darkCube.string() + ": the dark cube is " +
                                     sizeText(dark.width(), dark.height()) + ", the frames " +
                                     sizeText(flight.camera.widthPx, flight.camera.heightPx) +
                                     " (another binning or camera?); its per-band mean is used");
        try {
            darkDn = darkReference(dark);
        } catch (const Error& e) {
            throwFileError(inputs.darkCube, e.what());
        }
        source = "dark " + inputs.darkCube.filename().string();
    }

    std::vector<Observation> observations;
    if (!inputs.whiteCube.empty()) observations.push_back(observeWhiteCube(flight, inputs));
    for (Observation& o : observePanels(flight, inputs.panels, inputs.sessionFrames.get()))
        observations.push_back(std::move(o));
    for (const Observation& o : observations) noteSaturation(o, build.warnings);

    // One reference exposure for all: the first observation's; every other is scaled to it.
    const std::size_t timed = std::count_if(observations.begin(), observations.end(),
                                            [](const Observation& o) { return o.integrationMs.has_value(); });
    std::optional<double> referenceMs;
    if (timed == observations.size()) {
        referenceMs = observations.front().integrationMs;
    } else if (timed > 0) {
        const auto untimed = std::find_if(observations.begin(), observations.end(),
                                          [](const Observation& o) { return !o.integrationMs; });
        throw Error(untimed->where +
                    " has no exposure time while other references do (give the white cube's " +
                    "integration time)");
    }
    const bool framesTimed = std::any_of(flight.frames.begin(), flight.frames.end(),
                                         [](const FlightFrame& f) { return f.integrationMs.has_value(); });
    if (!referenceMs && framesTimed)
        build.warnings.push_back(
            "the frames have exposure times but the references have none: frames are not "
            "scaled by exposure");
    if (referenceMs)
        for (const FlightFrame& frame : flight.frames)
            if (!frame.integrationMs)
                throw Error(
                    "frame " + std::to_string(frame.id) +
                    " has no integrationMs, but the calibration scales frames by their exposure time");
    if (inputs.darkCube.empty())
        build.warnings.push_back("no dark reference: " +
                                 std::string(observations.size() > 1 ? "the offset takes up the dark level"
                                                                     : "the dark level is taken as 0"));

    // The reference: the white cube, else the panels of the first frame showing any. Panels of other frames
    // measure the light there (a cloud) against it.
    std::vector<const Observation*> reference, later;
    for (const Observation& o : observations) {
        const bool isReference = inputs.whiteCube.empty()
                                     ? o.report.frameId == observations.front().report.frameId
                                     : o.report.frameId < 0;
        (isReference ? reference : later).push_back(&o);
    }
    std::vector<PanelObservation> fitted;
    for (const Observation* o : reference) {
        PanelObservation p{o->report.name, o->report.meanDn, o->report.reflectance};
        if (referenceMs)  // counts as if taken at the reference exposure
            for (int b = 0; b < bands; ++b)
                p.meanDn[b] = darkDn[b] + (p.meanDn[b] - darkDn[b]) * (*referenceMs / *o->integrationMs);
        fitted.push_back(std::move(p));
    }
    StoredCalibration& stored = build.calibration;
    if (fitted.size() == 1) {
        stored.method = CalibrationMethod::WhiteReference;
        try {
            stored.calibration =
                whiteReferenceCalibration(darkDn, fitted[0].meanDn, fitted[0].reflectance, referenceMs);
        } catch (const Error& e) {
            throw Error(reference[0]->where + ": " + e.what());
        }
    } else {
        stored.method = CalibrationMethod::EmpiricalLine;
        EmpiricalLineFit fit = empiricalLine(fitted, darkDn, referenceMs);
        stored.calibration = std::move(fit.calibration);
        stored.rmsResidual = std::move(fit.rmsResidual);
        std::vector<int> falling;
        for (int b = 0; b < bands; ++b)
            if (!(stored.calibration.gain[b] > 0)) falling.push_back(b);
        if (!falling.empty())
            throw Error("the panels' counts do not rise with their reflectance in " + bandList(falling) +
                        " (panels swapped, or a reflectance given wrongly?)");
    }
    stored.calibration.illumination =
        measureLight(flight, stored.calibration, reference, later, build.warnings);
    for (Observation& o : observations)
        o.report.reference = std::find(reference.begin(), reference.end(), &o) != reference.end();

    std::string references;
    for (const Observation& o : observations)
        if (o.report.reference) references += (references.empty() ? "" : ", ") + o.where;
    std::string lightFrames;
    for (const Observation& o : observations)
        if (!o.report.reference &&
            lightFrames.find(" " + std::to_string(o.report.frameId) + ",") == std::string::npos)
            lightFrames += " " + std::to_string(o.report.frameId) + ",";
    if (!lightFrames.empty())
        references +=
            "; light measured on the panels of frame" + lightFrames.substr(0, lightFrames.size() - 1);
    stored.source = references + (source.empty() ? "" : "; " + source);
    for (Observation& o : observations) build.panels.push_back(std::move(o.report));
    return build;
}

Flight withCalibration(Flight flight, StoredCalibration calibration) {
    flight.radiometry.cubeValues = CubeValues::RawCounts;
    flight.radiometry.reflectanceBy.clear();
    flight.radiometry.calibration = std::move(calibration);
    return flight;
}

}  // namespace spectramap
