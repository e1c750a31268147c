#include "hw/link/telemetry_codec.h"

#include <cmath>

namespace needlesteer::link {

std::vector<double> encodeTelemetry(const TelemetrySample& s) {
    std::vector<double> v;
    v.reserve(kTelemetryValueCount);
    v.push_back(kTelemetryLayoutVersion);
    v.push_back(s.t_s);
    v.insert(v.end(), s.joint_measured.begin(), s.joint_measured.end());
    v.insert(v.end(), s.joint_commanded.begin(), s.joint_commanded.end());
    v.insert(v.end(), s.task_value.begin(), s.task_value.end());
    v.insert(v.end(), s.task_error.begin(), s.task_error.end());
    v.push_back(static_cast<double>(s.fsm_state));
    v.push_back(s.dc_reference);
    v.push_back(s.direction);
    v.push_back(s.omega_rad_s);
    v.push_back(s.nu_mm_s);
    v.push_back(s.insertion_depth_mm);
    v.push_back(s.model_tip_x_mm);
    v.push_back(s.model_tip_y_mm);
    v.push_back(s.model_tip_angle_rad);
    v.push_back(s.measured_tip_valid ? 1.0 : 0.0);
    v.push_back(s.measured_tip_x_mm);
    v.push_back(s.measured_tip_y_mm);
    v.push_back(s.measured_tip_angle_rad);
    v.push_back(s.cycle_work_us);
    v.push_back(s.wake_latency_us);
    v.push_back(static_cast<double>(s.fault_flags));
    return v;
}

std::optional<TelemetrySample> decodeTelemetry(const std::vector<double>& v, std::string& error) {
    if (v.size() != kTelemetryValueCount) {
        error = "telemetry of " + std::to_string(v.size()) + " values; expected " +
                std::to_string(kTelemetryValueCount);
        return std::nullopt;
    }
    if (v[0] != kTelemetryLayoutVersion) {
        error = "telemetry layout version " + std::to_string(v[0]) + "; expected 1";
        return std::nullopt;
    }
    for (const double x : v) {
        if (!std::isfinite(x)) {
            error = "telemetry holds a non-finite value";
            return std::nullopt;
        }
    }
    TelemetrySample s;
    std::size_t i = 1;
    s.t_s = v[i++];
    for (double& q : s.joint_measured) {
        q = v[i++];
    }
    for (double& q : s.joint_commanded) {
        q = v[i++];
    }
    for (double& x : s.task_value) {
        x = v[i++];
    }
    for (double& e : s.task_error) {
        e = v[i++];
    }
    const double fsm = v[i++];
    if (fsm != std::floor(fsm) || fsm < 0.0 || fsm > 3.0) {
        error = "telemetry FSM state " + std::to_string(fsm) + "; expected 0..3 (Fig. 5)";
        return std::nullopt;
    }
    s.fsm_state = static_cast<DutyCycleState>(static_cast<int>(fsm));
    s.dc_reference = v[i++];
    const double direction = v[i++];
    if (direction != 1.0 && direction != -1.0) {
        error = "telemetry direction " + std::to_string(direction) + "; expected +1 or -1";
        return std::nullopt;
    }
    s.direction = static_cast<int>(direction);
    s.omega_rad_s = v[i++];
    s.nu_mm_s = v[i++];
    s.insertion_depth_mm = v[i++];
    s.model_tip_x_mm = v[i++];
    s.model_tip_y_mm = v[i++];
    s.model_tip_angle_rad = v[i++];
    s.measured_tip_valid = v[i++] != 0.0;
    s.measured_tip_x_mm = v[i++];
    s.measured_tip_y_mm = v[i++];
    s.measured_tip_angle_rad = v[i++];
    s.cycle_work_us = v[i++];
    s.wake_latency_us = v[i++];
    const double faults = v[i++];
    if (faults < 0.0 || faults > 4294967295.0 || faults != std::floor(faults)) {
        error = "telemetry fault flags are not a 32-bit bit set";
        return std::nullopt;
    }
    s.fault_flags = static_cast<std::uint32_t>(faults);
    return s;
}

}  // namespace needlesteer::link
