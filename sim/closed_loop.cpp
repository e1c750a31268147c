#include "sim/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/control/faults.h"
#include "core/geometry/clearance.h"
#include "core/session/event_payloads.h"
#include "hw/simulated/simulated_rig_factory.h"
#include "sim/bevel_alignment_step.h"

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

constexpr const char* kEffectNames[] = {"torsion", "slip", "misalignment", "regions",
                                        "arm",     "laws", "webcam"};
constexpr std::size_t kEffects = sizeof kEffectNames / sizeof kEffectNames[0];

bool* effectFlag(WorldEffects& e, const std::string& name) {
    bool* flags[] = {&e.torsion, &e.slip, &e.misalignment, &e.regions, &e.arm, &e.laws, &e.webcam};
    for (std::size_t i = 0; i < kEffects; ++i) {
        if (name == kEffectNames[i]) {
            return flags[i];
        }
    }
    return nullptr;
}

}  // namespace

bool parseWorldEffects(const std::string& text, WorldEffects* effects, std::string* error) {
    WorldEffects e;
    if (text == "all") {
        *effects = e;
        return true;
    }
    e.torsion = e.slip = e.misalignment = e.regions = e.arm = e.laws = e.webcam = false;
    if (text == "ideal") {
        *effects = e;
        return true;
    }
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string name = text.substr(start, comma - start);
        bool* flag = effectFlag(e, name);
        if (flag == nullptr) {
            *error = "'" + name +
                     "' is no effect; expected ideal, all, or a comma-separated list of "
                     "torsion, slip, misalignment, regions, arm, laws, webcam";
            return false;
        }
        *flag = true;
        start = comma + 1;
    }
    *effects = e;
    return true;
}

std::string toString(const WorldEffects& effects) {
    WorldEffects e = effects;
    std::string out;
    for (const char* name : kEffectNames) {
        if (*effectFlag(e, name)) {
            out += (out.empty() ? "" : ",") + std::string(name);
        }
    }
    if (out.empty()) {
        return "ideal";
    }
    return out == "torsion,slip,misalignment,regions,arm,laws,webcam" ? "all" : out;
}

