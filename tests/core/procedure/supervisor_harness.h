#pragma once

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "core/common/angles.h"
#include "core/planning/reference_selector.h"
#include "core/procedure/insertion_supervisor.h"

#include <gtest/gtest.h>

// A clockless insertion supervisor driven by hand: the scenario, the planner's answers and
// the rig's telemetry are made up here, so each test states exactly what the procedure sees.
namespace needlesteer::testing_support {

// 100 x 150 mm, entry (40, 5) pointing down the plane (+y), target at (40, 125).
inline Scenario supervisorScenario() {
    Scenario s;
    s.name = "supervisor-test";
    s.workspace = Workspace::rect(0.0, 0.0, 100.0, 150.0);
    s.entry.position = {40.0, 5.0};
    s.entry.angle_rad = degToRad(90.0);
    s.target.position = {40.0, 125.0};
    s.target.radius_mm = 1.0;
    s.needle.kappa_max_per_mm = 0.004;
    s.needle.max_depth_mm = 160.0;
    s.safety_margin_mm = 1.0;
    s.planner.time_limit_s = 1.0;
    return s;
}

template <class A>
const A* first(const SupervisorActions& actions) {
    for (const SupervisorAction& a : actions) {
        if (const auto* x = std::get_if<A>(&a)) {
            return x;
        }
    }
    return nullptr;
}

template <class A>
int count(const SupervisorActions& actions) {
    int n = 0;
    for (const SupervisorAction& a : actions) {
        n += std::holds_alternative<A>(a) ? 1 : 0;
    }
    return n;
}

inline bool notified(const SupervisorActions& actions, const std::string& key) {
    for (const SupervisorAction& a : actions) {
        if (const auto* n = std::get_if<action::Notify>(&a); n && n->key == key) {
            return true;
        }
    }
    return false;
}

inline bool recordedFault(const SupervisorActions& actions, const std::string& code) {
    for (const SupervisorAction& a : actions) {
        if (const auto* e = std::get_if<action::RecordEvent>(&a);
            e && e->event.kind == EventKind::Fault &&
            e->event.payload_json.find("\"" + code + "\"") != std::string::npos) {
            return true;
        }
    }
    return false;
}

// A plan of arcs from `start` at `start_depth_mm`, as the planner would answer request `id`.
inline PlanOutcome answer(std::uint64_t id, PlanRequest::Kind kind, const Configuration& start,
                          double start_depth_mm, std::vector<std::pair<double, double>> arcs,
                          double kappa_max = 0.004) {
    PlanOutcome out;
    out.request_id = id;
    out.kind = kind;
    out.success = true;
    out.reaches_target = true;
    out.request_depth_mm = start_depth_mm;
    out.start_depth_mm = start_depth_mm;
    Configuration at = start;
    for (const auto& [kappa, length] : arcs) {
        Arc arc;
        arc.start = at;
        arc.kappa = kappa;
        arc.length = length;
        out.path.push_back(arc);
        at = arc.end();
    }
    Plan plan;
    plan.start = start;
    plan.start_depth_mm = start_depth_mm;
    plan.arcs = out.path;
    out.schedule = ReferenceSelector(kappa_max).schedule(plan);
    out.schedule.plan_id = id;
    out.path_length_mm = plan.lengthMm();
    return out;
}

inline PlanOutcome failure(std::uint64_t id, const std::string& why) {
    PlanOutcome out;
    out.request_id = id;
    out.kind = PlanRequest::Kind::Adaptive;
    out.reason = why;
    out.failure = "iteration_limit";
    return out;
}

inline TelemetrySample sample(double t, double depth, const Configuration& model_tip,
                              double dc = 1.0, int direction = 1) {
    TelemetrySample s;
    s.t_s = t;
    s.insertion_depth_mm = depth;
    s.model_tip_x_mm = model_tip.position.x();
    s.model_tip_y_mm = model_tip.position.y();
    s.model_tip_angle_rad = model_tip.angle_rad;
    s.dc_reference = dc;
    s.direction = direction;
    s.fsm_state = DutyCycleState::Ins;
    return s;
}

// The supervisor with a scenario, a straight plan to the target and an insertion started.
struct SupervisorHarness {
    explicit SupervisorHarness(ProcedurePolicy policy = {}, Scenario s = supervisorScenario())
        : supervisor(policy), scenario(std::move(s)) {
        SupervisorInputs in;
        in.edit = ScenarioEdit{scenario, ScenarioPart::Whole};
        supervisor.step(in);
    }

    SupervisorActions step(SupervisorInputs in) {
        in.t_s = t;
        if (rig_running) {
            in.rig = rig;
        }
        return supervisor.step(in);
    }
    SupervisorActions command(OperatorCommand c) {
        SupervisorInputs in;
        in.commands.push_back(c);
        return step(in);
    }
    SupervisorActions plans(PlanOutcome p) {
        SupervisorInputs in;
        in.plans.push_back(std::move(p));
        return step(in);
    }

    // Plan (straight down to the target), then Start on a rig that starts.
    void planAndStart() {
        const SupervisorActions asked = command(OperatorCommand::of(OperatorCommand::Kind::Plan));
        const auto* request = first<action::RequestPlan>(asked);
        ASSERT_NE(request, nullptr);
        t += 0.1;
        plans(answer(request->request.id, PlanRequest::Kind::Initial, scenario.entry, 0.0,
                     {{0.0, 120.0}}));
        ASSERT_EQ(supervisor.phase(), RunPhase::Planned);
        t += 0.1;
        const SupervisorActions started =
            command(OperatorCommand::of(OperatorCommand::Kind::Start));
        ASSERT_NE(first<action::StartRig>(started), nullptr);
        SupervisorActions out;
        supervisor.rigStarted(t, true, "the test rig", out);
        ASSERT_EQ(supervisor.phase(), RunPhase::Inserting);
        rig_running = true;
    }

    // Telemetry of a straight insertion down to `depth_mm` (the model tip on the plan).
    SupervisorActions insertTo(double depth_mm, std::vector<FrameObservation> frames = {}) {
        SupervisorInputs in;
        in.telemetry.push_back(sample(t, depth_mm, straightTip(depth_mm)));
        in.frames = std::move(frames);
        return step(in);
    }
    Configuration straightTip(double depth_mm) const {
        return Configuration{scenario.entry.position + Eigen::Vector2d(0.0, depth_mm),
                             scenario.entry.angle_rad};
    }

    InsertionSupervisor supervisor;
    Scenario scenario;
    double t = 0.0;
    RigStatus rig;
    bool rig_running = false;
};

}  // namespace needlesteer::testing_support
