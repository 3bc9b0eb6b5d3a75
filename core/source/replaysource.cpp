#include "source/replaysource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cube/cubebufferpool.h"
#include "cube/cubereader.h"
#include "source/flightframecube.h"
#include "util/error.h"

namespace spectramap {

ReplaySource::ReplaySource(Flight flight, ReplayOptions options, std::shared_ptr<Clock> clock)
    : flight_(std::move(flight)), options_(options), clock_(std::move(clock)) {
    const std::string name = flight_.file.empty() ? flight_.name : flight_.file.string();
    if (flight_.frames.empty()) throw Error(name + ": the recording has no frames to replay");
    if (options_.timing == ReplayTiming::FixedRate &&
        !(options_.rateHz > 0 && std::isfinite(options_.rateHz)))
        throw Error("a fixed replay rate must be a positive number of Hz, not " +
                    std::to_string(options_.rateHz));
    int largestId = 0;
    for (const FlightFrame& f : flight_.frames) largestId = std::max(largestId, f.id);
    idStride_ = largestId + 1;
    // One pass lasts the recorded span plus a typical gap, so a loop keeps the recorded rhythm at the seam.
    std::vector<double> gaps;
    for (std::size_t i = 1; i < flight_.frames.size(); ++i)
        gaps.push_back(static_cast<double>(flight_.frames[i].timeUtcMs - flight_.frames[i - 1].timeUtcMs));
    std::sort(gaps.begin(), gaps.end());
    const double medianGapMs = gaps.empty() ? 250.0 : gaps[gaps.size() / 2];
    passMs_ = static_cast<double>(flight_.frames.back().timeUtcMs - flight_.frames.front().timeUtcMs) +
              std::max(medianGapMs, 1.0);
}

std::string ReplaySource::description() const {
    std::string text = "replay of " + (flight_.file.empty() ? flight_.name : flight_.file.string()) + ", " +
                       std::to_string(flight_.frames.size()) + " frames ";
    switch (options_.timing) {
        case ReplayTiming::Recorded:
            text += "at their recorded times";
            break;
        case ReplayTiming::FixedRate:
            char rate[32];
            std::snprintf(rate, sizeof rate, "%g", options_.rateHz);
            text += std::string("at ") + rate + " Hz";
            break;
        case ReplayTiming::AsFastAsPossible:
            text += "as fast as possible";
            break;
    }
    return text + (options_.loop ? ", looping" : "");
}

SourceCapabilities ReplaySource::capabilities() const {
    SourceCapabilities caps;
    caps.live = false;
    caps.seekable = true;
    caps.frameCount = static_cast<int>(flight_.frames.size());
    const auto n = flight_.frames.size();
    switch (options_.timing) {
        case ReplayTiming::Recorded: {
            const double spanMs =
                static_cast<double>(flight_.frames.back().timeUtcMs - flight_.frames.front().timeUtcMs);
            if (n > 1 && spanMs > 0) caps.nominalRateHz = (n - 1) * 1000.0 / spanMs;
            break;
        }
        case ReplayTiming::FixedRate:
            caps.nominalRateHz = options_.rateHz;
            break;
        case ReplayTiming::AsFastAsPossible:
            break;
    }
    return caps;
}

double ReplaySource::offsetMs(long long pass, int index) const {
    switch (options_.timing) {
        case ReplayTiming::Recorded:
            return pass * passMs_ +
                   static_cast<double>(flight_.frames[index].timeUtcMs - flight_.frames.front().timeUtcMs);
        case ReplayTiming::FixedRate:
            return (static_cast<double>(pass) * flight_.frames.size() + index) * 1000.0 / options_.rateHz;
        case ReplayTiming::AsFastAsPossible:
            break;
    }
    return 0;
}

namespace {

// Reads one byte per page, so the pages are mapped for user-space reads as well as for the kernel's writes.
void touchPages(const Cube& cube) {
    constexpr std::size_t kPageBytes = 4096;
    const auto* bytes = reinterpret_cast<const volatile unsigned char*>(cube.bytes());
    unsigned sum = 0;
    for (std::size_t i = 0; i < cube.byteSize(); i += kPageBytes) sum += bytes[i];
    (void)sum;
}

}  // namespace

void ReplaySource::prepareBuffers() {
    const FlightFrame& first = flight_.frames.front();
    if (first.sessionFrame) return;  // the session's reader has its own buffers
    const std::filesystem::path path = flight_.cubePath(first);
    int wanted = kMaxPooledBuffers;
    if (!options_.loop) wanted = std::min<int>(wanted, static_cast<int>(flight_.frames.size()));
    try {
        const CubeInfo info = readCubeInfo(path);
        const std::size_t bytes =
            static_cast<std::size_t>(info.width) * info.height * info.bands * bytesPerSample(info.sampleType);
        if (bytes < kPooledBufferMinBytes) return;
        // Each buffer is read into (a read of the file, not a copy: the kernel's side of the page mapping is
        // what costs), then touched; freed together, they wait in the buffer pool for the run's reads.
        std::vector<Cube> prepared;
        for (int i = 0; i < wanted; ++i) {
            prepared.push_back(readCube(path));
            touchPages(prepared.back());
        }
    } catch (const std::exception&) {
        // A first frame that cannot be read is reported by next(), naming it; nothing to prepare then.
    }
}

void ReplaySource::start() {
    if (options_.prepareBuffers) prepareBuffers();
    running_ = true;
    pass_ = 0;
    index_ = 0;
    startMs_ = clock_->nowMs();
}

void ReplaySource::stop() {
    running_ = false;
}

void ReplaySource::seek(int index) {
    const int count = static_cast<int>(flight_.frames.size());
    if (index < 0 || index >= count)
        throw Error("cannot seek to frame " + std::to_string(index) + ": the recording has frames 0.." +
                    std::to_string(count - 1));
    index_ = index;
    // The sought frame is due now; the ones after it keep their spacing.
    startMs_ = clock_->nowMs() - offsetMs(pass_, index_);
}

NextStatus ReplaySource::next(int timeoutMs, Frame& frame) {
    if (!running_) return NextStatus::End;
    if (index_ >= static_cast<int>(flight_.frames.size())) {
        if (!options_.loop) return NextStatus::End;
        ++pass_;
        index_ = 0;
    }
    const double dueMs = startMs_ + offsetMs(pass_, index_);
    const double waitMs = dueMs - clock_->nowMs();
    if (waitMs > std::max(timeoutMs, 0)) {
        clock_->sleepForMs(std::max(timeoutMs, 0));
        return NextStatus::Timeout;
    }
    const FlightFrame& recorded = flight_.frames[index_];
    const std::string origin = flightFrameOrigin(flight_, recorded);
    ++index_;  // a frame that cannot be read is skipped, not retried forever
    const double readStartMs = clock_->nowMs();
    Cube cube;
    try {
        cube = readFlightFrameCube(flight_, recorded, options_.sessionFrames.get());
    } catch (const FrameCubeError& e) {
        throw FrameReadError(recorded.id + static_cast<int>(pass_) * idStride_,
                             "frame " + std::to_string(recorded.id) + " (" + origin + "): " + e.problem());
    }
    const double readMs = clock_->nowMs() - readStartMs;
    clock_->sleepForMs(dueMs - clock_->nowMs());
    frame.readMs = readMs;
    frame.id = recorded.id + static_cast<int>(pass_) * idStride_;
    frame.timeUtcMs = recorded.timeUtcMs + static_cast<std::int64_t>(std::llround(pass_ * passMs_));
    frame.pose = recorded.pose;
    frame.integrationMs = recorded.integrationMs;
    frame.cube = std::move(cube);
    frame.origin = origin;
    return NextStatus::Frame;
}

}  // namespace spectramap
