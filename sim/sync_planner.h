#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "core/procedure/arc_rrt_backend.h"
#include "core/procedure/plan_request.h"

// The simulator's planner port: the procedure's planning backend (core/procedure/
// arc_rrt_backend.h, stopping on iterations only, so that a seed gives the same plans on any
// machine), answering in simulated time. An answer is computed when asked and delivered at
// the first step of the procedure that is at least `latency_s` after the request, and never
// in the step that asked (as the console's planner thread answers between two steps at the
// earliest). A hung planner (the planner-hang fault) answers nothing while hung, and then
// only the latest request, computed as it was asked: the console's latest-request-wins.
namespace needlesteer::sim {

class SyncPlanner : public PlannerPort {
  public:
    explicit SyncPlanner(ArcRrtBackendOptions options = {}, double latency_s = 0.0);

    // While it returns true for the step's time, the planner does not answer.
    void setHung(std::function<bool(double t_s)> hung) { hung_ = std::move(hung); }

    void request(const PlanRequest& request) override;
    void cancel() override;
    void takeAnswers(double t_s, std::vector<PlanOutcome>& out) override;

  private:
    struct Pending {
        double asked_s = 0.0;
        PlanOutcome answer;
    };
    ArcRrtBackend backend_;
    double latency_s_;
    std::function<bool(double)> hung_;
    double now_s_ = 0.0;  // the time of the current step (takeAnswers comes first in a step)
    std::optional<PlanRequest> waiting_;  // asked while hung: the latest only
    double waiting_since_s_ = 0.0;
    std::deque<Pending> pending_;
};

}  // namespace needlesteer::sim