namespace {

// The world of one run: the scenario's laws drawn from the run's seed (drawSimulation; the
// format's defaults, with the ideal needle, when the file has none), its effects switched as
// the options say: without `laws` every run meets the laws' central values, without `webcam`
// the camera is the ideal pinhole, never late.
Scenario simulatedScenario(const Scenario& scenario, const SimulationOptions& options,
                           std::vector<DrawnValue>* drawn) {
    Scenario central = scenario;
    if (options.effects && !options.effects->laws && central.simulation) {
        central.simulation->distributions.clear();
    }
    Scenario s = drawSimulation(central, options.seed, drawn);
    if (!scenario.simulation) {
        s.simulation->tissue = TissueEffects::ideal();
    }
    if (options.effects) {
        TissueEffects& t = s.simulation->tissue;
        t.torsion.on = options.effects->torsion;
        t.slip.on = options.effects->slip;
        t.misalignment.on = options.effects->misalignment;
        t.regions.on = options.effects->regions;
        if (!options.effects->webcam) {
            s.simulation->camera = SimulatedWebcam::ideal();
        }
    }
    return s;
}

// The arm as the simulator runs it: measured unless the ablation turns it off.
SimulatedRigOptions rigOptions(const SimulationOptions& options) {
    SimulatedRigOptions o;
    if (!options.effects || options.effects->arm) {
        o.viper = measuredArmOptions();
    }
    return o;
}

ArcRrtBackendOptions planning(const SimulationOptions& options) {
    ArcRrtBackendOptions p;
    p.depth_cap_mm = options.rig.limits.max_depth_mm;
    p.record_tree = false;  // nothing draws it
    p.steering_reserve = options.policy.steering_reserve;
    return p;
}

// How the paper's operator gave feedback (section VI-B), with the scenario's click noise.
OperatorPolicy operatorPolicy(const Scenario& scenario) {
    OperatorPolicy p;
    p.click_noise_mm = scenario.simulation->click_noise_mm;
    p.click_angle_noise_deg = scenario.simulation->click_angle_noise_deg;
    return p;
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

ClosedLoop::ClosedLoop(const Scenario& scenario, const SimulationOptions& options,
                       const HostFactory& host)
    // The world of this run (simulatedScenario above).
    : scenario_(simulatedScenario(scenario, options, &drawn_)),
      options_(options),
      planner_(planning(options), options.planner_latency_s),
      operator_(operatorPolicy(scenario_), options.seed ^ 0x6f70657261746f72ULL),
      injections_(options.injections, options.seed) {
    RigConfig rig = options.rig;
    if (options.align_bevel) {
        const vision::BevelAlignment a =
            alignBevelOnSimulatedCamera(scenario_, options.camera_fps, rig.needle.bevel_roll_deg);
        if (a.valid && std::abs(rig.needle.bevel_roll_deg + a.correction_deg) <= 45.0) {
            rig.needle.bevel_roll_deg += a.correction_deg;
            result_.bevel_correction_deg = a.correction_deg;
        } else {
            result_.bevel_correction_deg = 0.0;
            result_.bevel_alignment_refused = a.valid ? "the roll would pass 45 deg" : a.reason;
        }
    }
    if (!options.rig_duty_cycle_overrides_scenario) {
        rig.duty_cycle.omega_ref_deg_s = scenario_.duty_cycle.omega_ref_deg_s;
        rig.duty_cycle.delta_s_mm = scenario_.duty_cycle.delta_s_mm;
    }
    rig_owned_ = std::make_unique<LocalRig>(
        simulatedRigFactory(scenario_, rig, nullptr, rigOptions(options)),
        localRigOptions(rig, RigClock::Stepped));
    rig_ = rig_owned_.get();
    world_ = &static_cast<SimulatedRig&>(rig_->hardware());
    injections_.update(0.0, 0.0, world_->viper());
    planner_.setHung([this](double t_s) { return injections_.plannerHung(t_s); });
    result_.injected = describe(options.injections);
    result_.feedback = options.feedback;
    result_.seed = options.seed;
    result_.drawn = drawn_;
    events_ = scenario_.simulation->events;
    std::stable_sort(events_.begin(), events_.end(),
                     [](const ScenarioEvent& a, const ScenarioEvent& b) {
                         return a.at_depth_mm < b.at_depth_mm;
                     });
    if (options.feedback == FeedbackMode::Tracking) {
        vision_ = std::make_unique<SimulatedVision>(scenario_, options);
    }
    if (!options.record_file.empty()) {
        session_ = std::make_unique<SimulationSession>(
            options.record_file, scenario_, toString(options.feedback), options.seed,
            options.rig.control_loop.rate_hz, vision_ ? vision_->pixelsPerMm() : 0.0,
            options.realtime);
    }
    HostParts parts;
    parts.policy = options.policy;
    parts.planner = &planner_;
    // The procedure takes the run's rig when the insertion starts; the loop goes on stepping
    // it (it is the world's clock).
    parts.rig_factory = [this](std::string& error) -> std::unique_ptr<SteeringRig> {
        if (!rig_owned_) {
            error = "the simulated run has one rig, and it is in use";
            return nullptr;
        }
        return std::move(rig_owned_);
    };
    parts.scenario = scenario_;
    parts.session = session_.get();
    parts.on_action = [this](const SupervisorAction& a) { onAction(a); };
    host_ = host ? host(std::move(parts)) : std::make_unique<DirectHost>(std::move(parts));
}

void ClosedLoop::onAction(const SupervisorAction& a) {
    if (const auto* e = std::get_if<action::RecordEvent>(&a)) {
        if (e->event.kind == EventKind::Fault) {
            const auto payload = nlohmann::json::parse(e->event.payload_json, nullptr, false);
            if (payload.is_object() && payload.contains("code") && payload["code"].is_string()) {
                result_.faults.push_back(payload["code"].get<std::string>());
            }
        }
    }
}

void ClosedLoop::stepHost(std::vector<OperatorCommand> commands) {
    for (OperatorCommand& c : pending_commands_) {
        commands.push_back(c);
    }
    pending_commands_.clear();
    std::vector<FrameObservation> frames;
    frames.swap(pending_frames_);
    std::optional<ScenarioEdit> edit;
    edit.swap(pending_edit_);
    host_->step(t_, std::move(commands), std::move(edit), std::move(frames));
    noticePlanChange();
}

// A plan in force, for the traces: each one sampled once.
void ClosedLoop::noticePlanChange() {
    const auto& plan = host_->supervisor().currentPlan();
    if (!plan || plan->request_id == shown_plan_) {
        return;
    }
    shown_plan_ = plan->request_id;
    if (options_.keep_traces) {
        result_.plans.push_back(samplePlan(host_->supervisor().planInForce()));
    }
}

SimulationResult ClosedLoop::run() {
    const auto wall_start = std::chrono::steady_clock::now();
    // The operator opens the scenario, switches automatic tracking on (tracking) and presses
    // Plan; Start once a plan is ready.
    t_ = 0.0;
    std::vector<OperatorCommand> opening;
    if (options_.feedback == FeedbackMode::Tracking) {
        opening.push_back(OperatorCommand::automaticTracking(true));
    }
    opening.push_back(OperatorCommand::of(OperatorCommand::Kind::Plan));
    host_->step(0.0, std::move(opening), ScenarioEdit{scenario_, ScenarioPart::Whole}, {});
    const double dt = 1.0 / options_.rig.control_loop.rate_hz;
    const double frame_period = 1.0 / options_.camera_fps;
    const double step_period = options_.policy.step_period_s;
    double next_frame_t = frame_period;
    double next_step_t = step_period;
    bool start_sent = false;
    result_.min_clearance_mm = obstacleClearance(world_->truth().tip.position, scenario_.obstacles);

    long k = 0;
    while (result_.end_reason.empty()) {
        ++k;
        t_ = k * dt;
        rig_->step(t_, dt);
        const TelemetrySample& sample = rig_->steeringCycle().lastSample();
        const double depth = sample.insertion_depth_mm;
        injections_.update(t_, depth, world_->viper());
        applyEventsUpTo(depth);
        watchTruth(depth);
        if (t_ + 1e-12 >= next_frame_t) {
            next_frame_t += frame_period;
            if (!injections_.frameLost(t_)) {
                captureFrame(depth, sample);
            }
        }
        if (!stop_requested_ && injections_.operatorStops(t_)) {
            stop_requested_ = true;
            pending_commands_.push_back(OperatorCommand::of(OperatorCommand::Kind::Stop));
        }
        if (!stop_requested_ && options_.interrupt != nullptr &&
            options_.interrupt->load(std::memory_order_relaxed)) {
            stop_requested_ = interrupted_ = true;
            pending_commands_.push_back(OperatorCommand::of(OperatorCommand::Kind::Stop));
        }
        if (t_ + 1e-12 >= next_step_t) {
            next_step_t += step_period;
            std::vector<OperatorCommand> commands;
            if (!start_sent && host_->supervisor().phase() == RunPhase::Planned) {
                commands.push_back(OperatorCommand::of(OperatorCommand::Kind::Start));
                start_sent = true;
                result_.planned = true;
            }
            stepHost(std::move(commands));
            result_.end_reason = endReason();
        }
        if (options_.realtime) {
            std::this_thread::sleep_until(
                wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(t_)));
        }
    }
    const double end_t = t_;
    const bool ended_by_procedure = host_->supervisor().phase() == RunPhase::Done;
    hold(dt);
    result_.insertion_depth_mm = rig_->steeringCycle().lastSample().insertion_depth_mm;
    score();
    if (session_) {
        if (!ended_by_procedure) {
            session_->event(
                runEvent(end_t, EventKind::Stop, result_.end_reason, result_.final_error_mm));
        }
        session_->finish(result_.end_reason, result_.final_error_mm);
    }
    return finish(wall_start);
}

SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options) {
    return simulateInsertion(scenario, options, HostFactory{});
}

SimulationResult simulateInsertion(const Scenario& scenario, const SimulationOptions& options,
                                   const HostFactory& host) {
    ClosedLoop loop(scenario, options, host);
    return loop.run();
}

}  // namespace needlesteer::sim
