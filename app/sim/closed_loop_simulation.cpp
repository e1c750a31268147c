#include "app/sim/closed_loop_simulation.h"
#include "app/sim/closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/sim/simulated_operator.h"
#include "app/sim/simulated_vision.h"
#include "app/sim/simulation_recording.h"
#include "core/common/angles.h"
#include "core/control/steering_cycle.h"
#include "core/geometry/clearance.h"
#include "core/needle/click_heading_fusion.h"
#include "core/needle/curvature_ratio_estimator.h"
#include "core/needle/unicycle_model.h"
#include "core/planning/adaptive_replanner.h"
#include "core/planning/plan_following.h"
#include "core/planning/planning_problem.h"
#include "core/planning/reference_selector.h"
#include "core/planning/replan_trigger.h"
#include "core/planning/termination_condition.h"
#include "core/planning/validity_checker.h"
#include "core/session/event_payloads.h"
#include "hw/robot/robot.h"
#include "hw/robot/simulated_rig.h"
#include "hw/robot/steering_loop.h"

namespace needlesteer::sim {

const char* toString(FeedbackMode mode) {
    switch (mode) {
        case FeedbackMode::None:
            return "none";
        case FeedbackMode::Operator:
            return "operator";
        case FeedbackMode::Tracking:
            return "tracking";
    }
    return "?";
}

bool parseFeedbackMode(const std::string& text, FeedbackMode* mode) {
    for (FeedbackMode m : {FeedbackMode::None, FeedbackMode::Operator, FeedbackMode::Tracking}) {
        if (text == toString(m)) {
            *mode = m;
            return true;
        }
    }
    return false;
}

namespace {

// The scenario as the simulator runs it: a simulation block always present (the format's
// defaults when the file has none), seeded by the run's seed.
Scenario simulatedScenario(const Scenario& scenario, std::uint64_t seed) {
    Scenario s = scenario;
    if (!s.simulation) {
        SimulationTruth truth;
        truth.kappa_max_true_per_mm = s.needle.kappa_max_per_mm;
        s.simulation = truth;
    }
    s.simulation->seed = seed;
    return s;
}

std::vector<Eigen::Vector2d> samplePlan(const Plan& plan) {
    std::vector<Eigen::Vector2d> points;
    const double length = plan.lengthMm();
    const int n = std::max(2, static_cast<int>(std::ceil(length)) + 1);
    for (int i = 0; i < n; ++i) {
        const double d = plan.start_depth_mm + length * i / (n - 1);
        points.push_back(plan.at(d).position);
    }
    return points;
}

}  // namespace

double obstacleClearance(const Eigen::Vector2d& p, const std::vector<Obstacle>& obstacles) {
    double c = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : obstacles) {
        c = std::min(c, clearance(p, o));
    }
    return c;
}

ClosedLoop::ClosedLoop(const Scenario& scenario, const SimulationOptions& options)
    : scenario_(simulatedScenario(scenario, options.seed)),
      options_(options),
      rig_(scenario_),
      robot_(rig_),
      cycle_(rig_.arm(), rig_.steeringConfig()),
      channels_(std::make_unique<SteeringChannels>()),
      loop_(robot_, cycle_, *channels_),
      problem_(PlanningProblem::fromScenario(scenario_)),
      selector_(scenario_.needle.kappa_max_per_mm),
      operator_(operatorPolicy(), options.seed ^ 0x6f70657261746f72ULL),
      click_fusion_(scenario_.entry.position, clickFusionSettings()),
      injections_(options.injections, options.seed) {
    if (!robot_.configure() || !robot_.activate()) {
        throw std::runtime_error("the simulated rig refused to configure or activate");
    }
    injections_.update(0.0, 0.0, rig_.viper());
    result_.injected = describe(options.injections);
    kappa_identified_ = scenario_.needle.kappa_max_per_mm;
    result_.feedback = options.feedback;
    result_.seed = options.seed;
    events_ = scenario_.simulation->events;
    std::stable_sort(events_.begin(), events_.end(),
                     [](const ScenarioEvent& a, const ScenarioEvent& b) {
                         return a.at_depth_mm < b.at_depth_mm;
                     });
    if (options.feedback == FeedbackMode::Tracking) {
        vision_ = std::make_unique<SimulatedVision>(scenario_, options);
    }
    if (!options.record_file.empty()) {
        recording_ = std::make_unique<SimulationRecording>(
            options.record_file, scenario_, toString(options.feedback), options.seed,
            options.control_rate_hz, vision_ ? vision_->pixelsPerMm() : 0.0);
    }
}

