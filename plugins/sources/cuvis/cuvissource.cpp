#include "cuvissource.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <string>

#include "cuvissettings.h"
#include "util/clock.h"
#include "util/error.h"
#include "util/fileerror.h"
#include "util/timing.h"

// The SDK header (or the tests' fake): macros, unscoped enumerators. Kept to this file.
#include <cuvis.h>

namespace spectramap::cuvis {

namespace {

// Cuvis 3.5 added i_loadReferences in the middle of proc_cont_create_from_*; calling the other form
// crashes, so the build picks it from the SDK version (SPECTRAMAP_CUVIS_API_35, set by CMake).
#ifndef SPECTRAMAP_CUVIS_API_35
#define SPECTRAMAP_CUVIS_API_35 1
#endif

[[noreturn]] void throwSdk(const std::string& what, CUVIS_STATUS status) {
    const char* message = cuvis_get_last_error_msg();  // read at once, on this thread
    throw Error("Cuvis: " + what + " failed (status " + std::to_string(static_cast<int>(status)) + ")" +
                (message && *message ? ": " + std::string(message) : std::string()));
}
void check(CUVIS_STATUS status, const std::string& what) {
    if (status != status_ok) throwSdk(what, status);  // success is 1, not 0
}

// cuvis_init once per process; a second settings folder cannot be honoured.
void initOnce(const std::filesystem::path& settingsDir) {
    static std::mutex mutex;
    static std::string initialised;
    std::lock_guard lock(mutex);
    if (!initialised.empty()) {
        if (initialised != settingsDir.string())
            throw Error("Cuvis: the SDK was already initialised with settings " + initialised +
                        " in this process; it cannot switch to " + settingsDir.string());
        return;
    }
    check(cuvis_init(settingsDir.string().c_str(), 1, nullptr), "cuvis_init(" + settingsDir.string() + ")");
    initialised = settingsDir.string();
}

// RAII for the SDK's int handles: every *_free takes a pointer and clears the handle.
template <CUVIS_STATUS (*Free)(CUVIS_HANDLE*)>
class Handle {
  public:
    Handle() = default;
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    CUVIS_HANDLE* out() {
        reset();
        return &h_;
    }
    CUVIS_HANDLE get() const { return h_; }
    explicit operator bool() const { return h_ != 0; }
    void reset() {
        if (h_ != 0) Free(&h_);
        h_ = 0;
    }

