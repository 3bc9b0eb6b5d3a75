#pragma once
// Progress and cancellation passed down the pipeline (after QGIS's QgsFeedback): stages report progress and
// poll isCanceled(); callers (CLI progress bar, GUI worker) observe it. Thread-safe.
#include <atomic>
#include <functional>
#include <string>

namespace spectramap {

class Feedback {
  public:
    using ProgressCallback = std::function<void(double percent)>;

    void cancel() { canceled_.store(true, std::memory_order_relaxed); }
    bool isCanceled() const { return canceled_.load(std::memory_order_relaxed); }

    // percent in 0..100; the callback runs on the reporting thread.
    void setProgress(double percent) {
        progress_.store(percent, std::memory_order_relaxed);
        if (callback_) callback_(percent);
    }
    double progress() const { return progress_.load(std::memory_order_relaxed); }
    void setProgressCallback(ProgressCallback callback) { callback_ = std::move(callback); }

  private:
    std::atomic<bool> canceled_{false};
    std::atomic<double> progress_{0.0};
    ProgressCallback callback_;
};

// Thrown by stages that stop because feedback->isCanceled().
struct Canceled {};

// Between two stages: stops there when a cancel was asked (feedback may be null).
inline void throwIfCanceled(const Feedback* feedback) {
    if (feedback && feedback->isCanceled()) throw Canceled{};
}

}  // namespace spectramap
