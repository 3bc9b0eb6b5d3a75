// The fake Cuvis C API: in-memory handles over JSON "session files" (see fakecuvis_control.h).
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cube/cubereader.h"
#include "cuvis.h"
#include "fakecuvis_control.h"

namespace {

namespace fs = std::filesystem;

struct FakeFrame {
    bool dropped = false;
    bool storedCube = true;
    fs::path cube;
    int constantValue = -1;  // reference sessions
    bool hasGps = false;
    CUVIS_GPS gps{};
    CUVIS_TIMESTAMP captureTimeMs = 0;
    double distanceMm = -1;
    double integrationMs = 0;
    CUVIS_PROCESSING_MODE processingMode = Cube_Raw;  // of the stored cube: the session's
};

struct FakeSession {
    std::string path;
    std::vector<FakeFrame> frames;
    double fps = 0;
    std::vector<int> timeoutsBefore;
};

struct FakeMesu {
    int frameId = 0;
    std::uint32_t width = 0, height = 0;
    std::uint16_t channels = 0;
    std::vector<std::uint16_t> raw;  // 12-bit
    std::vector<std::uint8_t> cubeBytes;
    CUVIS_IMBUFFER_FORMAT cubeFormat = imbuffer_format_uint16;
    bool hasCube = false;
    std::vector<std::uint32_t> wavelengths;
    bool hasGps = false;
    CUVIS_GPS gps{};
    CUVIS_MESU_METADATA meta{};
};

struct FakeAcq {
    std::shared_ptr<FakeSession> session;
    std::size_t next = 0;
    std::vector<int> pendingTimeouts;
    bool online = true;
};

struct FakeProc {
    std::map<int, std::shared_ptr<FakeMesu>> references;  // by CUVIS_REFERENCE_TYPE
    CUVIS_PROC_ARGS args{Cube_Raw, 0};
};

struct State {
    int nextHandle = 1;
    std::string lastError;
    int initCalls = 0;
    std::map<int, std::shared_ptr<FakeSession>> sessions;
    std::map<int, std::shared_ptr<FakeMesu>> mesus;
    std::map<int, std::shared_ptr<FakeSession>> calibs;
    std::map<int, FakeAcq> acqs;
    std::map<int, FakeProc> procs;
    std::map<std::string, std::string> failures;
    std::string operationMode;
    double integrationMs = 0, fps = 0;
    bool continuous = false;
    int processingMode = -1;
};

State& state() {
    static State s;
    return s;
}

CUVIS_STATUS fail(const std::string& message, CUVIS_STATUS status = status_error) {
    state().lastError = message;
    return status;
}

bool scriptedFailure(const std::string& function, CUVIS_STATUS& status) {
    auto it = state().failures.find(function);
    if (it == state().failures.end()) return false;
    status = fail(it->second);
    state().failures.erase(it);
    return true;
}
#define FAKE_SCRIPTED(name)                                   \
    do {                                                      \
        CUVIS_STATUS scripted;                                \
        if (scriptedFailure(name, scripted)) return scripted; \
    } while (0)

std::shared_ptr<FakeSession> readSession(const std::string& path) {
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly)) return nullptr;
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    if (json.value("fake_cuvis_session").toInt() != 1) return nullptr;
    auto session = std::make_shared<FakeSession>();
    session->path = path;
    session->fps = json.value("fps").toDouble(0);
    for (const auto& t : json.value("timeouts_before").toArray())
        session->timeoutsBefore.push_back(t.toInt());
    const fs::path folder = fs::path(path).parent_path();
    if (json.contains("value")) {
        FakeFrame f;
        f.constantValue = json.value("value").toInt();
        session->frames.push_back(f);
    }
    const QString mode = json.value("processing_mode").toString("raw");
    const CUVIS_PROCESSING_MODE processingMode = mode == "reflectance" ? Cube_Reflectance
                                                 : mode == "dark"      ? Cube_DarkSubtract
                                                 : mode == "radiance"  ? Cube_SpectralRadiance
                                                                       : Cube_Raw;
    for (const auto& v : json.value("frames").toArray()) {
        const QJsonObject o = v.toObject();
        FakeFrame f;
        f.processingMode = processingMode;
        f.dropped = o.value("dropped").toBool(false);
        f.storedCube = o.value("stored_cube").toBool(true);
        f.cube = folder / o.value("cube").toString().toStdString();
        f.captureTimeMs = static_cast<CUVIS_TIMESTAMP>(o.value("capture_time_ms").toDouble(0));
        f.distanceMm = o.value("distance_mm").toDouble(-1);
        f.integrationMs = o.value("integration_ms").toDouble(0);
        if (o.contains("gps")) {
            const QJsonObject g = o.value("gps").toObject();
            f.hasGps = true;
            f.gps.latitude = g.value("latitude").toDouble();
            f.gps.longitude = g.value("longitude").toDouble();
            f.gps.altitude = g.value("altitude").toDouble();
            f.gps.time = static_cast<CUVIS_TIMESTAMP>(g.value("time_ms").toDouble());
        }
        session->frames.push_back(f);
    }
    return session;
}