  private:
    CUVIS_HANDLE h_ = 0;
};
using Session = Handle<cuvis_session_file_free>;
using Mesu = Handle<cuvis_measurement_free>;
using Calib = Handle<cuvis_calib_free>;
using Acq = Handle<cuvis_acq_cont_free>;
using Proc = Handle<cuvis_proc_cont_free>;

// A processing context with the session's own references (the call gained an argument in SDK 3.5).
void createSessionProcessing(const Session& session, Proc& proc) {
#if SPECTRAMAP_CUVIS_API_35
    check(cuvis_proc_cont_create_from_session_file(session.get(), 1, proc.out()), "processing setup");
#else
    check(cuvis_proc_cont_create_from_session_file(session.get(), proc.out()), "processing setup");
#endif
}

// A measurement saved without its cube (no full export) is processed first, into raw counts with the
// session's references (proc is set up on first use); one with its cube is left as it is.
void ensureCube(const Session& session, Proc& proc, CUVIS_MESU mesu, const std::string& what) {
    CUVIS_IMBUFFER probe{};
    if (cuvis_measurement_get_data_image(mesu, CUVIS_MESU_CUBE_KEY, &probe) == status_ok) return;
    if (!proc) {
        createSessionProcessing(session, proc);
        check(cuvis_proc_cont_set_args(proc.get(), CUVIS_PROC_ARGS{Cube_Raw, 0}), "processing setup");
    }
    check(cuvis_proc_cont_apply(proc.get(), mesu), "processing " + what);
}

// What the camera recorded of a measurement itself: its metadata and its GPS fix, where it has one.
struct MeasurementFix {
    CUVIS_MESU_METADATA meta{};
    bool hasGps = false;
    CUVIS_GPS gps{};
    // The capture time, else the fix's time; 0 without either.
    std::int64_t timeUtcMs() const {
        return static_cast<std::int64_t>(meta.capture_time != 0 ? meta.capture_time : hasGps ? gps.time : 0);
    }
    void placeAt(FramePose& pose) const {
        pose.latitudeDeg = gps.latitude;  // the struct has longitude first
        pose.longitudeDeg = gps.longitude;
        pose.altitudeM = gps.altitude;
    }
};
MeasurementFix readFix(CUVIS_MESU mesu, const std::string& what) {
    MeasurementFix fix;
    check(cuvis_measurement_get_metadata(mesu, &fix.meta), "reading the metadata of " + what);
    fix.hasGps = cuvis_measurement_get_data_gps(mesu, CUVIS_MESU_GPS_KEY, &fix.gps) == status_ok;
    return fix;
}

void requireSessionFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throwFileError(path, "no such session file");
}

// Runs read, naming `file` in what it throws once: an Error that does not name it becomes a FileError.
template <class Read>
auto readingFile(const std::filesystem::path& file, Read&& read) {
    try {
        return read();
    } catch (const Error& e) {
        throwFileError(file, problemWithout(e, file));
    }
}

CUVIS_PROCESSING_MODE sdkMode(CameraProcessing mode) {
    switch (mode) {
        case CameraProcessing::Raw:
            return Cube_Raw;
        case CameraProcessing::DarkSubtract:
            return Cube_DarkSubtract;
        case CameraProcessing::Reflectance:
            return Cube_Reflectance;
        case CameraProcessing::SpectralRadiance:
            return Cube_SpectralRadiance;
    }
    return Cube_Raw;
}

// Copies the measurement's cube out (raw stays valid only while the handle lives and is not reprocessed)
// and reads its pose. Throws Error naming what is missing.
// mode: receives the measurement's processing mode, when given.
void readMeasurement(CUVIS_MESU mesu, const CuvisRequest& request, bool rawData, Frame& frame,
                     CUVIS_PROCESSING_MODE* mode = nullptr) {
    const Stopwatch watch;
    CUVIS_IMBUFFER buffer{};
    check(cuvis_measurement_get_data_image(mesu, CUVIS_MESU_CUBE_KEY, &buffer), "reading the cube");
    // `length` is ambiguous in the header: size the copy ourselves.
    const std::size_t count = std::size_t(buffer.width) * buffer.height * buffer.channels;
    if (buffer.raw == nullptr || count == 0) throw Error("Cuvis: the measurement's cube is empty");
    const int w = static_cast<int>(buffer.width), h = static_cast<int>(buffer.height),
              c = static_cast<int>(buffer.channels);
    switch (buffer.format) {
        case imbuffer_format_uint16:
            if (rawData) {
                frame.cube =
                    Cube(h, w, c, request.depth == CubeDepth::Bits8 ? SampleType::UInt8 : SampleType::UInt16,
                         false);
                convertRaw12(reinterpret_cast<const std::uint16_t*>(buffer.raw), count, request.depth,
                             frame.cube);
            } else {
                frame.cube = Cube(h, w, c, SampleType::UInt16, false);
                std::memcpy(frame.cube.bytes(), buffer.raw, count * 2);
            }
            break;
        case imbuffer_format_uint8:
            frame.cube = Cube(h, w, c, SampleType::UInt8, false);
            std::memcpy(frame.cube.bytes(), buffer.raw, count);
            break;
        case imbuffer_format_float:
            frame.cube = Cube(h, w, c, SampleType::Float32, false);
            std::memcpy(frame.cube.bytes(), buffer.raw, count * 4);
            break;
        default:
            throw Error("Cuvis: unsupported cube sample format " +
                        std::to_string(static_cast<int>(buffer.format)));
    }
    // BIP in the SDK and in Cube: no reordering.
    if (buffer.wavelength)
        for (int b = 0; b < c; ++b) frame.cube.metadata().wavelengthsNm.push_back(buffer.wavelength[b]);

    const MeasurementFix fix = readFix(mesu, "the measurement");
    const CUVIS_MESU_METADATA& meta = fix.meta;
    if (fix.hasGps) {
        fix.placeAt(frame.pose);
    } else if (request.cubesOnly) {
        // The caller has the poses (an imported flight's session frames: the drone's log).
    } else if (request.pose) {
        // A caller that gives the pose (--pose) for a session without GPS.
        frame.pose.latitudeDeg = request.pose->latitudeDeg;
        frame.pose.longitudeDeg = request.pose->longitudeDeg;
        frame.pose.altitudeM = request.pose->altitudeM;
    } else {
        throw Error("Cuvis: the measurement has no GPS position (" CUVIS_MESU_GPS_KEY ")");
    }
    // The camera's distance estimate (mm, -1 unset) is the height above ground; otherwise the user's, or the
    // caller's pose.
    frame.pose.heightAglM = meta.distance > 0 ? meta.distance / 1000.0 : request.camera.heightAglM;
    if (!(frame.pose.heightAglM > 0) && request.pose) frame.pose.heightAglM = request.pose->heightAglM;
    if (!(frame.pose.heightAglM > 0) && !request.cubesOnly)
        throw Error(
            "Cuvis: the measurement has no distance estimate: give the height above ground (option "
            "height-agl)");
    frame.pose.headingDeg = request.pose ? request.pose->headingDeg : 0;  // Cuvis records no heading
    frame.pose.fovDeg = request.fovDeg.value_or(kDefaultFovDeg);
    frame.timeUtcMs = fix.timeUtcMs();
    frame.id = static_cast<int>(meta.measurement_frame_id);
    if (meta.integration_time > 0) frame.integrationMs = meta.integration_time;
    // The SDK's reflectance is scaled: 10000 is 100 %. Said in the cube's metadata, so a reflectance
    // library (fractions) is put on the same scale (libraryreferences.h) and the plot's axis says so.
    if (meta.processing_mode == Cube_Reflectance) {
        frame.cube.metadata().sourceFields["data units"] = "Reflectance";
        frame.cube.metadata().sourceFields["reflectance scale factor"] = "10000";
    }
    if (mode) *mode = meta.processing_mode;
    frame.readMs = watch.elapsedMs();
}

// What the SDK's processing mode makes of the values: reflectance it made itself is not calibrated again.
Radiometry radiometryOf(CUVIS_PROCESSING_MODE mode) {
    Radiometry r;
    switch (mode) {
        case Cube_Raw:
        case Cube_DarkSubtract:
            r.cubeValues = CubeValues::RawCounts;
            break;
        case Cube_Reflectance:
            r.cubeValues = CubeValues::Reflectance;
            r.reflectanceBy = "Cuvis SDK, reflectance processing";
            break;
        default:
            break;  // spectral radiance: neither counts nor reflectance
    }
    return r;
}

FlightCamera cameraFor(const Frame& first, const SourceRequest& request) {
    FlightCamera camera;
    camera.model = "Cubert (Cuvis)";
    camera.widthPx = first.cube.width();
    camera.heightPx = first.cube.height();
    camera.bands = first.cube.bands();
    camera.fovDeg = request.fovDeg.value_or(kDefaultFovDeg);
    return camera;
}

// A recorded session: every measurement in order (gaps counted as lost), paced like a replay.
class SessionSource : public FrameSource {
  public:
    // Throws FileError naming the session (once).
    explicit SessionSource(const CuvisRequest& request) : request_(request) {
        readingFile(request.path, [&] {
            initOnce(request.camera.settingsDir);
            check(cuvis_session_file_load(request.path.string().c_str(), session_.out()),
                  "opening the session");
            CUVIS_INT size = 0;
            check(cuvis_session_file_get_size(session_.get(), session_item_type_frames, &size),
                  "counting frames");
            count_ = size;
            double fps = 0;
            if (cuvis_session_file_get_fps(session_.get(), &fps) == status_ok && fps > 0) fpsHz_ = fps;
            // The first frame gives the image size; some sessions hold raw data only and need processing.
            for (int i = 0; i < count_ && !camera_.widthPx; ++i) {
                Frame first;
                if (read(i, first)) camera_ = cameraFor(first, request_);
            }
            if (!camera_.widthPx) throw Error("the session has no readable measurement");
        });
        lost_ = 0;  // gaps met while probing are counted when the run passes them
    }
    std::string description() const override {
        return "Cuvis session " + request_.path.string() + ", " + std::to_string(count_) + " frames";
    }
    SourceCapabilities capabilities() const override {
        SourceCapabilities caps;
        caps.seekable = true;
        caps.frameCount = count_;
        if (request_.timing == ReplayTiming::FixedRate) caps.nominalRateHz = request_.rateHz;
        if (request_.timing == ReplayTiming::Recorded) caps.nominalRateHz = fpsHz_;
        return caps;
    }
    FlightCamera camera() const override { return camera_; }
    Radiometry radiometry() const override { return radiometry_.value_or(Radiometry{}); }
    void start() override {
        running_ = true;
        index_ = 0;
        restartClock();
    }
    void stop() override { running_ = false; }
    void seek(int index) override {
        if (index < 0 || index >= count_)
            throwFileError(request_.path, "cannot seek to measurement " + std::to_string(index) +
                                              ": the session has measurements 0.." +
                                              std::to_string(count_ - 1));
        index_ = index;
        restartClock();
    }
    std::int64_t lostFrames() const override { return lost_; }
    NextStatus next(int, Frame& frame) override {
        while (running_) {
            if (index_ >= count_) {
                if (!request_.loop) return NextStatus::End;
                index_ = 0;
                ++pass_;
                restartClock();
            }
            const int index = index_++;
            if (!read(index, frame)) continue;  // a dropped frame: counted, skipped
            frame.id = index + pass_ * count_;  // session order; later passes count on
            pace(frame);
            return NextStatus::Frame;
        }
        return NextStatus::End;
    }

