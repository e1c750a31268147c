#include "core/procedure/procedure_runner.h"

#include <type_traits>

namespace needlesteer {

ProcedureRunner::ProcedureRunner(ProcedurePolicy policy, PlannerPort& planner,
                                 RigFactory rig_factory)
    : supervisor_(policy, static_cast<bool>(rig_factory)),
      planner_(planner),
      rig_factory_(std::move(rig_factory)) {}

ProcedureRunner::~ProcedureRunner() {
    if (rig_) {
        rig_->holdMotion();
    }
}

ProcedureRunner::Step ProcedureRunner::step(double t_s, std::vector<OperatorCommand> commands,
                                            std::optional<ScenarioEdit> edit,
                                            std::vector<FrameObservation> frames) {
    SupervisorInputs in;
    in.t_s = t_s;
    in.commands = std::move(commands);
    in.edit = std::move(edit);
    planner_.takeAnswers(t_s, in.plans);
    if (rig_) {
        rig_->drainTelemetry(in.telemetry);
        in.rig_notices = rig_->takeNotices();  // before status(): a refusal shows in both
        in.rig = rig_->status();
    }
    in.frames = std::move(frames);
    SupervisorActions actions = supervisor_.step(in);
    Step out;
    carryOut(t_s, actions, out.actions);
    out.telemetry = std::move(in.telemetry);
    return out;
}

void ProcedureRunner::carryOut(double t_s, SupervisorActions& actions, SupervisorActions& host) {
    for (SupervisorAction& a : actions) {
        SupervisorActions more;
        std::string reason;
        if (auto* start = std::get_if<action::StartRig>(&a)) {
            if (!rig_ && rig_factory_) {
                rig_ = rig_factory_(reason);
            }
            if (!rig_) {
                supervisor_.rigStarted(t_s, false, reason.empty() ? "no rig is configured" : reason,
                                       more);
            } else if (!rig_->loadSchedule(start->schedule, reason) ||
                       !rig_->startInsertion(reason)) {
                rig_.reset();
                supervisor_.rigStarted(t_s, false, reason, more);
            } else {
                supervisor_.rigStarted(t_s, true, rig_->description(), more);
            }
        } else if (auto* load = std::get_if<action::LoadSchedule>(&a)) {
            if (rig_ && !rig_->loadSchedule(load->schedule, reason)) {
                supervisor_.rigRefused(t_s, "the new schedule: " + reason, more);
            }
        } else if (std::holds_alternative<action::HoldMotion>(a)) {
            if (rig_) {
                rig_->holdMotion();
            }
        } else if (std::holds_alternative<action::ResumeInsertion>(a)) {
            if (rig_ && !rig_->resumeInsertion(reason)) {
                supervisor_.rigRefused(t_s, "resume: " + reason, more);
            }
        } else if (auto* tip = std::get_if<action::CorrectTip>(&a)) {
            if (rig_ && !rig_->correctTip(tip->correction, reason)) {
                supervisor_.rigRefused(t_s, "the tip correction: " + reason, more);
            }
        } else if (std::holds_alternative<action::ReleaseRig>(a)) {
            if (rig_) {
                rig_->holdMotion();
                rig_.reset();
            }
        } else if (auto* request = std::get_if<action::RequestPlan>(&a)) {
            planner_.request(request->request);
        } else if (std::holds_alternative<action::CancelPlanning>(a)) {
            planner_.cancel();
        } else {
            host.push_back(std::move(a));
        }
        if (!more.empty()) {
            carryOut(t_s, more, host);
        }
    }
}

}  // namespace needlesteer
