#pragma once

#include <chrono>

// The session clock: seconds since an origin on std::chrono::steady_clock. Every time in a
// session is on this clock, the telemetry's t_s included, so the app gives the control loop
// and the recorder the same origin. Producers that stamp with steady_clock (the camera's
// capture time, a click) convert here; the simulator, which runs in simulated time, gives
// its own seconds directly.
namespace needlesteer {

class SessionClock {
  public:
    using Clock = std::chrono::steady_clock;

    explicit SessionClock(Clock::time_point origin = Clock::now()) : origin_(origin) {}

    double seconds(Clock::time_point t) const {
        return std::chrono::duration<double>(t - origin_).count();
    }
    double now() const { return seconds(Clock::now()); }
    Clock::time_point origin() const { return origin_; }

  private:
    Clock::time_point origin_;
};

}  // namespace needlesteer