  private:
    // False for a gap in the recording. Throws FileError naming the session and the measurement.
    bool read(int index, Frame& frame) {
        return readingFile(request_.path, [&] {
            const std::string measurement = "measurement " + std::to_string(index);
            try {
                Mesu mesu;
                const CUVIS_STATUS status =
                    cuvis_session_file_get_mesu(session_.get(), index, session_item_type_frames, mesu.out());
                if (status == status_no_measurement) {
                    ++lost_;
                    return false;
                }
                check(status, "reading the measurement");
                ensureCube(session_, proc_, mesu.get(), "the measurement");
                CUVIS_PROCESSING_MODE mode = Cube_Raw;
                readMeasurement(mesu.get(), request_, true, frame, &mode);
                if (!radiometry_) radiometry_ = radiometryOf(mode);  // the session's, from its first frame
            } catch (const Error& e) {
                throw Error(measurement + ": " + e.what());
            }
            frame.origin = request_.path.string() + " #" + std::to_string(index);
            return true;
        });
    }
    // Waits until the frame is due (recorded capture times, fixed rate or not at all). A long recorded gap
    // is waited out in one go.
    void pace(const Frame& frame) {
        if (request_.timing == ReplayTiming::AsFastAsPossible) return;
        double offsetMs = 0;
        if (request_.timing == ReplayTiming::FixedRate) {
            offsetMs = delivered_ * 1000.0 / request_.rateHz;
        } else {
            if (!firstTimeMs_) firstTimeMs_ = frame.timeUtcMs;
            offsetMs = static_cast<double>(frame.timeUtcMs - *firstTimeMs_);
        }
        ++delivered_;
        clock_->sleepForMs(startMs_ + offsetMs - clock_->nowMs());
    }
    void restartClock() {
        startMs_ = clock_->nowMs();
        firstTimeMs_.reset();
        delivered_ = 0;
    }

