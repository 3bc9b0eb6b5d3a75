#include "source/flight.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QString>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>

#include "util/atomicfile.h"
#include "util/error.h"
#include "util/inputfile.h"
#include "util/jsonfieldreader.h"
#include "util/jsontext.h"
#include "util/text.h"
#include "util/utctime.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// ---- writing
// -------------------------------------------------------------------------------------------------

std::string jsonString(const std::string& text) {
    return json::quoted(text);
}

std::string jsonNumber(double value) {
    if (!std::isfinite(value)) throw Error("cannot write a non-finite number to a flight file");
    return json::number(value);
}

std::string jsonNumbers(const std::vector<double>& values) {
    std::string out = "[";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + jsonNumber(values[i]);
    return out + "]";
}

std::string radiometryToJson(const Radiometry& r) {
    std::string out = "{\n    \"cubeValues\": " + jsonString(cubeValuesName(r.cubeValues));
    if (!r.reflectanceBy.empty()) out += ",\n    \"reflectanceBy\": " + jsonString(r.reflectanceBy);
    if (r.calibration) {
        const StoredCalibration& s = *r.calibration;
        const RadiometricCalibration& c = s.calibration;
        out += ",\n    \"calibration\": {\n";
        out += "      \"method\": " + jsonString(calibrationMethodName(s.method));
        if (c.referenceIntegrationMs)
            out += ",\n      \"referenceIntegrationMs\": " + jsonNumber(*c.referenceIntegrationMs);
        out += ",\n      \"darkDn\": " + jsonNumbers(c.darkDn);
        out += ",\n      \"gain\": " + jsonNumbers(c.gain);
        out += ",\n      \"offset\": " + jsonNumbers(c.offset);
        if (!s.rmsResidual.empty()) out += ",\n      \"rmsResidual\": " + jsonNumbers(s.rmsResidual);
        if (!c.illumination.empty()) {
            out += ",\n      \"illumination\": [";
            for (std::size_t i = 0; i < c.illumination.size(); ++i) {
                const IlluminationSample& sample = c.illumination[i];
                out += std::string(i ? "," : "") +
                       "\n        { \"frame\": " + std::to_string(sample.frameId) +
                       ", \"timeUtc\": " + jsonString(formatUtcTime(sample.timeUtcMs)) +
                       ", \"relative\": " + jsonNumbers(sample.relative) + " }";
            }
            out += "\n      ]";
        }
        if (!s.source.empty()) out += ",\n      \"source\": " + jsonString(s.source);
        out += "\n    }";
    }
    return out + "\n  }";
}

std::string importRecordToJson(const FlightImportRecord& r) {
    std::string out = "{\n    \"log\": " + jsonString(r.logPath);
    out += ",\n    \"logFormat\": " + jsonString(r.logFormat);
    out += ",\n    \"timeOffsetS\": " + jsonNumber(r.timeOffsetS);
    out += ",\n    \"timeOffsetSource\": " + jsonString(r.timeOffsetEstimated ? "estimated" : "given");
    if (r.timeOffsetEstimated) {
        out += ",\n    \"timeOffsetResidualRmsM\": " + jsonNumber(r.timeOffsetResidualRmsM);
        out += ",\n    \"timeOffsetUncertaintyS\": " + jsonNumber(r.timeOffsetUncertaintyS);
    }
    out += ",\n    \"mounting\": { \"boresightYawDeg\": " + jsonNumber(r.boresightYawDeg) +
           ", \"boresightPitchDeg\": " + jsonNumber(r.boresightPitchDeg) +
           ", \"boresightRollDeg\": " + jsonNumber(r.boresightRollDeg) +
           ", \"useGimbal\": " + (r.useGimbal ? "true" : "false") + " }";
    out += ",\n    \"heightSource\": " + jsonString(r.heightSource);
    return out + "\n  }";
}

// ---- reading
// -------------------------------------------------------------------------------------------------

