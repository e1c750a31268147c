#pragma once

// What the operator may do, when. The run controls are enabled from this table only, so a
// button can never start motion the state does not allow (e.g. Start without a valid plan).
namespace needlesteer {

enum class RunPhase {
    Editing,    // no valid plan for the scenario as it is now
    Planning,   // the planner is working on the initial plan
    Planned,    // a valid plan reaches the target: Start is possible
    Inserting,  // the control loop is moving the needle
    Paused,     // motion held by the operator; Resume continues
    Stopped,    // motion stopped by Stop (Esc, Space); Resume continues, Reset restarts
    Faulted,    // motion stopped by a fault; Reset restarts once the cause is seen
    Done,       // the target was reached (or the insertion ended): Reset starts again
};

enum class RunAction { Plan, Start, Pause, Resume, Stop, Reset };

const char* toString(RunPhase phase);

class RunState {
  public:
    RunPhase phase() const { return phase_; }
    bool can(RunAction action) const;
    // True while the needle may be in the tissue: the entry point must not move then.
    bool insertionUnderway() const;

    // Transitions; each returns false and changes nothing when not allowed now.
    bool requestPlan();             // Editing, Planned -> Planning
    bool planFinished(bool valid);  // Planning -> Planned or Editing
    bool scenarioEdited();          // Planned -> Editing (the plan is stale)
    bool start();                   // Planned -> Inserting
    bool pause();                   // Inserting -> Paused
    bool resume();                  // Paused, Stopped -> Inserting
    bool stop();                    // Inserting, Paused -> Stopped (Stop is always safe)
    bool fault();                   // any moving or held state -> Faulted
    bool finished();                // Inserting -> Done
    bool reset();                   // anything but Inserting -> Editing

  private:
    RunPhase phase_ = RunPhase::Editing;
};

}  // namespace needlesteer
