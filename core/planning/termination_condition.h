#pragma once

#include <atomic>
#include <chrono>
#include <limits>

#include "core/planning/plan.h"
#include "core/scenario/scenario.h"

// When a planner must stop, as OMPL's PlannerTerminationCondition: a time limit, an
// iteration limit, and a cancel flag another thread may raise at any time (the console's
// "latest request wins": a newer request cancels the running one). The clock starts when
// the planner starts solving, not when the condition is made.
namespace needlesteer {

class TerminationCondition {
  public:
    using Clock = std::chrono::steady_clock;

    TerminationCondition(double time_limit_s, long max_iterations,
                         const std::atomic<bool>* cancel = nullptr)
        : time_limit_s_(time_limit_s), max_iterations_(max_iterations), cancel_(cancel) {}

    static TerminationCondition fromSettings(const PlannerSettings& settings,
                                             const std::atomic<bool>* cancel = nullptr) {
        return TerminationCondition(settings.time_limit_s, settings.max_iterations, cancel);
    }
    // No limit but the cancel flag (for tests that must not depend on the machine's speed).
    static TerminationCondition iterationsOnly(long max_iterations) {
        return TerminationCondition(std::numeric_limits<double>::infinity(), max_iterations);
    }

    // The reason to stop after `iterations` since `started`, or PlanFailure::none.
    PlanFailure check(long iterations, Clock::time_point started) const {
        if (cancel_ != nullptr && cancel_->load(std::memory_order_relaxed)) {
            return PlanFailure::cancelled;
        }
        if (iterations >= max_iterations_) {
            return PlanFailure::iteration_limit;
        }
        if (std::chrono::duration<double>(Clock::now() - started).count() >= time_limit_s_) {
            return PlanFailure::timeout;
        }
        return PlanFailure::none;
    }

    double timeLimitS() const { return time_limit_s_; }
    long maxIterations() const { return max_iterations_; }

  private:
    double time_limit_s_;
    long max_iterations_;
    const std::atomic<bool>* cancel_;
};

}  // namespace needlesteer