    CuvisRequest request_;
    std::shared_ptr<Clock> clock_ = steadyClock();
    Session session_;
    Proc proc_;
    FlightCamera camera_;
    int count_ = 0;
    std::optional<Radiometry> radiometry_;  // from the first frame read
    int index_ = 0;
    int pass_ = 0;
    long long delivered_ = 0;
    std::int64_t lost_ = 0;
    std::optional<double> fpsHz_;
    bool running_ = false;
    double startMs_ = 0;
    std::optional<std::int64_t> firstTimeMs_;
};

// The session's camera record: every measurement's index, capture time and GPS fix (where it has one),
// without copying or converting a cube; the first measurement's image gives the camera's size, and its
// processing mode what the values are (as SessionSource says, which reads the same first measurement).
// Throws Error without naming the file (readSessionRecord names it).
CameraRecord readRecord(const CuvisRequest& request) {
    initOnce(request.camera.settingsDir);
    Session session;
    check(cuvis_session_file_load(request.path.string().c_str(), session.out()), "opening the session");
    CUVIS_INT size = 0;
    check(cuvis_session_file_get_size(session.get(), session_item_type_frames, &size), "counting frames");
    CameraRecord record;
    record.name =
        std::filesystem::absolute(request.path).lexically_normal().parent_path().filename().string();
    record.gpsFields = "the measurements' GPS, " CUVIS_MESU_GPS_KEY;
    record.camera.model = "Cubert (Cuvis)";
    record.camera.fovDeg = request.fovDeg.value_or(kDefaultFovDeg);
    Proc proc;
    for (int index = 0; index < size; ++index) {
        const std::string measurement = "measurement " + std::to_string(index);
        Mesu mesu;
        const CUVIS_STATUS status =
            cuvis_session_file_get_mesu(session.get(), index, session_item_type_frames, mesu.out());
        if (status == status_no_measurement) continue;  // a gap: no frame
        check(status, "reading " + measurement);
        const bool first = !record.camera.widthPx;
        // Raw data only: the first measurement is processed for the size, the others are not.
        if (first) ensureCube(session, proc, mesu.get(), measurement);
        const MeasurementFix fix = readFix(mesu.get(), measurement);
        CameraRecordFrame entry;
        FlightFrame& frame = entry.frame;
        frame.id = index;  // session order, as the session source numbers its frames
        frame.cube = request.path;
        frame.sessionFrame = index;
        frame.pose.fovDeg = record.camera.fovDeg;
        if (fix.meta.integration_time > 0) frame.integrationMs = fix.meta.integration_time;
        entry.hasGps = fix.hasGps;
        if (fix.hasGps) fix.placeAt(frame.pose);
        frame.timeUtcMs = fix.timeUtcMs();
        if (frame.timeUtcMs == 0) throw Error(measurement + " has no capture time");
        if (first) {
            CUVIS_IMBUFFER image{};
            check(cuvis_measurement_get_data_image(mesu.get(), CUVIS_MESU_CUBE_KEY, &image),
                  "reading the cube of " + measurement);
            record.camera.widthPx = static_cast<int>(image.width);
            record.camera.heightPx = static_cast<int>(image.height);
            record.camera.bands = static_cast<int>(image.channels);
            record.radiometry = radiometryOf(fix.meta.processing_mode);
        }
        record.frames.push_back(std::move(entry));
    }
    if (record.frames.empty()) throw Error("the session has no measurements");
    return record;
}

// A live camera, or the SDK's simulation of one from a session: continuous capture (internal/external
// trigger) or a software trigger per frame, each frame processed in the chosen mode.
class CameraSource : public FrameSource {
  public:
    explicit CameraSource(const CuvisRequest& request) : request_(request) {
        const LiveCameraSettings& s = request.camera;
        initOnce(s.settingsDir);
        simulated_ = request.target == SourceRequest::Target::SimulatedCamera;
        if (simulated_) {
            check(cuvis_session_file_load(request.path.string().c_str(), session_.out()),
                  "opening session " + request.path.string());
            check(cuvis_acq_cont_create_from_session_file(session_.get(), 1, acq_.out()),
                  "simulating a camera");
            createSessionProcessing(session_, proc_);
        } else {
            check(cuvis_calib_create_from_path(s.factoryDir.string().c_str(), calib_.out()),
                  "loading the factory calibration " + s.factoryDir.string());
            check(cuvis_acq_cont_create_from_calib(calib_.get(), acq_.out()), "connecting to the camera");
            check(cuvis_proc_cont_create_from_calib(calib_.get(), proc_.out()), "processing setup");
        }
        if (s.operationMode == "software")
            mode_ = OperationMode_Software;
        else if (s.operationMode == "external")
            mode_ = OperationMode_External;
        else if (s.operationMode == "internal")
            mode_ = OperationMode_Internal;
        else
            throw Error("Cuvis: unknown operation mode '" + s.operationMode +
                        "' (software, internal, external)");
        setReferences();
        check(cuvis_proc_cont_set_args(proc_.get(), CUVIS_PROC_ARGS{sdkMode(s.processing), 0}),
              "setting processing mode " + cameraProcessingName(s.processing));
    }
    ~CameraSource() override { stop(); }
    std::string description() const override {
        return std::string(simulated_ ? "simulated Cuvis camera from " + request_.path.string()
                                      : "Cuvis camera") +
               ", " + request_.camera.operationMode + " trigger, " +
               cameraProcessingName(request_.camera.processing);
    }
    SourceCapabilities capabilities() const override {
        SourceCapabilities caps;
        caps.live = true;
        if (mode_ == OperationMode_Internal) caps.nominalRateHz = request_.camera.fpsHz;
        return caps;
    }
    Radiometry radiometry() const override { return radiometryOf(sdkMode(request_.camera.processing)); }
    FlightCamera camera() const override {
        FlightCamera c = camera_;
        if (!c.widthPx) c.fovDeg = request_.fovDeg.value_or(kDefaultFovDeg);
        return c;
    }
    void start() override {
        const LiveCameraSettings& s = request_.camera;
        CUVIS_HARDWARE_STATE state = hardware_state_offline;
        check(cuvis_acq_cont_get_state(acq_.get(), &state), "reading the camera state");
        if (state == hardware_state_offline) throw Error("Cuvis: the camera is offline");
        check(cuvis_acq_cont_operation_mode_set(acq_.get(), mode_),
              "setting operation mode " + s.operationMode);
        check(cuvis_acq_cont_integration_time_set(acq_.get(), s.integrationTimeMs),
              "setting integration time " + std::to_string(s.integrationTimeMs) + " ms");
        if (mode_ == OperationMode_Internal)
            check(cuvis_acq_cont_fps_set(acq_.get(), s.fpsHz), "setting the frame rate");
        if (mode_ != OperationMode_Software)
            check(cuvis_acq_cont_continuous_set(acq_.get(), 1), "starting capture");
        running_ = true;
    }
    void stop() override {
        if (running_ && mode_ != OperationMode_Software) cuvis_acq_cont_continuous_set(acq_.get(), 0);
        running_ = false;
    }
    std::int64_t lostFrames() const override { return lost_; }
    NextStatus next(int timeoutMs, Frame& frame) override {
        if (!running_) return NextStatus::End;
        const int waitMs = std::max(1, std::min(timeoutMs, request_.camera.captureTimeoutMs));
        Mesu mesu;
        const CUVIS_STATUS status = mode_ == OperationMode_Software
                                        ? cuvis_acq_cont_capture(acq_.get(), mesu.out(), waitMs)
                                        : cuvis_acq_cont_get_next_measurement(acq_.get(), mesu.out(), waitMs);
        if (status == status_timeout || status == status_deferred || status == status_no_measurement)
            return NextStatus::Timeout;
        check(status, "capturing a frame");
        check(cuvis_proc_cont_apply(proc_.get(), mesu.get()), "processing a frame");
        readMeasurement(mesu.get(), request_, request_.camera.processing == CameraProcessing::Raw, frame);
        // Measurement ids count up; a jump means the camera's queue lost frames.
        if (lastId_ && frame.id > *lastId_ + 1) lost_ += frame.id - *lastId_ - 1;
        lastId_ = frame.id;
        frame.origin = "Cuvis camera frame " + std::to_string(frame.id);
        if (!camera_.widthPx) camera_ = cameraFor(frame, request_);
        return NextStatus::Frame;
    }

