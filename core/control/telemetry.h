#pragma once

#include <array>
#include <cstdint>

// One control-cycle sample, as the control thread publishes it (lock-free, trivially
// copyable: it crosses threads through an SPSC channel and is written to the session
// database verbatim). Units: seconds, radians, metres for the robot; millimetres and
// radians in the plane frame.
namespace needlesteer {

// The states of the duty-cycle state machine, Fig. 5.
enum class DutyCycleState : std::uint8_t { Stop = 0, Init = 1, RotIns = 2, Ins = 3 };

inline const char* toString(DutyCycleState s) {
    switch (s) {
        case DutyCycleState::Stop:
            return "STOP";
        case DutyCycleState::Init:
            return "INIT";
        case DutyCycleState::RotIns:
            return "ROT+INS";
        case DutyCycleState::Ins:
            return "INS";
    }
    return "?";
}

struct TelemetrySample {
    double t_s = 0.0;                         // control clock, from the start of the run
    std::array<double, 6> joint_measured{};   // rad
    std::array<double, 6> joint_commanded{};  // rad
    std::array<double, 4> task_value{};       // x = [beta (rad), x (m), y (m), nu (m/s)]
    std::array<double, 4> task_error{};       // e = x_des - x
    DutyCycleState fsm_state = DutyCycleState::Stop;
    double dc_reference = 0.0;  // duty cycle in [0, 1]
    int direction = 1;          // bevel side: +1 or -1 (sign of kappa)
    double omega_rad_s = 0.0;   // spin command of joint 6
    double nu_mm_s = 0.0;       // insertion velocity command
    double insertion_depth_mm = 0.0;
    double model_tip_x_mm = 0.0, model_tip_y_mm = 0.0, model_tip_angle_rad = 0.0;
    bool measured_tip_valid = false;
    double measured_tip_x_mm = 0.0, measured_tip_y_mm = 0.0, measured_tip_angle_rad = 0.0;
    double cycle_work_us = 0.0;     // time spent in this cycle's own work
    double wake_latency_us = 0.0;   // how late the cycle woke up
    std::uint32_t fault_flags = 0;  // bit set of active faults (control/faults.h)
};

}  // namespace needlesteer