SimulationResult ClosedLoop::run() {
    const auto wall_start = std::chrono::steady_clock::now();
    if (injections_.plannerHung(0.0)) {
        // No answer to the initial plan: the console abandons it after the watchdog's
        // limit (ProcedureController::checkPlanner).
        t_ = plannerLimitS();
        reportFault("planner_timeout",
                    "no answer to the initial plan for " + std::to_string(t_) + " s");
        result_.end_reason = "no_plan: planner_timeout";
        score();
        if (recording_) {
            recording_->finish(result_.end_reason, result_.final_error_mm);
        }
        return finish(wall_start);
    }
    const ReplanResult first = replanner_.plan(problem_, termination());
    if (first.plan.empty() || !first.reaches_target) {
        result_.planned = false;
        result_.end_reason = std::string("no_plan: ") + toString(first.reason);
        score();
        record(logEvent(0.0, "error", "no plan: " + first.message));
        if (recording_) {
            recording_->finish(result_.end_reason, result_.final_error_mm);
        }
        return finish(wall_start);
    }
    result_.planned = true;
    adopt(first, "initial");
    record(runEvent(0.0, EventKind::Start,
                    "simulate --feedback " + std::string(toString(options_.feedback))));

    const double dt = 1.0 / options_.control_rate_hz;
    const double frame_period = 1.0 / options_.camera_fps;
    double next_frame_t = frame_period;
    channels_->commands.tryPush(SteeringCommand::Start);
    result_.min_clearance_mm = obstacleClearance(rig_.truth().tip.position, problem_.obstacles);

    long k = 0;
    while (result_.end_reason.empty()) {
        ++k;
        t_ = k * dt;
        cycle(dt);
        const TelemetrySample& sample = loop_.lastSample();
        const double depth = sample.insertion_depth_mm;
        injections_.update(t_, depth, rig_.viper());

        // (2) with the identified kappa_max: what the duty cycle in force asks of the
        // needle, for the curvature-ratio fit and the click-heading chord.
        const double commanded =
            effectiveCurvature(kappa_identified_, sample.dc_reference, sample.direction);
        curvature_fit_.addCommanded(depth - last_depth_, commanded);
        click_fusion_.addCommanded(depth - last_depth_, commanded);
        last_depth_ = depth;
        applyEventsUpTo(depth, sample);
        checkStalePlan(depth, sample);
        watchTruth(depth);
        if (t_ + 1e-12 >= next_frame_t) {
            next_frame_t += frame_period;
            if (!injections_.frameLost(t_)) {
                last_delivered_frame_t_ = t_;
                stall_reported_ = false;
                if (frameShowsNews(depth)) {
                    feedback(depth, sample);
                }
            }
        }
        checkCameraStall();
        checkPlanner(sample);
        checkEnd(depth);
        if (options_.realtime) {
            std::this_thread::sleep_until(
                wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(t_)));
        }
    }
    const double end_t = t_;
    if (cycle_.faults() != 0) {
        reportFault(faultNames(cycle_.faults()), result_.end_reason);
    }
    const std::uint32_t faults_at_end = cycle_.faults();
    hold(dt);
    if ((cycle_.faults() & ~faults_at_end) != 0) {  // latched while holding
        reportFault(faultNames(cycle_.faults() & ~faults_at_end), "while holding after the end");
    }
    result_.insertion_depth_mm = loop_.lastSample().insertion_depth_mm;
    score();
    record(runEvent(end_t, EventKind::Stop, result_.end_reason, result_.final_error_mm));
    if (recording_) {
        recording_->finish(result_.end_reason, result_.final_error_mm);
    }
    return finish(wall_start);
}

void ClosedLoop::cycle(double dt) {
    loop_.runCycle(t_, dt);
    channels_->telemetry.drain([this](const TelemetrySample& s) {
        if (recording_) {
            recording_->telemetry(s);
        }
    });
}

OperatorPolicy ClosedLoop::operatorPolicy() const {
    OperatorPolicy p;
    p.click_noise_mm = scenario_.simulation->click_noise_mm;
    p.click_angle_noise_deg = scenario_.simulation->click_angle_noise_deg;
    return p;
}

ClickHeadingFusionSettings ClosedLoop::clickFusionSettings() const {
    ClickHeadingFusionSettings f;
    f.click_position_sigma_mm = std::max(0.05, scenario_.simulation->click_noise_mm);
    f.click_heading_sigma_rad =
        degToRad(std::max(0.1, scenario_.simulation->click_angle_noise_deg));
    return f;
}

// Planning in the simulator stops on iterations only, never on the wall clock, so that
// the same seed gives the same numbers on any machine and under any load.
TerminationCondition ClosedLoop::termination() const {
    return TerminationCondition::iterationsOnly(
        std::max<long>(1, scenario_.planner.max_iterations));
}

// A plan in force: its schedule goes to the control loop, its shape to the traces.
void ClosedLoop::adopt(const ReplanResult& r, const std::string& reason) {
    plan_ = r.plan;
    const DutyCycleSchedule schedule = selector_.schedule(plan_);
    channels_->schedule.publish(schedule);
    record(planEvent(t_, recordedPlan(plan_, schedule, reason, r.time_ms), reason != "initial"));
    if (options_.keep_traces) {
        result_.plans.push_back(samplePlan(plan_));
    }
}