  private:
    void setReferences() {
        const LiveCameraSettings& s = request_.camera;
        struct Need {
            const std::filesystem::path& file;
            CUVIS_REFERENCE_TYPE type;
            const char* name;
            bool required;
        };
        const bool dark = s.processing != CameraProcessing::Raw;
        const std::vector<Need> needs{
            {s.darkReference, Reference_Dark, "dark (option dark)", dark && !simulated_},
            {s.whiteReference, Reference_White, "white (option white)",
             s.processing == CameraProcessing::Reflectance && !simulated_},
            {s.whiteDarkReference, Reference_WhiteDark, "white-dark (option white-dark)", false},
            {s.radianceReference, Reference_SpRad, "spectral radiance (option radiance-ref)",
             s.processing == CameraProcessing::SpectralRadiance && !simulated_},
        };
        for (const Need& need : needs) {
            if (need.file.empty()) {
                if (need.required)
                    throw Error("Cuvis: processing mode " + cameraProcessingName(s.processing) + " needs a " +
                                need.name + " reference");
                continue;
            }
            Session reference;
            check(cuvis_session_file_load(need.file.string().c_str(), reference.out()),
                  std::string("opening the ") + need.name + " reference " + need.file.string());
            Mesu mesu;
            check(
                cuvis_session_file_get_mesu(reference.get(), 0, session_item_type_frames_no_gaps, mesu.out()),
                std::string("reading the ") + need.name + " reference");
            check(cuvis_proc_cont_set_reference(proc_.get(), mesu.get(), need.type),
                  std::string("setting the ") + need.name + " reference");
        }
    }

