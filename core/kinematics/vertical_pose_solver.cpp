#include "core/kinematics/vertical_pose_solver.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "core/common/angles.h"
#include "core/kinematics/insertion_task.h"

namespace needlesteer {

JointVector verticalPoseSeed(const Eigen::Vector3d& target) {
    JointVector seed;
    seed << std::atan2(target.y(), target.x()), degToRad(-45.0), degToRad(135.0), 0.0,
        degToRad(90.0), 0.0;
    return seed;
}

VerticalPoseSolution solveVerticalPose(const SerialManipulator& arm, const Eigen::Vector3d& target,
                                       const JointVector& seed, double tolerance,
                                       int max_iterations) {
    using Vector5d = Eigen::Matrix<double, 5, 1>;
    using Matrix5d = Eigen::Matrix<double, 5, 5>;
    VerticalPoseSolution out;
    out.q = seed;
    for (out.iterations = 0; out.iterations <= max_iterations; ++out.iterations) {
        const InsertionTaskKinematics k = insertionTaskKinematics(arm, out.q);
        Vector5d error;
        error << k.tilt, k.position - target;
        out.residual = error.norm();
        if (out.residual < tolerance) {
            break;
        }
        Matrix5d j;
        j.topRows<2>() = k.tilt_jacobian.leftCols<5>();
        j.bottomRows<3>() = k.arm.geometric_jacobian.topRows<3>().leftCols<5>();
        // Damped least squares: a small constant damping keeps the step finite through a
        // singular seed; Newton's quadratic convergence returns once the residual is small.
        const double damping = std::min(1e-2, out.residual) * 1e-2;
        const Matrix5d jjt = j * j.transpose() + damping * Matrix5d::Identity();
        const Vector5d step = j.transpose() * jjt.llt().solve(-error);
        out.q.head<5>() += step;
    }
    const InsertionTaskKinematics k = insertionTaskKinematics(arm, out.q);
    // Newton may wander a full turn away on a revolute joint: bring it back into range.
    for (int i = 0; i < 5; ++i) {
        for (const double turn : {-2.0 * kPi, 2.0 * kPi}) {
            if (arm.firstJointOutsideLimits(out.q) == i) {
                JointVector shifted = out.q;
                shifted(i) += turn;
                if (shifted(i) >= arm.joint(i).lower_limit &&
                    shifted(i) <= arm.joint(i).upper_limit) {
                    out.q = shifted;
                }
            }
        }
    }
    out.joint_outside_limits = arm.firstJointOutsideLimits(out.q);
    out.converged = out.residual < tolerance && k.axis.z() < 0.0 && out.joint_outside_limits < 0;
    return out;
}

}  // namespace needlesteer
