#include "sim/procedure_host.h"

#include <type_traits>

#include "sim/simulation_session.h"

namespace needlesteer::sim {

DirectHost::DirectHost(HostParts parts)
    : parts_(std::move(parts)), runner_(parts_.policy, *parts_.planner, parts_.rig_factory) {}

void DirectHost::step(double t_s, std::vector<OperatorCommand> commands,
                      std::optional<ScenarioEdit> edit, std::vector<FrameObservation> frames) {
    ProcedureRunner::Step step =
        runner_.step(t_s, std::move(commands), std::move(edit), std::move(frames));
    SimulationSession* session = parts_.session;
    if (session && !step.telemetry.empty()) {
        session->telemetry(step.telemetry);
    }
    for (const SupervisorAction& a : step.actions) {
        if (session) {
            if (const auto* e = std::get_if<action::RecordEvent>(&a)) {
                session->event(e->event);
            } else if (const auto* p = std::get_if<action::RecordPlan>(&a)) {
                session->plan(p->t_s, p->plan, p->is_replan, p->reason);
            }
        }
        if (parts_.on_action) {
            parts_.on_action(a);
        }
    }
}

}  // namespace needlesteer::sim
