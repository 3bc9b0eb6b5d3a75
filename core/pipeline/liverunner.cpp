#include "pipeline/liverunner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include "pipeline/frameprocessor.h"
#include "plugin/pluginregistry.h"
#include "util/clock.h"
#include "util/dropoldestqueue.h"
#include "util/error.h"
#include "util/memorytuning.h"

namespace spectramap {

namespace {

constexpr std::size_t kFrameArrayBytesPerPixel = 40;

struct Arrival {
    Frame frame;
    double arrivalMs = 0;  // steady clock, when next() handed it over
};

}  // namespace

struct LiveRunner::Impl {
    Impl(FrameSource& s, const SpectralLibrary& l, const PluginRegistry& r, LiveOptions o)
        : source(s),
          registry(r),
          library(l),
          options(std::move(o)),
          processor(std::make_unique<FrameProcessor>(library, r, options.process)),
          queue(std::max<std::size_t>(options.queueCapacity, 1)) {}

    FrameSource& source;
    const PluginRegistry& registry;
    SpectralLibrary library;  // the processor's; replaced between frames by updateLibrary()
    LiveOptions options;
    std::unique_ptr<FrameProcessor> processor;
    DropOldestQueue<Arrival> queue;
    std::optional<SpectralLibrary> pendingLibrary;  // guarded by mutex

    mutable std::mutex mutex;  // guards the fields below
    LiveStats stats;
    std::vector<std::string> readErrors;  // from the reader thread, moved into the result
    double readMs = 0;                    // the source's read time over every frame received
    std::exception_ptr startError;
};

double percentileMs(std::vector<double> samples, double percent) {
    if (samples.empty()) return 0;
    std::sort(samples.begin(), samples.end());
    const double rank = std::ceil(percent / 100.0 * static_cast<double>(samples.size()));
    const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, double(samples.size()))) - 1;
    return samples[index];
}

LiveRunner::LiveRunner(FrameSource& source, const SpectralLibrary& library, const PluginRegistry& registry,
                       LiveOptions options)
    : impl_(std::make_unique<Impl>(source, library, registry, std::move(options))) {}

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
    const std::shared_ptr<Clock> clock = steadyClock();
    const double startMs = clock->nowMs();
    LiveResult result;
    result.thresholdUsed = m.processor->thresholdUsed();
    result.sourceDescription = m.source.description();
    const FlightCamera camera = m.source.camera();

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
        while (!stopRequested()) {
            Arrival arrival;
            NextStatus status = NextStatus::Timeout;
            try {
                status = m.source.next(m.options.pollTimeoutMs, arrival.frame);
            } catch (const std::exception& e) {
                std::lock_guard lock(m.mutex);
                ++m.stats.received;
                ++m.stats.failed;
                m.readErrors.push_back(e.what());
                continue;
            }
            if (status == NextStatus::End) break;
            if (status == NextStatus::Timeout) continue;
            arrival.arrivalMs = clock->nowMs();
            const double readMs = arrival.frame.readMs;
            // A dropped frame's cube dies here and its buffer goes back to the shared pool, which the
            // source's next read takes it from.
            const bool dropped = m.queue.push(std::move(arrival)).has_value();
            std::lock_guard lock(m.mutex);
            m.stats.dropped += dropped ? 1 : 0;
            m.readMs += readMs;
            ++m.stats.received;  // after the push: received counts frames already handed over
            m.stats.lostAtSource = m.source.lostFrames();
            if (m.options.maxFrames > 0 && m.stats.received >= m.options.maxFrames) break;
        }
        try {
            m.source.stop();
        } catch (const std::exception& e) {
            std::lock_guard lock(m.mutex);
            m.readErrors.push_back(std::string("stopping the source: ") + e.what());
        }
        {
            std::lock_guard lock(m.mutex);
            m.stats.lostAtSource = m.source.lostFrames();
        }
        m.queue.close();
    });

    std::vector<double> latencies;
    double firstArrivalMs = -1, lastStitchMs = -1;
    while (std::optional<Arrival> item = m.queue.pop()) {
        if (stopRequested()) {
            std::lock_guard lock(m.mutex);
            ++m.stats.dropped;  // the frame was waiting when the run was stopped
            continue;
        }
        Frame& frame = item->frame;
        if (firstArrivalMs < 0) firstArrivalMs = item->arrivalMs;
        if (!result.map)
            result.map.emplace(UtmZone::forPoint(frame.pose.latitudeDeg, frame.pose.longitudeDeg),
                               mapClassesFor(m.library));
        std::optional<SpectralLibrary> newLibrary;
        {
            std::lock_guard lock(m.mutex);
            newLibrary.swap(m.pendingLibrary);
        }
        if (newLibrary) {  // from this frame on
            m.library = std::move(*newLibrary);
            m.processor = std::make_unique<FrameProcessor>(m.library, m.registry, m.options.process);
            result.map->setClasses(mapClassesFor(m.library));
        }
        FrameOutcome outcome;
        outcome.frameId = frame.id;
        std::vector<std::uint16_t> labels;
        try {
            outcome = m.processor->process(frame.cube, camera, frame.id, frame.timeUtcMs, frame.pose,
                                           *result.map, result.times, onFrame_ ? &labels : nullptr);
        } catch (const std::exception& e) {
            outcome.ok = false;
            outcome.error = "frame " + std::to_string(frame.id) + " (" + frame.origin + "): " + e.what();
            result.errors.push_back(outcome.error);
        }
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
        if (onFrame_)
            onFrame_(LiveFrameEvent{result.frames.back(), *result.map, snapshot, latencyMs, m.queue.size(),
                                    &frame.cube, &labels});
    }
    // pop() ends only once the reader has closed the queue and it is empty: nothing is left in it.
    reader.join();

    std::lock_guard lock(m.mutex);
    if (m.startError) std::rethrow_exception(m.startError);
    for (std::string& e : m.readErrors) result.errors.push_back(std::move(e));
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