void ClosedLoop::record(const SessionEvent& e) {
    if (recording_) {
        recording_->event(e);
    }
}

bool ClosedLoop::replanFrom(const Configuration& tip, double depth, const std::string& reason) {
    if (injections_.plannerHung(t_)) {
        if (!unanswered_since_) {
            unanswered_since_ = t_;
        }
        return false;
    }
    problem_.start = tip;
    problem_.start_depth_mm = depth;
    const ReplanResult r = replanner_.update(problem_, termination());
    if (r.outcome == ReplanOutcome::adjusted || r.outcome == ReplanOutcome::replanned ||
        r.outcome == ReplanOutcome::planned || r.outcome == ReplanOutcome::closest_approach) {
        ++result_.replans;
        adopt(r, reason);
    }
    stale_plan_ = r.outcome == ReplanOutcome::kept_previous;
    stale_message_ = r.message;
    return r.reaches_target;
}

Configuration ClosedLoop::modelTip(const TelemetrySample& s) {
    Configuration c;
    c.position = {s.model_tip_x_mm, s.model_tip_y_mm};
    c.angle_rad = s.model_tip_angle_rad;
    return c;
}

// The scenario's events: the workspace changes in the world (and so in the camera image)
// and the system, seeing it, replans from its current belief of the tip.
void ClosedLoop::applyEventsUpTo(double depth, const TelemetrySample& sample) {
    bool changed = false;
    while (next_event_ < events_.size() && events_[next_event_].at_depth_mm <= depth) {
        problem_.apply(events_[next_event_]);
        ++next_event_;
        changed = true;
    }
    if (changed) {
        if (vision_) {
            vision_->setObstacles(problem_.obstacles);
        }
        record(workspaceChangeEvent(t_, problem_.workspace, problem_.obstacles,
                                    problem_.safety_margin_mm));
        record(targetChangeEvent(t_, problem_.target));
        replanFrom(modelTip(sample), depth, "workspace change");
    }
}

// See SimulationOptions::min_frame_depth_step_mm. Operator feedback looks at every frame.
bool ClosedLoop::frameShowsNews(double depth) {
    if (options_.feedback != FeedbackMode::Tracking || options_.min_frame_depth_step_mm <= 0.0) {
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

void ClosedLoop::feedback(double depth, const TelemetrySample& sample) {
    const NeedleTruth& truth = rig_.truth();
    if (!truth.inserted) {
        return;
    }
    std::optional<Configuration> observed;
    if (options_.feedback == FeedbackMode::Operator) {
        observed = operator_.consider(truth.tip, plan_.at(depth), depth);
        if (observed) {
            observed = click_fusion_.fuse(*observed);  // core/needle/click_heading_fusion.h
        }
    } else if (options_.feedback == FeedbackMode::Tracking) {
        ++result_.frames;
        observed = vision_->observe(rig_.needlePolyline(), t_, depth, sample);
        if (recording_) {
            recording_->frame(vision_->lastRectified(), t_, result_.frames);
        }
    }
    if (!observed) {
        return;
    }
    ++result_.updates;
    record(tipUpdateEvent(t_, *observed,
                          options_.feedback == FeedbackMode::Operator ? "operator" : "tracking"));
    TipObservationMessage m;
    m.x_mm = observed->position.x();
    m.y_mm = observed->position.y();
    m.angle_rad = observed->angle_rad;
    m.depth_mm = depth;
    channels_->tip.publish(m);
    // Every operator click replans, as in the seed; a tracked tip at every frame replans
    // only when it has left the plan (core/planning/replan_trigger.h).
    if (options_.feedback == FeedbackMode::Operator) {
        replanFrom(*observed, depth, "tip update");
    } else if (learnCurvature(observed->angle_rad)) {
        trigger_.replanned(depth, replanFrom(*observed, depth, "curvature fit"));
    } else if (trigger_.shouldReplan(*observed, depth, plan_)) {
        trigger_.replanned(depth, replanFrom(*observed, depth, "tip update"));
    }
}

// Tracking: fit how much the needle curves against the identified kappa_max and, when
// the fit has moved by more than 2%, plan with the measured natural curvature from now
// on (planner bound and DC mapping (2) alike). True when kappa_max changed.
bool ClosedLoop::learnCurvature(double heading_rad) {
    const std::optional<double> r = curvature_fit_.observe(heading_rad);
    if (!r) {
        return false;
    }
    result_.curvature_ratio = *r;
    problem_.kappa_max_per_mm = kappa_identified_ * *r;
    selector_ = ReferenceSelector(problem_.kappa_max_per_mm);
    return true;
}

SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options) {
    ClosedLoop loop(scenario, options);
    return loop.run();
}

}  // namespace needlesteer::sim
