#include "sim/sync_planner.h"

#include <atomic>

namespace needlesteer::sim {

namespace {

ArcRrtBackendOptions simulated(ArcRrtBackendOptions options) {
    options.clock = PlanningClock::IterationsOnly;
    return options;
}

}  // namespace

SyncPlanner::SyncPlanner(ArcRrtBackendOptions options, double latency_s)
    : backend_(simulated(options)), latency_s_(latency_s) {}

void SyncPlanner::request(const PlanRequest& request) {
    pending_.clear();  // the latest request wins: earlier answers are never delivered
    if (hung_ && hung_(now_s_)) {
        waiting_ = request;
        waiting_since_s_ = now_s_;
        return;
    }
    waiting_.reset();
    static const std::atomic<bool> kNeverCancelled{false};
    pending_.push_back({now_s_, backend_.plan(request, kNeverCancelled)});
}

void SyncPlanner::cancel() {
    pending_.clear();
    waiting_.reset();
}

void SyncPlanner::takeAnswers(double t_s, std::vector<PlanOutcome>& out) {
    now_s_ = t_s;
    if (waiting_ && !(hung_ && hung_(t_s))) {
        static const std::atomic<bool> kNeverCancelled{false};
        pending_.push_back({waiting_since_s_, backend_.plan(*waiting_, kNeverCancelled)});
        waiting_.reset();
    }
    while (!pending_.empty() && t_s > pending_.front().asked_s &&
           t_s >= pending_.front().asked_s + latency_s_ - 1e-12) {
        out.push_back(std::move(pending_.front().answer));
        pending_.pop_front();
    }
}

}  // namespace needlesteer::sim
