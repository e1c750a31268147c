#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/scenario/scenario.h"

namespace needlesteer {
class SimulatedViper;
}

// Faults injected into the simulated rig of `needlesteer simulate --inject`. Each
// starts at a time T (seconds of simulated time) or, written `Tmm`, when the insertion depth
// reaches T millimetres:
//   stuck-joint:J@T          joint J (1-6) stops following its command from then on
//   encoder-noise:DEG@T+D    encoder noise of DEG degrees (1 sigma) on every joint for D s
//   latency:MS@T+D           MS ms more command latency for D s
//   drop-frames:PCT@T+D      PCT % of the camera frames are lost for D s
//   frozen-camera@T+D        the camera delivers no frame for D s
//   planner-hang@T+D         the planner answers no request for D s
//   stop@T                   the operator presses Stop
// Several are separated by commas; `random` draws one from the run's seed
// (randomInjectedFault). The first three go to the simulated Viper's own hooks
// (hw/simulated/simulated_viper.h); the camera, planner and operator are played by the
// simulator (InjectionSchedule). What each ends in is in docs/safety.md "Fault injection".
namespace needlesteer::sim {

struct InjectedFault {
    enum class Kind {
        StuckJoint,
        EncoderNoise,
        LatencySpike,
        DroppedFrames,
        FrozenCamera,
        PlannerHang,
        OperatorStop
    };
    Kind kind = Kind::StuckJoint;
    int joint = 0;           // 0-based, StuckJoint only
    double magnitude = 0.0;  // EncoderNoise: rad (1 sigma); LatencySpike: s; DroppedFrames: 0-1
    double from_s = 0.0;
    double for_s = 0.0;         // StuckJoint and OperatorStop: ignored
    double at_depth_mm = -1.0;  // >= 0: starts at this insertion depth instead of from_s
};

// Throws std::invalid_argument naming the faulty part and what was expected.
std::vector<InjectedFault> parseInjectedFaults(const std::string& text);
// The fault written back in the --inject syntax (for the run's JSON and session).
std::string describe(const InjectedFault& fault);
std::string describe(const std::vector<InjectedFault>& faults);

// `--inject random`: one fault of any kind, with a magnitude that trips its watchdog, starting
// at a depth drawn in [5 mm, 0.8 x `depth_horizon_mm`]. The same seed gives the same fault.
InjectedFault randomInjectedFault(std::uint64_t seed, double depth_horizon_mm);
// The same, with the entry-target distance of `scenario` as the horizon.
InjectedFault randomInjectedFault(std::uint64_t seed, const Scenario& scenario);

// The injected faults of one run, in simulated time: hands the rig's faults to the simulated
// Viper when they start, and answers for the camera, the planner and the operator.
class InjectionSchedule {
  public:
    InjectionSchedule(std::vector<InjectedFault> faults, std::uint64_t seed);

    // Every control cycle: starts the faults whose time or depth has come.
    void update(double t_s, double depth_mm, SimulatedViper& viper);

    bool frameLost(double t_s);  // this camera frame is not delivered (draws for drop-frames)
    bool plannerHung(double t_s) const;
    bool operatorStops(double t_s) const;

  private:
    bool inForce(std::size_t i, double t_s) const;
    bool active(InjectedFault::Kind kind, double t_s) const;

    std::vector<InjectedFault> faults_;
    std::vector<bool> started_;
    std::mt19937_64 draws_;
};

}  // namespace needlesteer::sim
