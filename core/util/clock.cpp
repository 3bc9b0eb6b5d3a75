#include "util/clock.h"

#include <chrono>
#include <thread>

namespace spectramap {

namespace {

class SteadyClock : public Clock {
  public:
    double nowMs() const override {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
            .count();
    }
    void sleepForMs(double ms) override {
        if (ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    }
};

}  // namespace

std::shared_ptr<Clock> steadyClock() {
    static const std::shared_ptr<Clock> clock = std::make_shared<SteadyClock>();
    return clock;
}

}  // namespace spectramap