// 1-based line and column of a byte offset, for JSON syntax errors.
std::string describeOffset(const QByteArray& bytes, int offset) {
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < bytes.size(); ++i) {
        if (bytes[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

Radiometry radiometryFromJson(const QJsonObject& object, const fs::path& file) {
    const JsonFieldReader field(object, file, "radiometry");
    Radiometry r;
    const std::string values = field.has("cubeValues") ? field.string("cubeValues") : "unknown";
    const auto cubeValues = cubeValuesFromName(values);
    if (!cubeValues) field.fail("cubeValues \"" + values + "\" is not raw, reflectance or unknown");
    r.cubeValues = *cubeValues;
    r.reflectanceBy = field.optionalString("reflectanceBy");
    if (field.has("calibration")) {
        const QJsonObject calibrationObject = field.object("calibration");
        const JsonFieldReader c(calibrationObject, file, "radiometry.calibration");
        StoredCalibration stored;
        const std::string method = c.string("method");
        const auto parsed = calibrationMethodFromName(method);
        if (!parsed) c.fail("method \"" + method + "\" is not white-reference or empirical-line");
        stored.method = *parsed;
        stored.calibration.referenceIntegrationMs = c.optionalNumber("referenceIntegrationMs");
        stored.calibration.darkDn = c.numbers("darkDn");
        stored.calibration.gain = c.numbers("gain");
        stored.calibration.offset = c.numbers("offset");
        if (c.has("rmsResidual")) stored.rmsResidual = c.numbers("rmsResidual");
        if (c.has("illumination")) {
            const QJsonArray samples = c.array("illumination");
            for (qsizetype i = 0; i < samples.size(); ++i) {
                const std::string where = "radiometry.calibration.illumination[" + std::to_string(i) + "]";
                if (!samples[i].isObject())
                    c.fail("illumination[" + std::to_string(i) + "] must be an object");
                const QJsonObject sampleObject = samples[i].toObject();
                const JsonFieldReader f(sampleObject, file, where);
                IlluminationSample sample;
                sample.frameId = f.integer("frame");
                const std::string time = f.string("timeUtc");
                const auto timeMs = parseUtcTime(time);
                if (!timeMs) f.fail("timeUtc \"" + time + "\" is not an ISO-8601 time with a zone");
                sample.timeUtcMs = *timeMs;
                sample.relative = f.numbers("relative");
                stored.calibration.illumination.push_back(std::move(sample));
            }
        }
        stored.source = c.optionalString("source");
        // A calibration without cubeValues can only be of raw counts.
        if (!field.has("cubeValues")) r.cubeValues = CubeValues::RawCounts;
        r.calibration = std::move(stored);
    }
    return r;
}

std::string frameName(const FlightFrame& frame) {
    return "frame " + std::to_string(frame.id);
}

constexpr const char* kOnlyPathsAccepted =
    "must be a path to a local file; GDAL virtual file systems (/vsi...) are not accepted";

void checkFov(double fovDeg, const char* key, const fs::path& file, const std::string& where) {
    if (!(fovDeg > 0 && fovDeg < 180))
        throwFileError(
            file, where + ": " + key + " " + jsonNumber(fovDeg) + " is outside 0..180 degrees (exclusive)");
}

}  // namespace

const FlightFrame* Flight::findFrame(int id) const {
    for (const FlightFrame& frame : frames)
        if (frame.id == id) return &frame;
    return nullptr;
}

fs::path Flight::resolve(const fs::path& relative) const {
    if (relative.empty() || relative.is_absolute() || file.empty()) return relative;
    return file.parent_path() / relative;
}

void validateFlight(const Flight& flight, const fs::path& sourcePath, bool checkFiles) {
    const FlightCamera& camera = flight.camera;
    auto cameraFail = [&](const std::string& problem) { throwFileError(sourcePath, "camera: " + problem); };
    if (camera.widthPx <= 0) cameraFail("widthPx must be > 0, not " + std::to_string(camera.widthPx));
    if (camera.heightPx <= 0) cameraFail("heightPx must be > 0, not " + std::to_string(camera.heightPx));
    if (camera.bands <= 0) cameraFail("bands must be > 0, not " + std::to_string(camera.bands));
    checkFov(camera.fovDeg, "fovDeg", sourcePath, "camera");
    if (camera.fovXDeg) checkFov(*camera.fovXDeg, "fovXDeg", sourcePath, "camera");
    if (camera.fovYDeg) checkFov(*camera.fovYDeg, "fovYDeg", sourcePath, "camera");

    if (isGdalVirtualPath(flight.truth))
        throwFileError(sourcePath, std::string("\"truth\" ") + kOnlyPathsAccepted);
    if (isGdalVirtualPath(flight.library))
        throwFileError(sourcePath, std::string("\"library\" ") + kOnlyPathsAccepted);
    if (isGdalVirtualPath(flight.dem))
        throwFileError(sourcePath, std::string("\"dem\" ") + kOnlyPathsAccepted);

    try {
        flight.radiometry.validate(camera.bands);
    } catch (const Error& e) {
        throwFileError(sourcePath, std::string("radiometry: ") + e.what());
    }
    const bool needsExposure =
        flight.radiometry.calibration && flight.radiometry.calibration->calibration.referenceIntegrationMs;

    std::set<int> ids;
    const FlightFrame* previous = nullptr;
    for (const FlightFrame& frame : flight.frames) {
        const std::string where = frameName(frame);
        auto fail = [&](const std::string& problem) { throwFileError(sourcePath, where + ": " + problem); };
        const FramePose& pose = frame.pose;
        if (!ids.insert(frame.id).second) fail("the id is used by an earlier frame too");
        if (frame.cube.empty()) fail("\"cube\" is empty");
        if (frame.sessionFrame && *frame.sessionFrame < 0)
            fail("sessionFrame must be >= 0 (a measurement of the session), not " +
                 std::to_string(*frame.sessionFrame));
        if (frame.sessionFrame && frame.cube.extension() != kSessionFileSuffix)
            fail("has a sessionFrame, but its cube " + frame.cube.generic_string() +
                 " is not a session file (" + kSessionFileSuffix + ")");
        if (!frame.sessionFrame && frame.cube.extension() == kSessionFileSuffix)
            fail("its cube " + frame.cube.generic_string() +
                 " is a session file: give the measurement as \"sessionFrame\"");
        if (!(pose.latitudeDeg >= -90 && pose.latitudeDeg <= 90))
            fail("latitudeDeg " + jsonNumber(pose.latitudeDeg) + " is outside [-90, 90]");
        if (!(pose.longitudeDeg >= -180 && pose.longitudeDeg <= 180))
            fail("longitudeDeg " + jsonNumber(pose.longitudeDeg) + " is outside [-180, 180]");
        if (!std::isfinite(pose.altitudeM)) fail("altitudeM is not a finite number");
        if (!(pose.heightAglM > 0))
            fail("heightAglM must be > 0 (height above the ground), not " + jsonNumber(pose.heightAglM));
        if (!std::isfinite(pose.headingDeg)) fail("headingDeg is not a finite number");
        if (!std::isfinite(pose.pitchDeg) || !std::isfinite(pose.rollDeg))
            fail("pitchDeg or rollDeg is not a finite number");
        checkFov(pose.fovDeg, "fovDeg", sourcePath, where);
        if (frame.integrationMs && !(*frame.integrationMs > 0 && std::isfinite(*frame.integrationMs)))
            fail("integrationMs must be > 0 milliseconds, not " + jsonNumber(*frame.integrationMs));
        if (needsExposure && !frame.integrationMs)
            fail("has no integrationMs, but the calibration scales frames by their exposure time");
        if (previous && frame.timeUtcMs < previous->timeUtcMs)
            fail("taken at " + formatUtcTime(frame.timeUtcMs) + ", before " + frameName(*previous) + " (" +
                 formatUtcTime(previous->timeUtcMs) + "): frames must be in time order");
        if (isGdalVirtualPath(frame.cube)) fail(std::string("\"cube\" ") + kOnlyPathsAccepted);
        if (checkFiles) {
            const fs::path cube = flight.resolve(frame.cube);
            bool present = false;
            try {
                present = regularFileIfPresent(cube);
            } catch (const Error& e) {
                fail(e.what());  // a FIFO or a folder where the cube should be
            }
            if (!present)
                fail("cube file " + frame.cube.generic_string() + " does not exist (looked for " +
                     cube.string() + ")");
        }
        previous = &frame;
    }
}

int flightSchemaVersionNeeded(const Flight& flight) {
    if (!flight.radiometry.empty() || !flight.camera.bandSelection.empty() || !flight.dem.empty()) return 2;
    if (flight.importRecord) return 2;
    for (const FlightFrame& frame : flight.frames)
        if (frame.integrationMs || frame.sessionFrame || frame.pose.pitchDeg != 0 || frame.pose.rollDeg != 0)
            return 2;
    return 1;
}

std::string flightToJson(const Flight& flight) {
    const FlightCamera& camera = flight.camera;
    std::string out = "{\n";
    out += "  \"format\": " + jsonString(kFlightFormatName) + ",\n";
    out += "  \"version\": " + std::to_string(flightSchemaVersionNeeded(flight)) + ",\n";
    out += "  \"name\": " + jsonString(flight.name) + ",\n";
    out += "  \"camera\": {\n";
    out += "    \"model\": " + jsonString(camera.model) + ",\n";
    out += "    \"widthPx\": " + std::to_string(camera.widthPx) + ",\n";
    out += "    \"heightPx\": " + std::to_string(camera.heightPx) + ",\n";
    out += "    \"bands\": " + std::to_string(camera.bands) + ",\n";
    out += "    \"fovDeg\": " + jsonNumber(camera.fovDeg);
    if (camera.fovXDeg) out += ",\n    \"fovXDeg\": " + jsonNumber(*camera.fovXDeg);
    if (camera.fovYDeg) out += ",\n    \"fovYDeg\": " + jsonNumber(*camera.fovYDeg);
    const BandSelection& selection = camera.bandSelection;
    if (!selection.excludeNm.empty())
        out += ",\n    \"excludeNm\": " + jsonString(nmRangesText(selection.excludeNm));
    if (!selection.useBands.empty())
        out += ",\n    \"useBands\": " + jsonString(bandRangesText(selection.useBands));
    out += "\n  },\n";
    out += "  \"frames\": [";
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        const FlightFrame& frame = flight.frames[i];
        const FramePose& pose = frame.pose;
        out += i == 0 ? "\n" : ",\n";
        out += "    {\n";
        out += "      \"id\": " + std::to_string(frame.id) + ",\n";
        out += "      \"cube\": " + jsonString(frame.cube.generic_string()) + ",\n";
        if (frame.sessionFrame)
            out += "      \"sessionFrame\": " + std::to_string(*frame.sessionFrame) + ",\n";
        out += "      \"timeUtc\": " + jsonString(formatUtcTime(frame.timeUtcMs)) + ",\n";
        out += "      \"latitudeDeg\": " + jsonNumber(pose.latitudeDeg) + ",\n";
        out += "      \"longitudeDeg\": " + jsonNumber(pose.longitudeDeg) + ",\n";
        out += "      \"altitudeM\": " + jsonNumber(pose.altitudeM) + ",\n";
        out += "      \"heightAglM\": " + jsonNumber(pose.heightAglM) + ",\n";
        out += "      \"headingDeg\": " + jsonNumber(pose.headingDeg) + ",\n";
        out += "      \"fovDeg\": " + jsonNumber(pose.fovDeg);
        if (frame.integrationMs) out += ",\n      \"integrationMs\": " + jsonNumber(*frame.integrationMs);
        if (pose.pitchDeg != 0 || pose.rollDeg != 0)
            out += ",\n      \"pitchDeg\": " + jsonNumber(pose.pitchDeg) +
                   ",\n      \"rollDeg\": " + jsonNumber(pose.rollDeg);
        out += "\n";
        out += "    }";
    }
    out += flight.frames.empty() ? "]" : "\n  ]";
    if (!flight.truth.empty()) out += ",\n  \"truth\": " + jsonString(flight.truth.generic_string());
    if (!flight.library.empty()) out += ",\n  \"library\": " + jsonString(flight.library.generic_string());
    if (!flight.dem.empty()) out += ",\n  \"dem\": " + jsonString(flight.dem.generic_string());
    if (!flight.radiometry.empty()) out += ",\n  \"radiometry\": " + radiometryToJson(flight.radiometry);
    if (flight.importRecord) out += ",\n  \"import\": " + importRecordToJson(*flight.importRecord);
    out += "\n}\n";
    return out;
}

Flight flightFromJson(const std::string& json, const fs::path& sourcePath) {
    const QByteArray bytes = QByteArray::fromStdString(json);
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        throwFileError(sourcePath, "not valid JSON (" + parseError.errorString().toStdString() + " at " +
                                       describeOffset(bytes, parseError.offset) + ")");
    if (!document.isObject()) throwFileError(sourcePath, "a flight file must hold a JSON object");
    const QJsonObject root = document.object();
    const JsonFieldReader top(root, sourcePath, "");

    if (!top.has("format") || !root.value("format").isString() ||
        root.value("format").toString() != QLatin1String(kFlightFormatName))
        top.fail(std::string("not a flight file (\"format\" must be \"") + kFlightFormatName + "\")");
    const int version = top.integer("version");
    if (version > kFlightSchemaVersion)
        top.fail("flight format version " + std::to_string(version) +
                 " was written by a newer Spectramap; this one reads up to version " +
                 std::to_string(kFlightSchemaVersion));
    if (version < 1) top.fail("flight format version " + std::to_string(version) + " is not valid");

    Flight flight;
    flight.file = sourcePath;
    flight.name = top.optionalString("name");
    flight.truth = top.optionalString("truth");
    flight.library = top.optionalString("library");

    const QJsonObject cameraObject = top.object("camera");
    const JsonFieldReader camera(cameraObject, sourcePath, "camera");
    flight.camera.model = camera.optionalString("model");
    flight.camera.widthPx = camera.integer("widthPx");
    flight.camera.heightPx = camera.integer("heightPx");
    flight.camera.bands = camera.integer("bands");
    flight.camera.fovDeg = camera.number("fovDeg");
    flight.camera.fovXDeg = camera.optionalNumber("fovXDeg");
    flight.camera.fovYDeg = camera.optionalNumber("fovYDeg");
    if (version >= 2) {
        // As the command line reads them; a list that does not parse names the field.
        const auto rangesOf = [&](const char* key, auto parse) {
            const std::string text = trimmed(camera.optionalString(key));
            try {
                return text.empty() ? decltype(parse(text)){} : parse(text);
            } catch (const Error& e) {
                camera.fail(std::string("\"") + key + "\": " + e.what());
            }
        };
        flight.camera.bandSelection.excludeNm = rangesOf("excludeNm", parseNmRanges);
        flight.camera.bandSelection.useBands = rangesOf("useBands", parseBandRanges);
    }

    const QJsonArray frames = top.array("frames");
    flight.frames.reserve(frames.size());
    for (qsizetype i = 0; i < frames.size(); ++i) {
        const std::string index = "frames[" + std::to_string(i) + "]";
        if (!frames[i].isObject()) top.fail(index + " must be an object");
        const QJsonObject frameObject = frames[i].toObject();
        FlightFrame frame;
        frame.id = JsonFieldReader(frameObject, sourcePath, index).integer("id");
        // From here on errors name the frame by its id, which is what the user sees elsewhere.
        const JsonFieldReader field(frameObject, sourcePath, frameName(frame));
        frame.cube = field.string("cube");
        const std::string time = field.string("timeUtc");
        const auto timeMs = parseUtcTime(time);
        if (!timeMs)
            field.fail("timeUtc \"" + time +
                       "\" is not an ISO-8601 time with a zone (e.g. 2024-04-18T16:30:00Z)");
        frame.timeUtcMs = *timeMs;
        frame.pose.latitudeDeg = field.number("latitudeDeg");
        frame.pose.longitudeDeg = field.number("longitudeDeg");
        frame.pose.altitudeM = field.number("altitudeM");
        frame.pose.heightAglM = field.number("heightAglM");
        frame.pose.headingDeg = field.number("headingDeg");
        frame.pose.fovDeg = field.optionalNumber("fovDeg").value_or(flight.camera.fovDeg);
        if (version >= 2) {
            frame.integrationMs = field.optionalNumber("integrationMs");
            if (frameObject.contains("sessionFrame")) frame.sessionFrame = field.integer("sessionFrame");
            frame.pose.pitchDeg = field.optionalNumber("pitchDeg").value_or(0);
            frame.pose.rollDeg = field.optionalNumber("rollDeg").value_or(0);
        }
        flight.frames.push_back(std::move(frame));
    }
    // Version 1 had no radiometry: a key of that name there is someone else's and ignored, as unknown keys
    // are.
    if (version >= 2) flight.dem = top.optionalString("dem");
    if (version >= 2 && top.has("radiometry"))
        flight.radiometry = radiometryFromJson(top.object("radiometry"), sourcePath);
    validateFlight(flight, sourcePath, false);
    return flight;
}

Flight loadFlight(const fs::path& path) {
    std::error_code ec;
    fs::path file = path;
    if (!isGdalVirtualPath(path) && fs::is_directory(path, ec)) {
        file = path / kFlightFileName;
        if (!regularFileIfPresent(file))
            throwFileError(path, std::string("the folder has no ") + kFlightFileName);
    } else if (!regularFileIfPresent(path)) {
        throwFileError(path, "the flight file does not exist");
    }
    // Read by its native path: a QString would turn a file name that is not UTF-8 into another name.
    Flight flight = flightFromJson(readUserFile(file), file);
    validateFlight(flight, file, true);
    return flight;
}

void saveFlight(const Flight& flight, const fs::path& path) {
    validateFlight(flight, path, false);
    writeFileAtomically(path, flightToJson(flight));
}

}  // namespace spectramap
