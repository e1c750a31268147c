#include "core/kinematics/insertion_task.h"

#include <cmath>

namespace needlesteer {
namespace {

// Below this horizontal component beta is treated as 0, where it has no derivative.
constexpr double kTiltDifferentiable = 1e-12;

double axisVertical(const Eigen::Quaterniond& r) {
    return r.w() * r.w() - r.x() * r.x() - r.y() * r.y() + r.z() * r.z();
}

Eigen::RowVector4d axisVerticalGradient(const Eigen::Quaterniond& r) {
    return 2.0 * Eigen::RowVector4d(r.w(), -r.x(), -r.y(), r.z());
}

}  // namespace

Eigen::Vector2d axisTilt(const Eigen::Quaterniond& r) {
    return {2.0 * (r.x() * r.z() + r.w() * r.y()), 2.0 * (r.y() * r.z() - r.w() * r.x())};
}

double axisTiltAngle(const Eigen::Quaterniond& r) {
    return std::atan2(axisTilt(r).norm(), std::abs(axisVertical(r)));
}

Eigen::Matrix<double, 2, 4> axisTiltGradient(const Eigen::Quaterniond& r) {
    Eigen::Matrix<double, 2, 4> g;
    g << r.y(), r.z(), r.w(), r.x(),  //
        -r.x(), -r.w(), r.z(), r.y();
    return 2.0 * g;
}

InsertionTaskKinematics insertionTaskKinematics(const SerialManipulator& arm,
                                                const JointVector& q) {
    InsertionTaskKinematics k;
    k.arm = arm.kinematics(q);
    const Eigen::Quaterniond& r = k.arm.pose.P();
    k.position = k.arm.pose.translation();
    k.axis = r * Eigen::Vector3d::UnitZ();

    const auto j_r = k.arm.pose_jacobian.topRows<4>();
    k.tilt = axisTilt(r);
    k.tilt_jacobian = axisTiltGradient(r) * j_r;

    const double s = k.tilt.norm();
    const double c = axisVertical(r);
    k.beta = std::atan2(s, std::abs(c));
    const double sign_c = c < 0.0 ? -1.0 : 1.0;
    if (s > kTiltDifferentiable) {
        // d beta = (|c| ds - s sgn(c) dc) / (s^2 + c^2), ds = t . dt / s.
        const Eigen::Matrix<double, 1, kArmJoints> ds = (k.tilt.transpose() / s) * k.tilt_jacobian;
        const Eigen::Matrix<double, 1, kArmJoints> dc = axisVerticalGradient(r) * j_r;
        k.beta_jacobian = (std::abs(c) * ds - s * sign_c * dc) / (s * s + c * c);
        k.beta_differentiable = true;
    } else {
        // The cone's one-sided slopes: beta(theta + h e_j) = |h| |J_t e_j| / |c| + O(h^2).
        for (int j = 0; j < kArmJoints; ++j) {
            k.beta_jacobian(j) = k.tilt_jacobian.col(j).norm() / std::abs(c);
        }
        k.beta_differentiable = false;
    }

    k.nu_jacobian = k.axis.transpose() * k.arm.geometric_jacobian.topRows<3>();
    return k;
}

Eigen::Matrix<double, 4, 5> insertionTaskJacobian(const InsertionTaskKinematics& k) {
    Eigen::Matrix<double, 4, 5> j;
    j.row(0) = k.beta_jacobian.leftCols<5>();
    j.row(1) = k.arm.geometric_jacobian.row(0).leftCols<5>();
    j.row(2) = k.arm.geometric_jacobian.row(1).leftCols<5>();
    j.row(3) = k.nu_jacobian.leftCols<5>();
    return j;
}

}  // namespace needlesteer
