#pragma once

#include <string>
#include <vector>

namespace needlesteer {
class SimulatedViper;
}

// Faults injected into the simulated rig of `needlesteer simulate --inject` (issue 9), in
// simulated time, through the simulated Viper's own hooks (hw/robot/simulated_viper.h):
//   stuck-joint:J@T        joint J (1-6) stops following its command from T s on
//   encoder-noise:DEG@T+D  encoder noise of DEG degrees (1 sigma) on every joint for D s
//   latency:MS@T+D         MS ms more command latency for D s
// Several are separated by commas. What each ends in is the run's end_reason (a fault names
// what the control loop detected) and, with --record, the session's fault events.
namespace needlesteer::sim {

struct InjectedFault {
    enum class Kind { StuckJoint, EncoderNoise, LatencySpike };
    Kind kind = Kind::StuckJoint;
    int joint = 0;           // 0-based, StuckJoint only
    double magnitude = 0.0;  // EncoderNoise: rad (1 sigma); LatencySpike: s
    double from_s = 0.0;
    double for_s = 0.0;  // StuckJoint: ignored (for the rest of the run)
};

// Throws std::invalid_argument naming the faulty part and what was expected.
std::vector<InjectedFault> parseInjectedFaults(const std::string& text);
void applyInjectedFaults(const std::vector<InjectedFault>& faults, SimulatedViper& viper);

}  // namespace needlesteer::sim
