#include "app/sim/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/angles.h"
#include "core/control/faults.h"
#include "core/geometry/clearance.h"
#include "core/planning/plan_following.h"
#include "core/session/event_payloads.h"

// What watches the closed loop of a simulated run: the watchdogs the console also has
// (camera stall, planner not answering, no safe path ahead), the end of the insertion, the
// hold of the arm after it, and the score on the truth.
namespace needlesteer::sim {

// The end of the insertion (issue 9, "emergency stop"): STOP goes to the loop, which
// goes on holding the arm for hold_s. Measured on the truth, as a reviewer would watch the
// real arm: cycles until both commands are zero, then any motion after settle_s.
void ClosedLoop::hold(double dt) {
    channels_->commands.tryPush(SteeringCommand::Stop);
    const double end_t = t_;
    JointVector settled = rig_.viper().truePositions();
    double settled_depth = rig_.truth().depth_mm;
    bool zero = false;
    const long cycles = std::max(1L, std::lround(options_.hold_s / dt));
    for (long i = 1; i <= cycles; ++i) {
        t_ = end_t + i * dt;
        cycle(dt);
        const TelemetrySample& s = loop_.lastSample();
        if (!zero) {
            result_.stop_cycles = static_cast<int>(i);
            zero = s.nu_mm_s == 0.0 && s.omega_rad_s == 0.0;
        }
        if (t_ - end_t < options_.settle_s) {
            settled = rig_.viper().truePositions();
            settled_depth = rig_.truth().depth_mm;
            continue;
        }
        const JointVector& q = rig_.viper().truePositions();
        for (int j = 0; j < 6; ++j) {
            result_.hold_joint_motion_deg =
                std::max(result_.hold_joint_motion_deg, radToDeg(std::abs(q[j] - settled[j])));
        }
        result_.hold_depth_change_mm =
            std::max(result_.hold_depth_change_mm, std::abs(rig_.truth().depth_mm - settled_depth));
    }
    if (!zero) {
        result_.stop_cycles = -1;  // never zero: reported, never hidden
    }
    t_ = end_t;
}

void ClosedLoop::reportFault(const std::string& kind, const std::string& message) {
    result_.faults.push_back(kind);
    record(faultEvent(t_, kind, message));
}

// Camera frames stopping (frozen-camera, drop-frames): with any feedback the operator
// steers by the image, so as in the console a second without a frame pauses (the run
// ends, the operator would have to resume) or, with continue_on_camera_stall, warns.
void ClosedLoop::checkCameraStall() {
    if (options_.feedback == FeedbackMode::None || stall_reported_ || !rig_.truth().inserted ||
        t_ - last_delivered_frame_t_ < kCameraStallS) {
        return;
    }
    stall_reported_ = true;
    const bool go_on = options_.continue_on_camera_stall;
    reportFault("camera_stall",
                std::string(go_on ? "continuing on the model" : "paused") +
                    ": no camera frame for " +
                    std::to_string(std::lround((t_ - last_delivered_frame_t_) * 1000.0)) + " ms");
    if (!go_on) {
        result_.end_reason = "paused: camera_stall";
    }
}

double ClosedLoop::plannerLimitS() const {
    return 2.0 * scenario_.planner.time_limit_s + kPlannerGraceS;
}

// A hung planner (planner-hang): a replan asked for during the hang gets no answer; the
// plan in force stays, the watchdog reports it after its limit, and the latest request is
// answered once the planner is back (the console's latest-request-wins).
void ClosedLoop::checkPlanner(const TelemetrySample& sample) {
    if (!unanswered_since_) {
        return;
    }
    if (!planner_warned_ && t_ - *unanswered_since_ >= plannerLimitS()) {
        planner_warned_ = true;
        reportFault("planner_timeout", "no answer for " + std::to_string(t_ - *unanswered_since_) +
                                           " s; the plan in force stays");
    }
    if (!injections_.plannerHung(t_)) {
        unanswered_since_.reset();
        planner_warned_ = false;
        replanFrom(modelTip(sample), sample.insertion_depth_mm, "planner answered");
    }
}

// True when the plan in force after the update reaches the target.
// While no path from the tip has been found (the last plan kept, section IV-A), the needle
// follows that plan's curvatures from where the system believes the tip is. Every
// millimetre: if that path enters an obstacle or leaves the workspace within the next
// kStopLookaheadMm, stop, as an operator would, rather than cut into it. Further away,
// the next replans may still find a way.
void ClosedLoop::checkStalePlan(double depth, const TelemetrySample& sample) {
    if (!options_.stop_without_safe_path || !stale_plan_ || depth < next_stale_check_mm_) {
        return;
    }
    next_stale_check_mm_ = depth + 1.0;
    // The model tip restarts from every observation (SteeringCycle::observeTip): the
    // system's best belief of the tip now.
    if (followingIsSafe(plan_, modelTip(sample), depth, zeroMarginValidator(), kStopLookaheadMm)) {
        return;
    }
    // Danger ahead: one more replan from the tip now, before stopping.
    if (replanFrom(modelTip(sample), depth, "no safe path ahead")) {
        trigger_.replanned(depth, true);
        return;
    }
    if (!followingIsSafe(plan_, modelTip(sample), depth, zeroMarginValidator(), kStopLookaheadMm)) {
        result_.end_reason = "stopped: no collision-free path from the tip";
        record(logEvent(t_, "error", result_.end_reason + " (" + stale_message_ + ")"));
    }
}

ArcMotionValidator ClosedLoop::zeroMarginValidator() {
    zero_margin_checker_ =
        std::make_unique<StateValidityChecker>(problem_.workspace, problem_.obstacles, 0.0);
    return ArcMotionValidator(*zero_margin_checker_);
}

void ClosedLoop::watchTruth(double depth) {
    const NeedleTruth& truth = rig_.truth();
    const double c = obstacleClearance(truth.tip.position, problem_.obstacles);
    result_.min_clearance_mm = std::min(result_.min_clearance_mm, c);
    if (c < 0.0) {
        result_.collided = true;
    }
    if (options_.keep_traces && depth >= next_trace_depth_) {
        next_trace_depth_ += 1.0;
        SimulationTracePoint p;
        p.depth_mm = depth;
        p.true_tip = truth.tip.position;
        p.error_to_target_mm = (truth.tip.position - problem_.target.position).norm();
        p.deviation_mm = (truth.tip.position - plan_.at(depth).position).norm();
        result_.trace.push_back(p);
    }
}

// The insertion ends on the system's own belief (section VI-B): the depth has reached
// the length of the plan in force; or at the needle's max depth, when the tip leaves the
// phantom's workspace, on a fault, or at the hard time limit.
void ClosedLoop::checkEnd(double depth) {
    if (cycle_.faults() != 0) {
        result_.end_reason = "fault: " + faultNames(cycle_.faults());
    } else if (!result_.end_reason.empty()) {
        // paused by a watchdog above
    } else if (injections_.operatorStops(t_)) {
        result_.end_reason = "stopped: operator";
        record(logEvent(t_, "info", "STOP pressed by the operator"));
    } else if (cycle_.insertionComplete() || depth >= plan_.endDepthMm()) {
        result_.end_reason = "plan_complete";
    } else if (depth >= scenario_.needle.max_depth_mm) {
        result_.end_reason = "max_depth";
    } else if (borderClearance(rig_.truth().tip.position, problem_.workspace) < 0.0) {
        result_.end_reason = "left_workspace";
    } else if (t_ >= options_.max_sim_time_s) {
        result_.end_reason = "time_limit";
    }
}

void ClosedLoop::score() {
    const Eigen::Vector2d tip = rig_.truth().tip.position;
    result_.final_error_mm = (tip - problem_.target.position).norm();
    result_.reached = result_.planned && result_.final_error_mm <= problem_.target.radius_mm;
    result_.sim_time_s = t_;
}

SimulationResult ClosedLoop::finish(std::chrono::steady_clock::time_point wall_start) {
    result_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result_;
}
}  // namespace needlesteer::sim
