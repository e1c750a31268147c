#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "core/kinematics/insertion_task.h"
#include "core/kinematics/serial_manipulator.h"

// The insertion control of section V-B: joints 1-5 keep the end effector vertical at its
// initial x, y and push it along its z axis at the velocity nu the duty-cycle control asks
// for; joint 6 is the duty-cycle control's.
//
// The paper's discrete PID, theta_k = theta_{k-1} + J_k^+ [Kp e_k + Ki sum e_i + Kd (e_k -
// e_{k-1})], written with the measured time step so that its gains do not depend on the
// control rate (the paper's form is this with dt folded into the gains):
//   u = Kp e + Ki sum(e dt) + Kd (e_k - e_{k-1}) / dt        (a task-space velocity)
//   theta_k = theta_{k-1} + J^+ u dt                          (joints 1-5)
// Controlled variables (see insertion_task.h for why the tilt replaces beta):
//   t = (R13, R23), the horizontal components of the end-effector z axis, desired 0 (beta = 0);
//   x, y of the end-effector origin, desired: their values at reset;
//   nu along z_e. Its velocity error is integrated into a depth error, e_s = s_des - s with
//   s_des = integral of nu_des: then Ki sum(e_nu dt) = Ki e_s, and the depth row is
//   u = nu_des + Kp e_s + Ki sum(e_s dt) (velocity feedforward, PI on depth).
// J is square (5 rows, joints 1-5). Its inverse is damped least squares,
// J^T (J J^T + lambda^2 I)^-1, with lambda^2 = lambda_max^2 (1 - w / w0)^2 below the
// manipulability w = |det J| < w0 (Nakamura and Hanafusa), so a singular configuration slows
// the motion instead of producing huge joint steps.
//
// Saturation never distorts the motion: a command that would leave a joint's range (minus a
// margin) or exceed its speed limit is not sent; the controller faults and holds the measured
// pose instead. Anti-windup: each integral is clamped to a bound, and integration pauses
// while the arm lags its command by more than a bound (servo lag, latency, a stuck joint: the
// error then says nothing the integral should remember) and while holding. The command
// itself runs ahead of an arm that does not follow -- the incremental form does that -- which
// is why the steering cycle faults on following error.
namespace needlesteer {

struct PidGains {
    double kp = 0.0;  // 1/s
    double ki = 0.0;  // 1/s^2
    double kd = 0.0;  // unitless
};

struct InsertionControllerConfig {
    // Kp = 20/s, Ki = Kp^2 / 4 = 100/s^2: a critically damped double pole at 10 rad/s (an
    // integrator plant under PI), well inside what a 10 ms servo lag allows.
    PidGains tilt{20.0, 100.0, 0.0};
    PidGains lateral{20.0, 100.0, 0.0};
    PidGains depth{20.0, 100.0, 0.0};
    // Bounds of sum(e dt): with Ki = 100 the integral then adds at most 2 mrad/s of tilt
    // rate and 2 mm/s of velocity.
    double tilt_integral_limit = 2e-5;                     // rad s
    double lateral_integral_limit_m = 2e-5;                // m s
    double depth_integral_limit_m = 2e-5;                  // m s
    double manipulability_threshold = 1e-3;                // w0 (of |det J|)
    double max_damping = 0.05;                             // lambda_max
    double joint_limit_margin_rad = 0.017453292519943295;  // 1 deg
    double speed_limit_fraction = 1.0;                     // of each joint's max speed
    double velocity_window_s = 0.05;            // nu measured over this window (encoder resolution)
    double integration_lead_limit_rad = 0.002;  // |command - measured| pausing integration
};

// The controlled variables as reported, with their errors e = x_des - x.
struct InsertionTaskState {
    double beta_rad = 0.0;
    double x_m = 0.0, y_m = 0.0;
    double nu_m_s = 0.0;      // measured, over velocity_window_s
    double depth_m = 0.0;     // displacement along the initial z axis since reset
    double beta_error = 0.0;  // -beta
    double x_error_m = 0.0, y_error_m = 0.0;
    double nu_error_m_s = 0.0;
    double depth_error_m = 0.0;  // s_des - s
};

class InsertionController {
  public:
    InsertionController(const SerialManipulator& arm, const InsertionControllerConfig& config);

    // Latches the desired x, y and the insertion axis from the measured pose; the command
    // starts at the measured joints, the integrals at zero.
    void reset(const JointVector& measured);
    // After a hold: commands from the measured joints again and the desired depth moved to the
    // measured one (no jump), keeping x, y and the axis of the insertion.
    void resync(const JointVector& measured);

    // Measures the task from the kinematics of the measured joints (computed once per cycle by
    // the caller). Also advances the velocity window: call once per cycle, before update().
    const InsertionTaskState& measure(const InsertionTaskKinematics& k, double dt);

    // One PID step. Returns 0 and sets command() on success; on saturation returns the fault
    // bits (JointLimit, JointSpeed) and holds.
    std::uint32_t update(double dt, const JointVector& measured, double nu_des_m_s,
                         double joint6_command);
    // Holds the given joints (a fault elsewhere): command() = held, integrals frozen.
    void hold(const JointVector& held);

    const JointVector& command() const { return command_; }
    const InsertionTaskState& state() const { return state_; }
    double damping() const { return damping_; }  // lambda of the last step
    // sum(e dt) of the rows tilt x, tilt y, x, y, depth.
    const Eigen::Matrix<double, 5, 1>& integral() const { return integral_; }
    double manipulability() const { return manipulability_; }
    const Eigen::Vector3d& insertionAxis() const { return axis0_; }
    const Eigen::Vector3d& startPosition() const { return p0_; }

  private:
    const SerialManipulator& arm_;
    InsertionControllerConfig config_;
    JointVector command_ = JointVector::Zero();
    InsertionTaskState state_;
    const InsertionTaskKinematics* kinematics_ = nullptr;  // of the current cycle

    Eigen::Vector3d p0_{0.0, 0.0, 0.0};
    Eigen::Vector3d axis0_{0.0, 0.0, -1.0};
    double depth_des_m_ = 0.0;
    Eigen::Matrix<double, 5, 1> integral_ = Eigen::Matrix<double, 5, 1>::Zero();
    Eigen::Matrix<double, 5, 1> previous_error_ = Eigen::Matrix<double, 5, 1>::Zero();
    bool has_previous_error_ = false;
    double damping_ = 0.0;
    double manipulability_ = 0.0;

    // Depth samples for the velocity measurement, a fixed ring.
    static constexpr int kVelocitySamples = 512;
    std::array<double, kVelocitySamples> sample_t_{};
    std::array<double, kVelocitySamples> sample_depth_{};
    int sample_head_ = 0;
    int sample_count_ = 0;
    double clock_s_ = 0.0;
};

}  // namespace needlesteer
