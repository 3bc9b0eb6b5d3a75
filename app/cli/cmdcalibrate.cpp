// spectramap-cli calibrate --flight F (--white-cube W [--white-reflectance R | --white-spectrum FILE]
//                          [--white-integration-ms T] | --panel FRAME:X,Y,W,H=REFL ... | --panels P.json)
//                          [--dark D] --out F2.json [--write-cubes DIR] [--json]
// Builds the flight's radiometric calibration (source/flightcalibration.h) and writes the flight with it
// (schema version 2); --write-cubes also writes reflectance cubes and a flight of them.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>
#include <cstdio>
#include <limits>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "pipeline/pluginsessionframes.h"
#include "plugin/pluginregistry.h"
#include "runfiles.h"
#include "source/flightcalibration.h"
#include "source/flightframecube.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap::cli {

namespace {

constexpr double kWrittenReflectanceScale = 10000;  // int16 cubes, as many reflectance products

// "FRAME:X,Y,W,H=REFL": REFL a fraction or a spectrum file.
bool parsePanelOption(const QString& text, int index, PanelSpec& panel) {
    static const QRegularExpression pattern(
        R"(^\s*(-?\d+)\s*:\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)\s*=\s*(.+)$)");
    const QRegularExpressionMatch m = pattern.match(text);
    if (!m.hasMatch()) return false;
    panel.name = "panel " + std::to_string(index + 1);
    panel.frameId = m.captured(1).toInt();
    panel.rect = {m.captured(2).toInt(), m.captured(3).toInt(), m.captured(4).toInt(), m.captured(5).toInt()};
    bool isNumber = false;
    const double value = m.captured(6).trimmed().toDouble(&isNumber);
    if (isNumber)
        panel.reflectance = value;
    else
        panel.reflectanceFile = pathArgument(m.captured(6).trimmed());
    return panel.rect.width > 0 && panel.rect.height > 0 && (!isNumber || (value > 0 && value <= 1.5));
}

// A path of `flight` as written in a flight file at `outFile`: absolute stays, relative is re-based.
fs::path rebased(const Flight& flight, const fs::path& path, const fs::path& outFile) {
    if (path.empty() || path.is_absolute()) return path;
    const fs::path target = fs::absolute(flight.resolve(path)).lexically_normal();
    const fs::path folder = fs::absolute(outFile).parent_path().lexically_normal();
    const fs::path relative = target.lexically_relative(folder);
    return relative.empty() ? target : relative;
}

Flight rebasedFlight(Flight flight, const fs::path& outFile) {
    for (FlightFrame& frame : flight.frames) frame.cube = rebased(flight, frame.cube, outFile);
    for (fs::path* path : {&flight.truth, &flight.library, &flight.dem})
        *path = rebased(flight, *path, outFile);
    flight.file = outFile;
    return flight;
}

// The name a frame's reflectance cube is written under: its cube's, or for a frame of a camera session the
// session's and its measurement ("flight_012"), since every frame of a session shares one file.
std::string writtenCubeStem(const FlightFrame& frame) {
    std::string stem = frame.cube.stem().string();
    if (frame.sessionFrame) {
        char index[16];
        std::snprintf(index, sizeof index, "_%03d", *frame.sessionFrame);
        stem += index;
    }
    return stem + "_reflectance";
}

// The band centres of the flight's frames, for the table: from the first frame's header, or from its cube
// when it lives in a session.
std::vector<double> flightWavelengthsNm(const Flight& flight, SessionFrameReader* sessions) {
    if (flight.frames.empty()) return {};
    const FlightFrame& first = flight.frames.front();
    if (!first.sessionFrame) return readCubeInfo(flight.cubePath(first)).metadata.wavelengthsNm;
    return readFlightFrameCube(flight, first, sessions).metadata().wavelengthsNm;
}

// Reflectance x 10000 as int16 (negative noise kept), with the header saying so.
Cube reflectanceCube(const Cube& reflectance) {
    Cube out(reflectance.height(), reflectance.width(), reflectance.bands(), SampleType::Int16, false);
    out.metadata() = reflectance.metadata();
    out.metadata().sourceFields.clear();
    out.metadata().sourceFields["data units"] = "Reflectance";
    out.metadata().sourceFields["reflectance scale factor"] = "10000";
    out.metadata().dataIgnoreValue = std::numeric_limits<std::int16_t>::min();
    const float* in = reflectance.samples<float>();
    std::int16_t* dst = out.samples<std::int16_t>();
    for (std::size_t i = 0; i < reflectance.sampleCount(); ++i) {
        const float v = in[i];
        dst[i] = std::isfinite(v) ? static_cast<std::int16_t>(std::lround(
                                        std::clamp(v * kWrittenReflectanceScale, -32767.0, 32767.0)))
                                  : std::numeric_limits<std::int16_t>::min();
    }
    return out;
}

QJsonArray jsonNumbers(const std::vector<double>& values) {
    QJsonArray out;
    for (double v : values) out.append(v);
    return out;
}

void printText(const CalibrationBuild& build, const std::vector<double>& wavelengths) {
    const StoredCalibration& s = build.calibration;
    const RadiometricCalibration& c = s.calibration;
    std::printf("calibration: %s from %s\n", calibrationMethodName(s.method), s.source.c_str());
    if (c.referenceIntegrationMs)
        std::printf("reference exposure: %g ms (each frame scaled by its own integrationMs)\n",
                    *c.referenceIntegrationMs);
    for (const PanelReport& p : build.panels)
        std::printf("  %-18s %-10s %6d px (%d saturated left out)\n", p.name.c_str(),
                    p.frameId < 0 ? "cube" : ("frame " + std::to_string(p.frameId)).c_str(), p.pixels,
                    p.saturatedPixels);
    std::printf("%5s %10s %9s %12s %10s%s\n", "band", "nm", "dark_dn", "gain", "offset",
                s.rmsResidual.empty() ? "" : "  rms_residual");
    for (int b = 0; b < c.bands(); ++b) {
        std::printf("%5d %10s %9.3f %12.6g %10.5f", b,
                    static_cast<int>(wavelengths.size()) == c.bands()
                        ? QString::number(wavelengths[b], 'f', 2).toStdString().c_str()
                        : "-",
                    c.darkDn[b], c.gain[b], c.offset[b]);
        if (!s.rmsResidual.empty()) std::printf("  %12.5f", s.rmsResidual[b]);
        std::printf("\n");
    }
    if (!s.rmsResidual.empty()) {
        double worst = 0;
        for (double r : s.rmsResidual) worst = std::max(worst, r);
        std::printf("largest rms residual: %.5f reflectance\n", worst);
    }
}

QJsonObject buildToJson(const CalibrationBuild& build, const fs::path& out) {
    const StoredCalibration& s = build.calibration;
    QJsonObject json;
    json["method"] = calibrationMethodName(s.method);
    json["source"] = QString::fromStdString(s.source);
    if (s.calibration.referenceIntegrationMs)
        json["reference_integration_ms"] = *s.calibration.referenceIntegrationMs;
    QJsonArray panels;
    for (const PanelReport& p : build.panels) {
        QJsonObject panel;
        panel["name"] = QString::fromStdString(p.name);
        if (p.frameId >= 0) panel["frame"] = p.frameId;
        panel["pixels"] = p.pixels;
        panel["saturated_pixels"] = p.saturatedPixels;
        panel["mean_dn"] = jsonNumbers(p.meanDn);
        panel["reflectance"] = jsonNumbers(p.reflectance);
        panels.append(panel);
    }
    json["panels"] = panels;
    json["dark_dn"] = jsonNumbers(s.calibration.darkDn);
    json["gain"] = jsonNumbers(s.calibration.gain);
    json["offset"] = jsonNumbers(s.calibration.offset);
    if (!s.rmsResidual.empty()) json["rms_residual"] = jsonNumbers(s.rmsResidual);
    QJsonArray warnings;
    for (const std::string& w : build.warnings) warnings.append(QString::fromStdString(w));
    json["warnings"] = warnings;
    json["out"] = QString::fromStdString(out.string());
    return json;
}

}  // namespace

