#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/control/duty_cycle_schedule.h"
#include "core/control/steering_rig.h"
#include "core/control/telemetry.h"
#include "core/geometry/configuration.h"
#include "core/procedure/plan_request.h"
#include "core/procedure/run_state.h"
#include "core/scenario/scenario.h"
#include "core/session/session_event.h"

// What goes into the insertion supervisor at each step and what comes out of it
// (insertion_supervisor.h). Values only: the supervisor has no clock, thread or device, and
// its host -- the console, the simulator -- carries the actions out.
namespace needlesteer {

// Which part of the scenario an edit changed.
enum class ScenarioPart { Workspace, Obstacles, Entry, Target, Margin, Needle, Whole };

// One camera frame as the vision saw it. Frames arrive whether or not they are tracked: the
// camera watchdog counts them.
struct FrameObservation {
    bool tracked = false;    // the tracker ran on it (during an insertion)
    bool tip_found = false;  // ... and found the tip
    Configuration tip;
    // The robot's insertion depth when the frame was captured (the tracker's prior); a tip
    // seen in the frame belongs there, whatever the delivery delay. Negative: unknown.
    double depth_mm = -1.0;
    std::string track_state;  // "searching", "tracking", "lost"
    std::string reason;       // why no tip
};

struct OperatorCommand {
    enum class Kind {
        Plan,
        Start,
        Pause,
        Resume,
        Stop,  // never refused
        Reset,
        CorrectTip,            // a click on the tip, dragged along the needle
        SetAutomaticTracking,  // the tracked tip takes the place of the clicks
    };
    Kind kind = Kind::Stop;
    Configuration tip;  // CorrectTip: the clicked position, the dragged heading
    bool on = false;    // SetAutomaticTracking

    static OperatorCommand of(Kind kind) { return OperatorCommand{kind, {}, false}; }
    static OperatorCommand correctTip(const Configuration& tip) {
        return OperatorCommand{Kind::CorrectTip, tip, false};
    }
    static OperatorCommand automaticTracking(bool on) {
        return OperatorCommand{Kind::SetAutomaticTracking, {}, on};
    }
};

// The scenario as the operator has just edited it (tools, undo, a scenario event of the
// simulated world), never its simulated truth.
struct ScenarioEdit {
    Scenario scenario;
    ScenarioPart part = ScenarioPart::Whole;
};

// Everything that happened since the last step, in the order the supervisor takes it: the
// telemetry, the edit, the commands, the planner's answers, the frames, then the rig's word.
struct SupervisorInputs {
    double t_s = 0.0;  // the host's clock, seconds, increasing
    std::vector<OperatorCommand> commands;
    std::optional<ScenarioEdit> edit;
    std::vector<PlanOutcome> plans;
    std::vector<TelemetrySample> telemetry;
    std::vector<FrameObservation> frames;
    std::optional<RigStatus> rig;  // none while there is no rig
    std::vector<std::string> rig_notices;
};

enum class NoticeSeverity { Info, Warning, Fault };
enum class LogLevel { Info, Warning, Error };

// The actions. The rig's and the planner's are carried out by the procedure runner
// (procedure_runner.h); the rest are the host's: what to show, log and record.
namespace action {

// Build the rig for this insertion, load the schedule and start it. The runner reports the
// result back (InsertionSupervisor::rigStarted).
struct StartRig {
    DutyCycleSchedule schedule;
};
struct LoadSchedule {  // a replan during the insertion
    DutyCycleSchedule schedule;
};
struct HoldMotion {};  // Stop, Pause, a watchdog: zero insertion and spin, the arm holds
struct ResumeInsertion {};
struct CorrectTip {  // the model tip restarts from the measurement
    TipCorrection correction;
};
struct ReleaseRig {};  // Reset: hold and let the rig go
struct RequestPlan {
    PlanRequest request;
};
struct CancelPlanning {};

struct BeginSession {};  // an insertion starts: open its session
struct RecordEvent {
    SessionEvent event;
};
struct RecordPlan {
    double t_s = 0.0;
    PlanOutcome plan;
    bool is_replan = false;
    std::string reason;
};
struct EndSession {
    std::string reason;
    std::optional<double> final_error_mm;  // of the believed tip
};

struct Notify {
    NoticeSeverity severity = NoticeSeverity::Info;
    std::string key;  // one banner per key: a newer notice of the same key replaces it
    std::string what;
    std::string todo;
};
struct ClearNotice {
    std::string key;
};
struct Log {
    LogLevel level = LogLevel::Info;
    std::string text;
};
struct PhaseChanged {
    RunPhase phase = RunPhase::Editing;
    std::string detail;
};
struct PlanChanged {};  // the plan in force is new (or gone)
struct TipApplied {     // a correction restarted the model tip: show it
    double t_s = 0.0;
    Configuration tip;
};
struct TrackedTip {  // the tracker's tip of the latest frame, shown whether or not it steers
    std::optional<Configuration> tip;
    std::string state;
};
struct TrackingChanged {
    bool on = false;
};

}  // namespace action

using SupervisorAction =
    std::variant<action::StartRig, action::LoadSchedule, action::HoldMotion,
                 action::ResumeInsertion, action::CorrectTip, action::ReleaseRig,
                 action::RequestPlan, action::CancelPlanning, action::BeginSession,
                 action::RecordEvent, action::RecordPlan, action::EndSession, action::Notify,
                 action::ClearNotice, action::Log, action::PhaseChanged, action::PlanChanged,
                 action::TipApplied, action::TrackedTip, action::TrackingChanged>;
using SupervisorActions = std::vector<SupervisorAction>;

}  // namespace needlesteer
