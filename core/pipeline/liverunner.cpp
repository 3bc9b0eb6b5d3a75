#include "pipeline/liverunner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "pipeline/frameprocessor.h"
#include "plugin/pluginregistry.h"
#include "util/clock.h"
#include "util/error.h"
#include "util/fileerror.h"
#include "util/memorytuning.h"

namespace spectramap {

namespace {

constexpr std::size_t kFrameArrayBytesPerPixel = 40;

// One item of the hand-over queue: a frame, or a frame the source could not read (readError set).
struct Arrival {
    Frame frame;
    std::string readError;
    double arrivalMs = 0;  // steady clock, when next() handed it over
};

}  // namespace

namespace {

// The run's radiometry: the options' where given, the source's otherwise. A calibration of raw counts over a
// source that delivers reflectance would apply twice, and is refused.
Radiometry chosenRadiometry(const FrameSource& source, const LiveOptions& options) {
    const Radiometry own = source.radiometry();
    if (!options.radiometry) return own;
    if (options.radiometry->calibration && own.cubeValues == CubeValues::Reflectance)
        throw Error(source.description() + ": the source delivers reflectance already" +
                    (own.reflectanceBy.empty() ? std::string() : " (" + own.reflectanceBy + ")") +
                    ": a calibration of raw counts would apply twice");
    return *options.radiometry;
}

}  // namespace

struct LiveRunner::Impl {
    Impl(FrameSource& s, const SpectralLibrary& l, const PluginRegistry& r, LiveOptions o)
        : source(s),
          registry(r),
          library(l),
          options(std::move(o)),
          radiometry(chosenRadiometry(s, options)),
          processor(makeProcessor()),
          queue(std::max<std::size_t>(options.queueCapacity, 1), options.overflow) {}

    FrameSource& source;
    const PluginRegistry& registry;
    SpectralLibrary library;  // the processor's; replaced between frames by updateLibrary()
    LiveOptions options;
    Radiometry radiometry;
    std::unique_ptr<FrameProcessor> processor;

    std::unique_ptr<FrameProcessor> makeProcessor() const {
        std::optional<RadiometricCalibration> calibration;
        if (radiometry.calibration) calibration = radiometry.calibration->calibration;
        // The camera's own bands to leave out (a flight's camera "excludeNm"), where the run chose none.
        PipelineOptions pipeline = options.pipeline;
        if (pipeline.classify.bandSelection.empty())
            pipeline.classify.bandSelection = source.camera().bandSelection;
        return std::make_unique<FrameProcessor>(library, registry, pipeline, std::move(calibration),
                                                options.terrain);
    }
    HandoverQueue<Arrival> queue;

    mutable std::mutex mutex;  // guards the fields below
    std::optional<SpectralLibrary> pendingLibrary;
    LiveStats stats;
    // From the reader thread: a live run's failed reads, and stopping the source.
    std::vector<std::string> lateErrors;
    double readMs = 0;  // the source's read time over every frame received
    std::exception_ptr startError;
    std::atomic<bool> ending{false};  // the run itself ends early (stopAtFirstError)
    // lockstep: frames handed over and frames done with, and the reader's wait for the two to meet.
    std::int64_t handedOver = 0, doneWith = 0;
    std::condition_variable doneWithFrame;
};

double percentileMs(std::vector<double> samples, double percent) {
    if (samples.empty()) return 0;
    std::sort(samples.begin(), samples.end());
    const double rank = std::ceil(percent / 100.0 * static_cast<double>(samples.size()));
    const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, double(samples.size()))) - 1;
    return samples[index];
}

LiveRunner::LiveRunner(FrameSource& source, const SpectralLibrary& library, const PluginRegistry& registry,
                       LiveOptions options, RunFeedback* feedback)
    : impl_(std::make_unique<Impl>(source, library, registry, std::move(options))),
      feedback_(feedback ? feedback : &ownFeedback_) {
    // A terrain is read in one zone: the frames cannot pick theirs.
    if (impl_->options.terrain && !impl_->options.mapZone)
        throw Error("a terrain needs the map's zone set (LiveOptions::mapZone)");
}

LiveRunner::~LiveRunner() = default;

void LiveRunner::updateLibrary(SpectralLibrary library) {
    std::lock_guard lock(impl_->mutex);
    impl_->pendingLibrary = std::move(library);
}

LiveStats LiveRunner::statsSoFar() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->stats;
}

