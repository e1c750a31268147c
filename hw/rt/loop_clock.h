#pragma once

#include <cstdint>

// The clock of the real-time loop, injectable so that tests can make wake-ups late on
// purpose and check what the loop does then (no test ever waits on real time).
namespace needlesteer {

class LoopClock {
  public:
    virtual ~LoopClock() = default;
    virtual std::int64_t nowNs() = 0;
    // Sleeps until the absolute time `deadline_ns` (returns at once if it has passed).
    virtual void sleepUntilNs(std::int64_t deadline_ns) = 0;
};

// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME): absolute deadlines, so the period does
// not drift by the cycle's own work time; a signal interrupting the sleep resumes it.
class MonotonicClock : public LoopClock {
  public:
    std::int64_t nowNs() override;
    void sleepUntilNs(std::int64_t deadline_ns) override;
};

}  // namespace needlesteer
