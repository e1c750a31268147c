#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/angles.h"
#include "core/control/faults.h"
#include "core/geometry/clearance.h"
#include "core/scenario/scenario_events.h"
#include "core/session/event_payloads.h"
#include "sim/closed_loop.h"

// ClosedLoop: the world's side of a simulated run -- the camera and the operator looking at
// it, the scenario's events, the truth watched for the score, how the run ends, the hold of
// the arm after it, and the score.
namespace needlesteer::sim {

double obstacleClearance(const Eigen::Vector2d& p, const std::vector<Obstacle>& obstacles) {
    double c = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : obstacles) {
        c = std::min(c, clearance(p, o));
    }
    return c;
}

// The scenario's events change the world (and so the camera image) at their depths; the
// procedure sees the change at its next step, as the operator sees it on the screen and
// edits the scene (or the system picks it up from the image).
void ClosedLoop::applyEventsUpTo(double depth) {
    bool obstacles = false, target = false;
    while (next_event_ < events_.size() && events_[next_event_].at_depth_mm <= depth) {
        const ScenarioEvent& e = events_[next_event_];
        applyScenarioEvent(e, scenario_.target, scenario_.obstacles);
        (std::holds_alternative<Eigen::Vector2d>(e.action) ? target : obstacles) = true;
        ++next_event_;
    }
    if (!obstacles && !target) {
        return;
    }
    if (vision_) {
        vision_->setObstacles(scenario_.obstacles);
    }
    pending_edit_ =
        ScenarioEdit{scenario_, obstacles ? ScenarioPart::Obstacles : ScenarioPart::Target};
}

// See SimulationOptions::min_frame_depth_step_mm. Operator feedback looks at every frame.
bool ClosedLoop::frameShowsNews(double depth) {
    if (options_.min_frame_depth_step_mm <= 0.0) {
        return true;
    }
    if (last_frame_t_ && depth - last_frame_depth_ < options_.min_frame_depth_step_mm &&
        t_ - *last_frame_t_ < options_.max_frame_gap_s) {
        return false;
    }
    last_frame_t_ = t_;
    last_frame_depth_ = depth;
    return true;
}

// One camera frame, delivered to the procedure at its next step. With operator feedback the
// simulated operator looks at it -- the needle as it really is, against the plan drawn over
// it -- and may click; with tracking the frame is rendered, rectified and tracked.
void ClosedLoop::captureFrame(double depth, const TelemetrySample& sample) {
    if (options_.feedback == FeedbackMode::None) {
        return;  // the open-loop baseline has no camera: nothing arms its watchdog
    }
    const NeedleTruth& truth = world_->truth();
    FrameObservation frame;  // untracked: it arrives, and shows nothing the procedure uses
    if (options_.feedback == FeedbackMode::Operator && truth.inserted) {
        const Configuration expected = host_->supervisor().planInForce().at(depth);
        if (const auto click = operator_.consider(truth.tip, expected, depth)) {
            pending_commands_.push_back(OperatorCommand::correctTip(*click));
        }
    } else if (options_.feedback == FeedbackMode::Tracking && truth.inserted &&
               frameShowsNews(depth)) {
        ++result_.frames;
        frame = vision_->observe(world_->needlePolyline(), t_, depth, sample);
        if (session_) {
            session_->frame(vision_->lastRectified(), t_, result_.frames);
        }
    }
    pending_frames_.push_back(frame);
}

void ClosedLoop::watchTruth(double depth) {
    const NeedleTruth& truth = world_->truth();
    const double c = obstacleClearance(truth.tip.position, scenario_.obstacles);
    result_.min_clearance_mm = std::min(result_.min_clearance_mm, c);
    if (c < 0.0) {
        result_.collided = true;
    }
    if (options_.keep_traces && depth >= next_trace_depth_) {
        next_trace_depth_ += 1.0;
        SimulationTracePoint p;
        p.depth_mm = depth;
        p.true_tip = truth.tip.position;
        p.error_to_target_mm = (truth.tip.position - scenario_.target.position).norm();
        p.deviation_mm =
            (truth.tip.position - host_->supervisor().planInForce().at(depth).position).norm();
        result_.trace.push_back(p);
    }
}