LiveResult LiveRunner::run() {
    Impl& m = *impl_;
    RunFeedback& feedback = *feedback_;
    const std::shared_ptr<Clock> clock = steadyClock();
    const double startMs = clock->nowMs();
    LiveResult result;
    result.thresholdUsed = m.processor->thresholdUsed();
    result.radiometry = m.radiometry;
    result.sourceDescription = m.source.description();
    const FlightCamera camera = m.source.camera();
    const SourceCapabilities capabilities = m.source.capabilities();
    const std::optional<int> total =
        m.options.maxFrames > 0 || !capabilities.frameCount ? std::nullopt : capabilities.frameCount;
    const bool waitForRoom = m.options.overflow == QueueOverflow::WaitForRoom;
    const auto ending = [&] { return feedback.stopRequested() || m.ending.load(); };

    // This thread's heap holds every frame's arrays (labels, scores, region images: about 40 bytes per
    // pixel); mapping it now keeps the first frame from paying the fresh pages.
    prefaultHeap(static_cast<std::size_t>(camera.widthPx) * camera.heightPx * kFrameArrayBytesPerPixel);

    // The reader: owns the source for the whole run, so a source is only ever used from one thread.
    std::thread reader([&] {
        try {
            m.source.start();
        } catch (...) {
            std::lock_guard lock(m.mutex);
            m.startError = std::current_exception();
            m.queue.close();
            return;
        }
        while (!ending()) {
            // A batch run reads the next frame only once it has a place in the queue.
            if (waitForRoom && !m.queue.waitForRoom()) break;
            if (m.options.lockstep) {
                std::unique_lock lock(m.mutex);
                m.doneWithFrame.wait(
                    lock, [&] { return m.doneWith == m.handedOver || ending() || m.queue.closed(); });
                if (ending() || m.queue.closed()) break;
            }
            Arrival arrival;
            NextStatus status = NextStatus::Timeout;
            try {
                status = m.source.next(m.options.pollTimeoutMs, arrival.frame);
            } catch (const FrameReadError& e) {
                arrival.frame.id = e.frameId();
                arrival.readError = e.what();
                status = NextStatus::Frame;
            } catch (const std::exception& e) {
                arrival.frame.id = -1;
                arrival.readError = e.what();
                status = NextStatus::Frame;
            }
            if (status == NextStatus::End) break;
            if (status == NextStatus::Timeout) continue;
            arrival.arrivalMs = clock->nowMs();
            const double readMs = arrival.frame.readMs;
            if (!waitForRoom && !arrival.readError.empty()) {
                // A live run keeps its queue for frames: a failed read never pushes a good frame out. It is
                // counted and named at once (the batch run's failed reads go through the queue, in order).
                std::lock_guard lock(m.mutex);
                ++m.stats.received;
                ++m.stats.failed;
                m.lateErrors.push_back(std::move(arrival.readError));
                if (m.options.maxFrames > 0 && m.stats.received >= m.options.maxFrames) break;
                continue;
            }
            // A dropped frame's cube dies here and its buffer goes back to the shared pool, which the
            // source's next read takes it from.
            std::unique_lock lock(m.mutex);
            ++m.handedOver;
            lock.unlock();
            const bool dropped = m.queue.push(std::move(arrival)).has_value();
            lock.lock();
            m.stats.dropped += dropped ? 1 : 0;
            m.doneWith += dropped ? 1 : 0;
            m.readMs += readMs;
            ++m.stats.received;  // after the push: received counts frames already handed over
            m.stats.lostAtSource = m.source.lostFrames();
            if (m.options.maxFrames > 0 && m.stats.received >= m.options.maxFrames) break;
        }
        try {
            m.source.stop();
        } catch (const std::exception& e) {
            std::lock_guard lock(m.mutex);
            m.lateErrors.push_back(std::string("stopping the source: ") + e.what());
        }
        {
            std::lock_guard lock(m.mutex);
            m.stats.lostAtSource = m.source.lostFrames();
        }
        m.queue.close();
    });

    std::vector<double> latencies;
    double firstArrivalMs = -1, lastStitchMs = -1;
    std::string firstError;  // with stopAtFirstError
    std::int64_t index = 0;
    // Once a frame is done with (its cube freed, its buffer back in the pool), a lockstep reader reads on.
    const auto doneWith = [&](std::optional<Arrival>& item) {
        item.reset();
        {
            std::lock_guard lock(m.mutex);
            ++m.doneWith;
        }
        m.doneWithFrame.notify_one();
    };
    while (std::optional<Arrival> item = m.queue.pop()) {
        if (ending()) {
            {
                std::lock_guard lock(m.mutex);
                ++m.stats.dropped;  // the frame was waiting when the run was stopped
            }
            doneWith(item);
            continue;
        }
        Frame& frame = item->frame;
        feedback.frameStarted(FrameStartedEvent{index, total, frame.id, frame.origin});
        FrameOutcome outcome;
        outcome.frameId = frame.id;
        std::vector<std::uint16_t> labels;
        if (!item->readError.empty()) {
            outcome.error = item->readError;  // the source's message names the frame
        } else {
            if (firstArrivalMs < 0) firstArrivalMs = item->arrivalMs;
            if (!result.map)
                result.map.emplace(m.options.mapZone.value_or(
                                       UtmZone::forPoint(frame.pose.latitudeDeg, frame.pose.longitudeDeg)),
                                   mapClassesFor(m.library));
            std::optional<SpectralLibrary> newLibrary;
            {
                std::lock_guard lock(m.mutex);
                newLibrary.swap(m.pendingLibrary);
            }
            try {
                if (newLibrary) {  // from this frame on
                    m.library = std::move(*newLibrary);
                    m.processor = m.makeProcessor();
                    result.map->setClasses(mapClassesFor(m.library));
                }
                outcome = m.processor->process(frame.cube, camera, frame.id, frame.timeUtcMs, frame.pose,
                                               frame.integrationMs, *result.map, result.times,
                                               feedback.wantsFrames() ? &labels : nullptr, &feedback);
            } catch (const Canceled&) {
                std::lock_guard lock(m.mutex);
                ++m.stats.dropped;  // left out whole, as a frame queued at the stop is
                break;
            } catch (const std::exception& e) {
                outcome.ok = false;
                // Named once: the stages' messages may begin with the frame's file or "frame N".
                const std::string name = "frame " + std::to_string(frame.id);
                outcome.error = name + " (" + frame.origin +
                                "): " + problemAfter(problemAfter(e.what(), frame.origin), name);
            }
        }
        if (!outcome.ok) result.errors.push_back(outcome.error);
        const double nowMs = clock->nowMs();
        const double latencyMs = nowMs - item->arrivalMs;
        LiveStats snapshot;
        {
            std::lock_guard lock(m.mutex);
            if (outcome.ok) {
                ++m.stats.processed;
                latencies.push_back(latencyMs);
                lastStitchMs = nowMs;
            } else {
                ++m.stats.failed;
            }
            snapshot = m.stats;
        }
        result.frames.push_back(outcome);
        feedback.frameDone(FrameDoneEvent{result.frames.back(), result.map ? &*result.map : nullptr, snapshot,
                                          index, total, latencyMs, m.queue.size(),
                                          item->readError.empty() ? &frame.cube : nullptr, &labels});
        ++index;
        if (!outcome.ok && m.options.stopAtFirstError) {
            firstError = outcome.error;
            m.ending.store(true);
        }
        doneWith(item);
    }
    // The loop ends once the reader has closed the queue and it is empty, or at a cancel: then the reader
    // may be waiting for room or inside next(); closing lets it finish, and what is queued is dropped.
    m.queue.close();
    m.doneWithFrame.notify_all();
    reader.join();
    {
        std::vector<Arrival> left = m.queue.drain();
        std::lock_guard lock(m.mutex);
        m.stats.dropped += static_cast<std::int64_t>(left.size());
    }

    std::lock_guard lock(m.mutex);
    if (m.startError) std::rethrow_exception(m.startError);
    if (!firstError.empty()) throw Error(firstError);
    result.canceled = feedback.isCanceled();
    for (std::string& e : m.lateErrors) result.errors.push_back(std::move(e));
    m.stats.latencyMsMedian = percentileMs(latencies, 50);
    m.stats.latencyMsP95 = percentileMs(latencies, 95);
    if (m.stats.processed > 0 && lastStitchMs > firstArrivalMs)
        m.stats.rateHz = m.stats.processed * 1000.0 / (lastStitchMs - firstArrivalMs);
    m.stats.elapsedMs = clock->nowMs() - startMs;
    result.times.totalMs = m.stats.elapsedMs;
    result.times.readMs = m.readMs;
    result.stats = m.stats;
    return result;
}

}  // namespace spectramap
