#include "core/control/insertion_controller.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/control/faults.h"

namespace needlesteer {
namespace {

using Vector5d = Eigen::Matrix<double, 5, 1>;
using Matrix5d = Eigen::Matrix<double, 5, 5>;

double clampAbs(double v, double limit) {
    return std::clamp(v, -limit, limit);
}

}  // namespace

InsertionController::InsertionController(const SerialManipulator& arm,
                                         const InsertionControllerConfig& config)
    : arm_(arm), config_(config) {}

void InsertionController::reset(const JointVector& measured) {
    const InsertionTaskKinematics k = insertionTaskKinematics(arm_, measured);
    p0_ = k.position;
    axis0_ = k.axis;
    depth_des_m_ = 0.0;
    command_ = measured;
    integral_.setZero();
    has_previous_error_ = false;
    sample_count_ = 0;
    sample_head_ = 0;
    clock_s_ = 0.0;
    state_ = InsertionTaskState{};
}

void InsertionController::resync(const JointVector& measured) {
    const InsertionTaskKinematics k = insertionTaskKinematics(arm_, measured);
    depth_des_m_ = axis0_.dot(k.position - p0_);
    command_ = measured;
    integral_.setZero();
    has_previous_error_ = false;
}

const InsertionTaskState& InsertionController::measure(const InsertionTaskKinematics& k,
                                                       double dt) {
    kinematics_ = &k;
    state_.beta_rad = k.beta;
    state_.x_m = k.position.x();
    state_.y_m = k.position.y();
    state_.depth_m = axis0_.dot(k.position - p0_);

    // nu from the depth difference across the window: differentiating every sample would
    // turn the encoders' quantisation into velocity noise.
    clock_s_ += dt > 0.0 ? dt : 0.0;
    sample_head_ = (sample_head_ + 1) % kVelocitySamples;
    sample_t_[static_cast<std::size_t>(sample_head_)] = clock_s_;
    sample_depth_[static_cast<std::size_t>(sample_head_)] = state_.depth_m;
    sample_count_ = std::min(sample_count_ + 1, kVelocitySamples);
    int oldest = sample_head_;
    for (int n = 1; n < sample_count_; ++n) {
        const int i = (sample_head_ - n + kVelocitySamples) % kVelocitySamples;
        oldest = i;
        if (clock_s_ - sample_t_[static_cast<std::size_t>(i)] >= config_.velocity_window_s) {
            break;
        }
    }
    const double span = clock_s_ - sample_t_[static_cast<std::size_t>(oldest)];
    state_.nu_m_s = span > 0.0
                        ? (state_.depth_m - sample_depth_[static_cast<std::size_t>(oldest)]) / span
                        : 0.0;

    state_.beta_error = -k.beta;
    state_.x_error_m = p0_.x() - k.position.x();
    state_.y_error_m = p0_.y() - k.position.y();
    state_.depth_error_m = depth_des_m_ - state_.depth_m;
    return state_;
}

std::uint32_t InsertionController::update(double dt, const JointVector& measured, double nu_des_m_s,
                                          double joint6_command) {
    const InsertionTaskKinematics& k = *kinematics_;
    state_.nu_error_m_s = nu_des_m_s - state_.nu_m_s;

    // Errors e = x_des - x of the five servoed rows: tilt (2), x, y, depth.
    const double depth_des_next = depth_des_m_ + nu_des_m_s * dt;
    Vector5d e;
    e << -k.tilt.x(), -k.tilt.y(), p0_.x() - k.position.x(), p0_.y() - k.position.y(),
        depth_des_next - state_.depth_m;

    const bool arm_follows =
        ((command_ - measured).cwiseAbs().array() <= config_.integration_lead_limit_rad).all();
    Vector5d integral = arm_follows ? Vector5d(integral_ + e * dt) : integral_;
    integral(0) = clampAbs(integral(0), config_.tilt_integral_limit);
    integral(1) = clampAbs(integral(1), config_.tilt_integral_limit);
    integral(2) = clampAbs(integral(2), config_.lateral_integral_limit_m);
    integral(3) = clampAbs(integral(3), config_.lateral_integral_limit_m);
    integral(4) = clampAbs(integral(4), config_.depth_integral_limit_m);
    const Vector5d de =
        has_previous_error_ ? Vector5d((e - previous_error_) / dt) : Vector5d::Zero();

    const PidGains* gains[5] = {&config_.tilt, &config_.tilt, &config_.lateral, &config_.lateral,
                                &config_.depth};
    Vector5d u;
    for (int i = 0; i < 5; ++i) {
        u(i) = gains[i]->kp * e(i) + gains[i]->ki * integral(i) + gains[i]->kd * de(i);
    }
    u(4) += nu_des_m_s;  // velocity feedforward along z_e

    Matrix5d j;
    j.topRows<2>() = k.tilt_jacobian.leftCols<5>();
    j.middleRows<2>(2) = k.arm.geometric_jacobian.topRows<2>().leftCols<5>();
    j.row(4) = k.nu_jacobian.leftCols<5>();

    // Damped least squares, damping only near a singularity.
    manipulability_ = std::abs(j.determinant());
    damping_ = 0.0;
    if (manipulability_ < config_.manipulability_threshold) {
        damping_ = config_.max_damping * (1.0 - manipulability_ / config_.manipulability_threshold);
    }
    const Matrix5d jjt = j * j.transpose() + damping_ * damping_ * Matrix5d::Identity();
    const Vector5d joint_velocity = j.transpose() * jjt.llt().solve(u);

    JointVector next = command_;
    next.head<5>() += joint_velocity * dt;
    next(5) = joint6_command;

    std::uint32_t faults = 0;
    for (int i = 0; i < kArmJoints; ++i) {
        const DhJoint& joint = arm_.joint(i);
        if (!(next(i) >= joint.lower_limit + config_.joint_limit_margin_rad &&
              next(i) <= joint.upper_limit - config_.joint_limit_margin_rad)) {
            faults |= faultBit(Fault::JointLimit);
        }
        if (!(std::abs(next(i) - command_(i)) <=
              joint.max_speed * config_.speed_limit_fraction * dt)) {
            faults |= faultBit(Fault::JointSpeed);
        }
    }
    if (faults != 0) {
        hold(measured);
        return faults;
    }

    command_ = next;
    integral_ = integral;
    previous_error_ = e;
    has_previous_error_ = true;
    depth_des_m_ = depth_des_next;
    return 0;
}

void InsertionController::hold(const JointVector& held) {
    command_ = held;
    has_previous_error_ = false;
}

}  // namespace needlesteer