// The run ends when the procedure ends the insertion (its phase says how) or, on the world's
// side, when the needle leaves the phantom's workspace or the hard time limit is reached.
std::string ClosedLoop::endReason() const {
    const InsertionSupervisor& procedure = host_->supervisor();
    const std::string last_fault = result_.faults.empty() ? "fault" : result_.faults.back();
    switch (procedure.phase()) {
        case RunPhase::Editing:
            if (!procedure.planFailure().empty()) {
                return "no_plan: " + procedure.planFailure();
            }
            break;
        case RunPhase::Done:
            return "plan_complete";
        case RunPhase::Faulted: {
            const std::uint32_t faults = rig_->steeringCycle().faults();
            return "fault: " + (faults != 0 ? faultNames(faults) : last_fault);
        }
        case RunPhase::Stopped:
            if (interrupted_) {
                return "stopped: interrupted";
            }
            return stop_requested_ ? "stopped: operator"
                                   : "stopped: no collision-free path from the tip";
        case RunPhase::Paused:
            return "paused: " + last_fault;
        default:
            break;
    }
    if (borderClearance(world_->truth().tip.position, scenario_.workspace) < 0.0) {
        return "left_workspace";
    }
    if (t_ >= options_.max_sim_time_s) {
        return "time_limit";
    }
    return {};
}

// After the end, STOP goes to the procedure (the operator presses it, whatever ended the
// run), and the loop goes on holding the arm for hold_s, the procedure still stepped. Measured
// on the truth, as a reviewer would watch the real arm: cycles until both commands are zero,
// then any motion after settle_s.
void ClosedLoop::hold(double dt) {
    stepHost({OperatorCommand::of(OperatorCommand::Kind::Stop)});
    const double end_t = t_;
    const std::uint32_t faults_at_end = rig_->steeringCycle().faults();
    JointVector settled = world_->viper().truePositions();
    double settled_depth = world_->truth().depth_mm;
    bool zero = false;
    const long cycles = std::max(1L, std::lround(options_.hold_s / dt));
    double next_step_t = end_t + options_.policy.step_period_s;
    for (long i = 1; i <= cycles; ++i) {
        t_ = end_t + i * dt;
        rig_->step(t_, dt);
        const TelemetrySample& s = rig_->steeringCycle().lastSample();
        if (t_ + 1e-12 >= next_step_t) {
            next_step_t += options_.policy.step_period_s;
            stepHost({});
        }
        if (!zero) {
            result_.stop_cycles = static_cast<int>(i);
            zero = s.nu_mm_s == 0.0 && s.omega_rad_s == 0.0;
        }
        if (t_ - end_t < options_.settle_s) {
            settled = world_->viper().truePositions();
            settled_depth = world_->truth().depth_mm;
            continue;
        }
        const JointVector& q = world_->viper().truePositions();
        for (int j = 0; j < 6; ++j) {
            result_.hold_joint_motion_deg =
                std::max(result_.hold_joint_motion_deg, radToDeg(std::abs(q[j] - settled[j])));
        }
        result_.hold_depth_change_mm = std::max(result_.hold_depth_change_mm,
                                                std::abs(world_->truth().depth_mm - settled_depth));
    }
    if (!zero) {
        result_.stop_cycles = -1;  // never zero: reported, never hidden
    }
    // A fault the control loop latched while holding, after the procedure ended: the
    // procedure no longer watches, so the run reports it itself.
    const std::uint32_t new_faults = rig_->steeringCycle().faults() & ~faults_at_end;
    if (new_faults != 0) {
        result_.faults.push_back(faultNames(new_faults));
        if (session_) {
            session_->event(
                faultEvent(t_, faultNames(new_faults), "latched while holding after the end"));
        }
    }
    t_ = end_t;
}

void ClosedLoop::score() {
    const Eigen::Vector2d tip = world_->truth().tip.position;
    result_.final_error_mm = (tip - scenario_.target.position).norm();
    // The camera sees the plane; the needle may have left it (a misaligned bevel).
    result_.out_of_plane_mm = world_->truth().out_of_plane_mm;
    result_.arc_length_mm = world_->truth().arc_length_mm;
    result_.reached = result_.planned && result_.final_error_mm <= scenario_.target.radius_mm;
    result_.sim_time_s = t_;
    const InsertionSupervisor& procedure = host_->supervisor();
    result_.updates = procedure.tipUpdates();
    result_.replans = procedure.replans();
    result_.curvature_ratio = procedure.curvatureRatio();
}

SimulationResult ClosedLoop::finish(std::chrono::steady_clock::time_point wall_start) {
    result_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return result_;
}

}  // namespace needlesteer::sim