int runCalibrate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Calibrate a flight of raw counts to reflectance: a dark cube, a white-reference cube and/or panels "
        "of known reflectance in the frames (one: white reference; two or more: empirical line). Writes the "
        "flight with its calibration; process, live, evaluate and the workstation apply it.");
    parser.addOption({"flight", "The flight folder or its flight file (raw counts).", "path"});
    parser.addOption({"dark", "Dark cube (lens cap or the camera's dark session).", "cube"});
    parser.addOption({"white-cube", "White-reference cube recorded on a panel before the flight.", "cube"});
    parser.addOption({"white-reflectance", "The white panel's reflectance, a fraction (default 0.99).", "r"});
    parser.addOption(
        {"white-spectrum", "The white panel's reflectance spectrum (any library format).", "file"});
    parser.addOption({"white-integration-ms", "The white-reference cube's exposure time.", "ms"});
    parser.addOption({"panel",
                      "A panel in a frame: FRAME:X,Y,W,H=REFL (pixels; REFL a fraction or a "
                      "spectrum file). Repeatable.",
                      "spec"});
    parser.addOption({"panels", "A panels file (frame, rectangle and reflectance of each panel).", "file"});
    parser.addOption({"out", "The calibrated flight file to write.", "file"});
    parser.addOption({"write-cubes",
                      "Also write reflectance cubes (ENVI, int16 x 10000) into this folder; "
                      "--out then describes them.",
                      "dir"});
    parser.addOption({"json", "Print the calibration as JSON instead of text."});
    addSourceOption(parser);  // the plugin settings of a flight whose frames are in a camera session
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* name : {"flight", "out"})
        if (!requireOption(parser, name, exitCode)) return exitCode;

    CalibrationInputs inputs;
    inputs.darkCube = pathOption(parser, "dark");
    inputs.whiteCube = pathOption(parser, "white-cube");
    inputs.whiteReflectanceFile = pathOption(parser, "white-spectrum");
    if (parser.isSet("white-reflectance") &&
        !parseNumberOption(parser, "white-reflectance", inputs.whiteReflectance))
        return kExitUsage;
    if (parser.isSet("white-integration-ms")) {
        double ms = 0;
        if (!parseNumberOption(parser, "white-integration-ms", ms) || !(ms > 0)) {
            printError("--white-integration-ms wants a positive number of milliseconds");
            return kExitUsage;
        }
        inputs.whiteIntegrationMs = ms;
    }
    if ((parser.isSet("white-reflectance") || parser.isSet("white-spectrum") ||
         parser.isSet("white-integration-ms")) &&
        inputs.whiteCube.empty()) {
        printError("--white-reflectance, --white-spectrum and --white-integration-ms describe --white-cube");
        return kExitUsage;
    }
    if (parser.isSet("panels") && parser.isSet("panel")) {
        printError("give panels either in a file (--panels) or on the command line (--panel), not both");
        return kExitUsage;
    }
    if (parser.isSet("panels")) inputs.panels = loadPanelsFile(pathOption(parser, "panels"));
    const QStringList panelTexts = parser.values("panel");
    for (int i = 0; i < panelTexts.size(); ++i) {
        PanelSpec panel;
        if (!parsePanelOption(panelTexts[i], i, panel)) {
            printError(
                "--panel \"" + panelTexts[i].toStdString() +
                "\" is not FRAME:X,Y,W,H=REFL (pixels, a non-empty rectangle; REFL a fraction in (0, 1.5] "
                "or a spectrum file)");
            return kExitUsage;
        }
        inputs.panels.panels.push_back(std::move(panel));
    }
    SourceOptions sessionOptions;
    if (!parseSourceOptions(parser, sessionOptions)) return kExitUsage;
    if (inputs.whiteCube.empty() && inputs.panels.panels.empty()) {
        printError("give a white-reference cube (--white-cube) or panels (--panel, --panels)");
        return kExitUsage;
    }

    const Flight flight = loadFlight(pathOption(parser, "flight"));
    if (flight.radiometry.cubeValues == CubeValues::Reflectance)
        throwFileError(flight.file, "the cubes are reflectance already" +
                                        (flight.radiometry.reflectanceBy.empty()
                                             ? std::string()
                                             : " (" + flight.radiometry.reflectanceBy + ")") +
                                        ": there is nothing to calibrate");
    const PluginRegistry registry;
    if (hasSessionFrames(flight))
        inputs.sessionFrames = std::make_shared<PluginSessionFrames>(registry, sessionOptions);
    const fs::path out = pathOption(parser, "out");
    const fs::path cubesDir = pathOption(parser, "write-cubes");
    RunFiles files;
    addFlightInputs(files, flight);
    for (const fs::path& input : {inputs.darkCube, inputs.whiteCube, inputs.whiteReflectanceFile})
        if (!input.empty()) files.addInput(input, "a calibration input");
    if (parser.isSet("panels")) files.addInput(pathOption(parser, "panels"), "--panels");
    files.addOutput(out, "--out");
    if (!cubesDir.empty())
        for (const FlightFrame& frame : flight.frames)
            files.addOutput(cubesDir / (writtenCubeStem(frame) + ".img"), "--write-cubes", true);
    files.refuseOverlaps();

    const CalibrationBuild build = buildCalibration(flight, inputs);
    for (const std::string& warning : build.warnings) std::fprintf(stderr, "warning: %s\n", warning.c_str());
    if (flight.radiometry.calibration)
        std::fprintf(stderr, "note: the flight's earlier calibration (%s) is replaced\n",
                     calibrationMethodName(flight.radiometry.calibration->method));

    Flight calibrated = rebasedFlight(withCalibration(flight, build.calibration), out);
    if (!cubesDir.empty()) {
        fs::create_directories(cubesDir);
        const RadiometricCalibration& c = build.calibration.calibration;
        for (std::size_t i = 0; i < flight.frames.size(); ++i) {
            const FlightFrame& frame = flight.frames[i];
            const Cube raw = readFlightFrameCube(flight, frame, inputs.sessionFrames.get());
            Cube reflectance = reflectanceCube(c.apply(raw, frame.integrationMs, frame.timeUtcMs));
            const fs::path written = cubesDir / (writtenCubeStem(frame) + ".img");
            writeCubeEnvi(reflectance, written);
            calibrated.frames[i].cube =
                fs::absolute(written).lexically_relative(fs::absolute(out).parent_path());
            calibrated.frames[i].sessionFrame.reset();  // a cube file of its own now
        }
        calibrated.radiometry.cubeValues = CubeValues::Reflectance;
        calibrated.radiometry.reflectanceBy = std::string("spectramap-cli calibrate (") +
                                              calibrationMethodName(build.calibration.method) + ": " +
                                              build.calibration.source + ")";
        calibrated.radiometry.calibration.reset();
    }
    saveFlight(calibrated, out);

    if (parser.isSet("json")) {
        std::printf("%s", QJsonDocument(buildToJson(build, out)).toJson(QJsonDocument::Indented).constData());
    } else {
        printText(build, flightWavelengthsNm(flight, inputs.sessionFrames.get()));
        std::printf("wrote %s\n", out.string().c_str());
    }
    return kExitOk;
}

}  // namespace spectramap::cli