    CuvisRequest request_;
    bool simulated_ = false;
    Session session_;
    Calib calib_;
    Acq acq_;
    Proc proc_;
    CUVIS_OPERATION_MODE mode_ = OperationMode_Internal;
    FlightCamera camera_;
    bool running_ = false;
    std::optional<int> lastId_;
    std::int64_t lost_ = 0;
};

}  // namespace

void convertRaw12(const std::uint16_t* raw, std::size_t count, CubeDepth depth, Cube& out) {
    if (depth == CubeDepth::Bits8) {
        std::uint8_t* dst = out.samples<std::uint8_t>();
        for (std::size_t i = 0; i < count; ++i)
            dst[i] = static_cast<std::uint8_t>(std::min<int>(raw[i] >> 4, 255));
    } else {
        std::uint16_t* dst = out.samples<std::uint16_t>();
        for (std::size_t i = 0; i < count; ++i) dst[i] = std::min<std::uint16_t>(raw[i], 4095);
    }
}

CameraRecord readSessionRecord(const SourceRequest& plainRequest) {
    const CuvisRequest request(plainRequest);
    if (request.target != SourceRequest::Target::Recording)
        throw Error("Cuvis: a camera record is read from a session file, not a " +
                    sourceTargetName(request.target));
    requireSessionFile(request.path);
    return readingFile(request.path, [&] { return readRecord(request); });
}

std::unique_ptr<FrameSource> openCuvisSource(const SourceRequest& plainRequest) {
    const CuvisRequest request(plainRequest);
    if (request.target == SourceRequest::Target::Camera) return std::make_unique<CameraSource>(request);
    requireSessionFile(request.path);
    if (request.target == SourceRequest::Target::SimulatedCamera)
        return std::make_unique<CameraSource>(request);
    return std::make_unique<SessionSource>(request);
}

}  // namespace spectramap::cuvis
