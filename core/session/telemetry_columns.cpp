#include "core/session/telemetry_columns.h"

#include <cmath>

namespace needlesteer {

// Field accessors as plain function pointers (capture-less lambdas), so writing a row is a
// loop over this table rather than 37 hand-written binds that could drift from the struct.
#define NS_REAL(field)                                                   \
    [](const TelemetrySample& s) { return static_cast<double>(field); }, \
        [](TelemetrySample& s, double v) { field = v; }

const std::array<TelemetryColumn, kTelemetryColumnCount>& telemetryColumns() {
    using T = TelemetrySample;
    static const std::array<TelemetryColumn, kTelemetryColumnCount> columns = {{
        {"t_s", "s", "control clock, seconds from the start of the run", ColumnType::Real,
         NS_REAL(s.t_s)},
        {"joint1_measured_rad", "rad", "measured position of joint 1", ColumnType::Real,
         NS_REAL(s.joint_measured[0])},
        {"joint2_measured_rad", "rad", "measured position of joint 2", ColumnType::Real,
         NS_REAL(s.joint_measured[1])},
        {"joint3_measured_rad", "rad", "measured position of joint 3", ColumnType::Real,
         NS_REAL(s.joint_measured[2])},
        {"joint4_measured_rad", "rad", "measured position of joint 4", ColumnType::Real,
         NS_REAL(s.joint_measured[3])},
        {"joint5_measured_rad", "rad", "measured position of joint 5", ColumnType::Real,
         NS_REAL(s.joint_measured[4])},
        {"joint6_measured_rad", "rad", "measured position of joint 6 (needle spin)",
         ColumnType::Real, NS_REAL(s.joint_measured[5])},
        {"joint1_commanded_rad", "rad", "commanded position of joint 1", ColumnType::Real,
         NS_REAL(s.joint_commanded[0])},
        {"joint2_commanded_rad", "rad", "commanded position of joint 2", ColumnType::Real,
         NS_REAL(s.joint_commanded[1])},
        {"joint3_commanded_rad", "rad", "commanded position of joint 3", ColumnType::Real,
         NS_REAL(s.joint_commanded[2])},
        {"joint4_commanded_rad", "rad", "commanded position of joint 4", ColumnType::Real,
         NS_REAL(s.joint_commanded[3])},
        {"joint5_commanded_rad", "rad", "commanded position of joint 5", ColumnType::Real,
         NS_REAL(s.joint_commanded[4])},
        {"joint6_commanded_rad", "rad", "commanded position of joint 6 (needle spin)",
         ColumnType::Real, NS_REAL(s.joint_commanded[5])},
        {"beta_rad", "rad", "beta: angle between the effector and base z axes, (5)",
         ColumnType::Real, NS_REAL(s.task_value[0])},
        {"x_m", "m", "effector x position", ColumnType::Real, NS_REAL(s.task_value[1])},
        {"y_m", "m", "effector y position", ColumnType::Real, NS_REAL(s.task_value[2])},
        {"nu_m_s", "m/s", "insertion velocity along the effector z axis", ColumnType::Real,
         NS_REAL(s.task_value[3])},
        {"error_beta_rad", "rad", "insertion control error on beta, e = x_des - x",
         ColumnType::Real, NS_REAL(s.task_error[0])},
        {"error_x_m", "m", "insertion control error on x", ColumnType::Real,
         NS_REAL(s.task_error[1])},
        {"error_y_m", "m", "insertion control error on y", ColumnType::Real,
         NS_REAL(s.task_error[2])},
        {"error_nu_m_s", "m/s", "insertion control error on nu", ColumnType::Real,
         NS_REAL(s.task_error[3])},
        {"fsm_state", "", "duty-cycle state (Fig. 5): 0 STOP, 1 INIT, 2 ROT+INS, 3 INS",
         ColumnType::Integer,
         [](const T& s) { return static_cast<double>(static_cast<int>(s.fsm_state)); },
         [](T& s, double v) {
             const int state = static_cast<int>(v);
             s.fsm_state = (state >= 0 && state <= 3) ? static_cast<DutyCycleState>(state)
                                                      : DutyCycleState::Stop;
         }},
        {"dc_reference", "", "duty-cycle reference DC in [0, 1], (1)", ColumnType::Real,
         NS_REAL(s.dc_reference)},
        {"direction", "", "bevel side: +1 or -1 (sign of kappa)", ColumnType::Integer,
         [](const T& s) { return static_cast<double>(s.direction); },
         [](T& s, double v) { s.direction = static_cast<int>(v); }},
        {"omega_rad_s", "rad/s", "spin command of joint 6", ColumnType::Real,
         NS_REAL(s.omega_rad_s)},
        {"nu_mm_s", "mm/s", "insertion velocity command, (3)", ColumnType::Real,
         NS_REAL(s.nu_mm_s)},
        {"insertion_depth_mm", "mm", "insertion depth", ColumnType::Real,
         NS_REAL(s.insertion_depth_mm)},
        {"model_tip_x_mm", "mm", "model-predicted tip x, plane frame", ColumnType::Real,
         NS_REAL(s.model_tip_x_mm)},
        {"model_tip_y_mm", "mm", "model-predicted tip y, plane frame", ColumnType::Real,
         NS_REAL(s.model_tip_y_mm)},
        {"model_tip_angle_rad", "rad", "model-predicted tip angle, from +x towards +y",
         ColumnType::Real, NS_REAL(s.model_tip_angle_rad)},
        {"measured_tip_valid", "", "1 when a measured tip (click or tracking) is available",
         ColumnType::Integer, [](const T& s) { return s.measured_tip_valid ? 1.0 : 0.0; },
         [](T& s, double v) { s.measured_tip_valid = v != 0.0; }},
        {"measured_tip_x_mm", "mm", "measured tip x, plane frame", ColumnType::Real,
         NS_REAL(s.measured_tip_x_mm)},
        {"measured_tip_y_mm", "mm", "measured tip y, plane frame", ColumnType::Real,
         NS_REAL(s.measured_tip_y_mm)},
        {"measured_tip_angle_rad", "rad", "measured tip angle, from +x towards +y",
         ColumnType::Real, NS_REAL(s.measured_tip_angle_rad)},
        {"cycle_work_us", "us", "time spent in this control cycle's own work", ColumnType::Real,
         NS_REAL(s.cycle_work_us)},
        {"wake_latency_us", "us", "how late the control cycle woke up", ColumnType::Real,
         NS_REAL(s.wake_latency_us)},
        {"fault_flags", "", "bit set of active faults", ColumnType::Integer,
         [](const T& s) { return static_cast<double>(s.fault_flags); },
         [](T& s, double v) { s.fault_flags = static_cast<std::uint32_t>(v); }},
    }};
    return columns;
}

#undef NS_REAL

}  // namespace needlesteer
