#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/procedure/procedure_runner.h"
#include "core/procedure/supervisor_io.h"
#include "core/scenario/scenario.h"

// Who runs the insertion procedure in a simulation. By default the simulator hosts it itself
// (DirectHost: the procedure runner, its session actions into the run's recording); a test
// can host it in the console's adapter instead, to show that the console runs exactly what
// `needlesteer simulate` measures.
namespace needlesteer::sim {

class SimulationSession;

class ProcedureHost {
  public:
    virtual ~ProcedureHost() = default;
    // One step of the procedure at simulated time `t_s`, with what happened since the last
    // one: the operator's commands, the scenario after an edit, the camera frames.
    virtual void step(double t_s, std::vector<OperatorCommand> commands,
                      std::optional<ScenarioEdit> edit, std::vector<FrameObservation> frames) = 0;
    virtual const InsertionSupervisor& supervisor() const = 0;
};

// What a host is built from.
struct HostParts {
    ProcedurePolicy policy;
    PlannerPort* planner = nullptr;           // answers in simulated time
    ProcedureRunner::RigFactory rig_factory;  // hands over the run's rig at Start
    Scenario scenario;                        // as the operator opened it (with its truth)
    SimulationSession* session = nullptr;     // the run's recording, or null
    // Every action the procedure hands its host, as it is carried out (the fault events).
    std::function<void(const SupervisorAction&)> on_action;
};
using HostFactory = std::function<std::unique_ptr<ProcedureHost>(HostParts parts)>;

// The simulator's own host: the procedure runner, with the record actions into the run's
// session. The session's end is the simulator's (after the hold, with the true final error).
class DirectHost : public ProcedureHost {
  public:
    explicit DirectHost(HostParts parts);

    void step(double t_s, std::vector<OperatorCommand> commands, std::optional<ScenarioEdit> edit,
              std::vector<FrameObservation> frames) override;
    const InsertionSupervisor& supervisor() const override { return runner_.supervisor(); }

  private:
    HostParts parts_;
    ProcedureRunner runner_;
};

}  // namespace needlesteer::sim