void setCubeFromRaw(FakeMesu& m) {
    m.cubeBytes.resize(m.raw.size() * 2);
    std::memcpy(m.cubeBytes.data(), m.raw.data(), m.cubeBytes.size());
    m.cubeFormat = imbuffer_format_uint16;
    m.hasCube = true;
}

int makeMesu(const FakeFrame& frame, int frameId) {
    auto m = std::make_shared<FakeMesu>();
    m->frameId = frameId;
    if (frame.constantValue >= 0) {
        m->width = m->height = 1;
        m->channels = 1;
        m->raw.assign(1, static_cast<std::uint16_t>(frame.constantValue));
    } else {
        const spectramap::Cube cube = spectramap::readCube(frame.cube);
        m->width = cube.width();
        m->height = cube.height();
        m->channels = static_cast<std::uint16_t>(cube.bands());
        m->raw.resize(cube.sampleCount());
        const std::uint8_t* dn = cube.samples<std::uint8_t>();
        for (std::size_t i = 0; i < m->raw.size(); ++i) m->raw[i] = static_cast<std::uint16_t>(dn[i] * 16);
        for (double nm : cube.metadata().wavelengthsNm)
            m->wavelengths.push_back(static_cast<std::uint32_t>(nm + 0.5));
    }
    if (frame.storedCube && frame.processingMode == Cube_Reflectance) {
        // As the SDK's reflectance: 10000 is 100 %, here the 8-bit cube's DN / 255.
        std::vector<float> v(m->raw.size());
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = 10000.0f * (m->raw[i] / 16) / 255;
        m->cubeBytes.resize(v.size() * 4);
        std::memcpy(m->cubeBytes.data(), v.data(), m->cubeBytes.size());
        m->cubeFormat = imbuffer_format_float;
        m->hasCube = true;
    } else if (frame.storedCube) {
        setCubeFromRaw(*m);
    }
    m->hasGps = frame.hasGps;
    m->gps = frame.gps;
    m->meta.capture_time = frame.captureTimeMs;
    m->meta.distance = frame.distanceMm;
    m->meta.integration_time = frame.integrationMs;
    m->meta.measurement_frame_id = static_cast<CUVIS_SIZE>(frameId);
    m->meta.processing_mode = frame.storedCube ? frame.processingMode : Cube_Raw;  // raw data only
    std::strncpy(m->meta.product_name, "Ultris X20 Plus (fake)", CUVIS_MAXBUF - 1);
    const int handle = state().nextHandle++;
    state().mesus[handle] = m;
    return handle;
}

}  // namespace

namespace fakecuvis {
int initCalls() {
    return state().initCalls;
}
int liveHandles() {
    const State& s = state();
    return static_cast<int>(s.sessions.size() + s.mesus.size() + s.calibs.size() + s.acqs.size() +
                            s.procs.size());
}
std::string lastOperationMode() {
    return state().operationMode;
}
double lastIntegrationTimeMs() {
    return state().integrationMs;
}
double lastFps() {
    return state().fps;
}
bool continuousRunning() {
    return state().continuous;
}
int lastProcessingMode() {
    return state().processingMode;
}
void failNext(const std::string& function, const std::string& message) {
    state().failures[function] = message;
}
}  // namespace fakecuvis

