#pragma once
// A monotonic clock that can be replaced in tests, so code that waits (a replay keeping its recorded
// times) is tested without sleeping or timing anything.
#include <memory>

namespace spectramap {

class Clock {
  public:
    virtual ~Clock() = default;
    virtual double nowMs() const = 0;        // monotonic milliseconds from an arbitrary origin
    virtual void sleepForMs(double ms) = 0;  // returns at once for ms <= 0
};

// The process's steady clock (std::chrono::steady_clock, std::this_thread::sleep_for); shared, stateless.
std::shared_ptr<Clock> steadyClock();

// A clock that only moves when slept on: sleepForMs(ms) advances it by ms and returns at once.
class ManualClock : public Clock {
  public:
    double nowMs() const override { return nowMs_; }
    void sleepForMs(double ms) override {
        if (ms > 0) nowMs_ += ms;
    }
    void advanceMs(double ms) { nowMs_ += ms; }

  private:
    double nowMs_ = 0;
};

}  // namespace spectramap