extern "C" {

CUVIS_STATUS cuvis_init(CUVIS_CHAR const* settings, CUVIS_INT, CUVIS_CHAR const*) {
    FAKE_SCRIPTED("cuvis_init");
    ++state().initCalls;
    if (!settings || !fs::is_directory(settings))
        return fail(std::string("settings directory not found: ") + (settings ? settings : "(null)"));
    return status_ok;
}

CUVIS_STATUS cuvis_version(CUVIS_CHAR* out) {
    std::strncpy(out, "CUBERT SDK v. 3.5.3 build: fake", CUVIS_MAXBUF - 1);
    return status_ok;
}

const CUVIS_CHAR* cuvis_get_last_error_msg(void) {
    return state().lastError.c_str();
}

CUVIS_STATUS cuvis_session_file_load(const CUVIS_CHAR* path, CUVIS_SESSION_FILE* out) {
    FAKE_SCRIPTED("cuvis_session_file_load");
    auto session = readSession(path);
    if (!session) return fail(std::string("could not open session file ") + path);
    *out = state().nextHandle++;
    state().sessions[*out] = session;
    return status_ok;
}

CUVIS_STATUS cuvis_session_file_get_size(CUVIS_SESSION_FILE sess, CUVIS_SESSION_ITEM_TYPE type,
                                         CUVIS_INT* out) {
    auto it = state().sessions.find(sess);
    if (it == state().sessions.end()) return fail("invalid session handle");
    int n = 0;
    for (const FakeFrame& f : it->second->frames)
        n += (type == session_item_type_frames || !f.dropped) ? 1 : 0;
    *out = n;
    return status_ok;
}

CUVIS_STATUS cuvis_session_file_get_mesu(CUVIS_SESSION_FILE sess, CUVIS_INT frameNo,
                                         CUVIS_SESSION_ITEM_TYPE type, CUVIS_MESU* out) {
    FAKE_SCRIPTED("cuvis_session_file_get_mesu");
    auto it = state().sessions.find(sess);
    if (it == state().sessions.end()) return fail("invalid session handle");
    std::vector<int> indices;
    for (int i = 0; i < static_cast<int>(it->second->frames.size()); ++i)
        if (type == session_item_type_frames || !it->second->frames[i].dropped) indices.push_back(i);
    if (frameNo < 0 || frameNo >= static_cast<int>(indices.size())) return fail("frame index out of range");
    const FakeFrame& frame = it->second->frames[indices[frameNo]];
    if (frame.dropped) return fail("frame was dropped during recording", status_no_measurement);
    *out = makeMesu(frame, indices[frameNo]);
    return status_ok;
}

CUVIS_STATUS cuvis_session_file_get_fps(CUVIS_SESSION_FILE sess, double* out) {
    auto it = state().sessions.find(sess);
    if (it == state().sessions.end()) return fail("invalid session handle");
    if (it->second->fps <= 0) return fail("not recorded in internal mode", status_not_available);
    *out = it->second->fps;
    return status_ok;
}

CUVIS_STATUS cuvis_session_file_free(CUVIS_SESSION_FILE* io) {
    state().sessions.erase(*io);
    *io = 0;
    return status_ok;
}

CUVIS_STATUS cuvis_measurement_get_data_image(CUVIS_MESU mesu, const CUVIS_CHAR* key, CUVIS_IMBUFFER* out) {
    auto it = state().mesus.find(mesu);
    if (it == state().mesus.end()) return fail("invalid measurement handle");
    const FakeMesu& m = *it->second;
    if (std::string(key) != CUVIS_MESU_CUBE_KEY || !m.hasCube)
        return fail("no such image", status_not_available);
    out->raw = m.cubeBytes.data();
    out->bytes = m.cubeFormat == imbuffer_format_float ? 4 : 2;
    out->length = 0;  // the header's comments disagree on its meaning: callers must not rely on it
    out->width = m.width;
    out->height = m.height;
    out->channels = m.channels;
    out->format = m.cubeFormat;
    out->wavelength = m.wavelengths.empty() ? nullptr : m.wavelengths.data();
    return status_ok;
}

CUVIS_STATUS cuvis_measurement_get_data_gps(CUVIS_MESU mesu, const CUVIS_CHAR*, CUVIS_GPS* out) {
    auto it = state().mesus.find(mesu);
    if (it == state().mesus.end()) return fail("invalid measurement handle");
    if (!it->second->hasGps) return fail("no GPS data", status_not_available);
    *out = it->second->gps;
    return status_ok;
}

CUVIS_STATUS cuvis_measurement_get_metadata(CUVIS_MESU mesu, CUVIS_MESU_METADATA* out) {
    auto it = state().mesus.find(mesu);
    if (it == state().mesus.end()) return fail("invalid measurement handle");
    *out = it->second->meta;
    return status_ok;
}

CUVIS_STATUS cuvis_measurement_free(CUVIS_MESU* io) {
    state().mesus.erase(*io);
    *io = 0;
    return status_ok;
}

CUVIS_STATUS cuvis_calib_create_from_path(const CUVIS_CHAR* dir, CUVIS_CALIB* out) {
    FAKE_SCRIPTED("cuvis_calib_create_from_path");
    auto session = readSession((fs::path(dir) / "fake_camera.json").string());
    if (!session) return fail(std::string("no factory calibration in ") + dir);
    *out = state().nextHandle++;
    state().calibs[*out] = session;
    return status_ok;
}

CUVIS_STATUS cuvis_calib_free(CUVIS_CALIB* io) {
    state().calibs.erase(*io);
    *io = 0;
    return status_ok;
}

static CUVIS_STATUS makeAcq(std::shared_ptr<FakeSession> session, CUVIS_ACQ_CONT* out) {
    FakeAcq acq;
    acq.session = std::move(session);
    acq.pendingTimeouts = acq.session->timeoutsBefore;
    *out = state().nextHandle++;
    state().acqs[*out] = acq;
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_create_from_calib(CUVIS_CALIB calib, CUVIS_ACQ_CONT* out) {
    FAKE_SCRIPTED("cuvis_acq_cont_create_from_calib");
    auto it = state().calibs.find(calib);
    if (it == state().calibs.end()) return fail("invalid calibration handle");
    return makeAcq(it->second, out);
}

CUVIS_STATUS cuvis_acq_cont_create_from_session_file(CUVIS_SESSION_FILE sess, CUVIS_INT simulate,
                                                     CUVIS_ACQ_CONT* out) {
    auto it = state().sessions.find(sess);
    if (it == state().sessions.end()) return fail("invalid session handle");
    if (simulate != 1) return fail("only simulation is supported from a session");
    return makeAcq(it->second, out);
}

CUVIS_STATUS cuvis_acq_cont_get_state(CUVIS_ACQ_CONT acq, CUVIS_HARDWARE_STATE* out) {
    FAKE_SCRIPTED("cuvis_acq_cont_get_state");
    if (!state().acqs.count(acq)) return fail("invalid acquisition handle");
    *out = hardware_state_online;
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_operation_mode_set(CUVIS_ACQ_CONT acq, CUVIS_OPERATION_MODE mode) {
    if (!state().acqs.count(acq)) return fail("invalid acquisition handle");
    state().operationMode = mode == OperationMode_Software   ? "software"
                            : mode == OperationMode_Internal ? "internal"
                            : mode == OperationMode_External ? "external"
                                                             : "undefined";
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_integration_time_set(CUVIS_ACQ_CONT acq, double ms) {
    FAKE_SCRIPTED("cuvis_acq_cont_integration_time_set");
    if (!state().acqs.count(acq)) return fail("invalid acquisition handle");
    if (!(ms > 0)) return fail("integration time out of range");
    state().integrationMs = ms;
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_fps_set(CUVIS_ACQ_CONT acq, double fps) {
    if (!state().acqs.count(acq)) return fail("invalid acquisition handle");
    state().fps = fps;
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_continuous_set(CUVIS_ACQ_CONT acq, CUVIS_INT on) {
    if (!state().acqs.count(acq)) return fail("invalid acquisition handle");
    state().continuous = on != 0;
    return status_ok;
}

static CUVIS_STATUS nextLive(CUVIS_ACQ_CONT acqHandle, CUVIS_MESU* out, CUVIS_STATUS timeoutStatus) {
    auto it = state().acqs.find(acqHandle);
    if (it == state().acqs.end()) return fail("invalid acquisition handle");
    FakeAcq& acq = it->second;
    auto& frames = acq.session->frames;
    // A simulated camera loops over its session; dropped frames are skipped (their ids are missing).
    while (frames[acq.next % frames.size()].dropped) ++acq.next;
    const int index = static_cast<int>(acq.next % frames.size());
    auto pending =
        std::find(acq.pendingTimeouts.begin(), acq.pendingTimeouts.end(), static_cast<int>(acq.next));
    if (pending != acq.pendingTimeouts.end()) {
        acq.pendingTimeouts.erase(pending);
        return fail("timeout", timeoutStatus);
    }
    *out = makeMesu(frames[index], static_cast<int>(acq.next));
    ++acq.next;
    return status_ok;
}

CUVIS_STATUS cuvis_acq_cont_capture(CUVIS_ACQ_CONT acq, CUVIS_MESU* out, CUVIS_INT) {
    if (state().operationMode != "software") return fail("capture needs software trigger mode");
    return nextLive(acq, out, status_timeout);
}

CUVIS_STATUS cuvis_acq_cont_get_next_measurement(CUVIS_ACQ_CONT acq, CUVIS_MESU* out, CUVIS_INT) {
    FAKE_SCRIPTED("cuvis_acq_cont_get_next_measurement");
    if (!state().continuous) return fail("not capturing", status_no_measurement);
    return nextLive(acq, out, status_no_measurement);
}

CUVIS_STATUS cuvis_acq_cont_free(CUVIS_ACQ_CONT* io) {
    state().acqs.erase(*io);
    *io = 0;
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_create_from_calib(CUVIS_CALIB calib, CUVIS_PROC_CONT* out) {
    if (!state().calibs.count(calib)) return fail("invalid calibration handle");
    *out = state().nextHandle++;
    state().procs[*out] = FakeProc{};
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_create_from_session_file(CUVIS_SESSION_FILE sess, CUVIS_INT,
                                                      CUVIS_PROC_CONT* out) {
    if (!state().sessions.count(sess)) return fail("invalid session handle");
    *out = state().nextHandle++;
    state().procs[*out] = FakeProc{};
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_set_reference(CUVIS_PROC_CONT proc, CUVIS_MESU mesu, CUVIS_REFERENCE_TYPE type) {
    auto p = state().procs.find(proc);
    auto m = state().mesus.find(mesu);
    if (p == state().procs.end() || m == state().mesus.end()) return fail("invalid handle");
    p->second.references[type] = m->second;
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_set_args(CUVIS_PROC_CONT proc, CUVIS_PROC_ARGS args) {
    auto p = state().procs.find(proc);
    if (p == state().procs.end()) return fail("invalid processing handle");
    p->second.args = args;
    state().processingMode = args.processing_mode;
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_apply(CUVIS_PROC_CONT proc, CUVIS_MESU mesu) {
    FAKE_SCRIPTED("cuvis_proc_cont_apply");
    auto p = state().procs.find(proc);
    auto m = state().mesus.find(mesu);
    if (p == state().procs.end() || m == state().mesus.end()) return fail("invalid handle");
    FakeMesu& out = *m->second;
    const auto& refs = p->second.references;
    auto refValue = [&](int type) { return static_cast<int>(refs.at(type)->raw.front()); };
    switch (p->second.args.processing_mode) {
        case Cube_Raw:
            setCubeFromRaw(out);
            out.meta.processing_mode = Cube_Raw;
            return status_ok;
        case Cube_DarkSubtract: {
            if (!refs.count(Reference_Dark)) return fail("processing mode needs a dark reference");
            std::vector<std::uint16_t> v(out.raw.size());
            for (std::size_t i = 0; i < v.size(); ++i)
                v[i] = static_cast<std::uint16_t>(std::max(0, out.raw[i] - refValue(Reference_Dark)));
            out.cubeBytes.resize(v.size() * 2);
            std::memcpy(out.cubeBytes.data(), v.data(), out.cubeBytes.size());
            out.cubeFormat = imbuffer_format_uint16;
            break;
        }
        case Cube_Reflectance: {
            if (!refs.count(Reference_Dark) || !refs.count(Reference_White))
                return fail("processing mode needs dark and white references");
            const int dark = refValue(Reference_Dark), span = std::max(1, refValue(Reference_White) - dark);
            std::vector<float> v(out.raw.size());
            for (std::size_t i = 0; i < v.size(); ++i) v[i] = 10000.0f * (out.raw[i] - dark) / span;
            out.cubeBytes.resize(v.size() * 4);
            std::memcpy(out.cubeBytes.data(), v.data(), out.cubeBytes.size());
            out.cubeFormat = imbuffer_format_float;
            break;
        }
        default:
            return fail("processing mode not supported by the fake");
    }
    out.hasCube = true;
    out.meta.processing_mode = p->second.args.processing_mode;
    return status_ok;
}

CUVIS_STATUS cuvis_proc_cont_free(CUVIS_PROC_CONT* io) {
    state().procs.erase(*io);
    *io = 0;
    return status_ok;
}

}  // extern "C"
