#include "core/kinematics/insertion_task.h"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/SVD>

#include "core/common/angles.h"
#include "core/kinematics/vertical_pose_solver.h"
#include "core/kinematics/viper_s650.h"

namespace needlesteer {
namespace {

JointVector deg(double q1, double q2, double q3, double q4, double q5, double q6) {
    JointVector q;
    q << q1, q2, q3, q4, q5, q6;
    return q * kPi / 180.0;
}

SerialManipulator armWithNeedleHolder() {
    SerialManipulator arm = viperS650();
    arm.setToolFrame(DualQuaternion::fromRotationTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(12.0), Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(0.0, 0.0, 0.06)));
    return arm;
}

TEST(AxisTilt, BetaOfKnownRotations) {
    // About x by 20 deg: the z axis tilts by 20 deg towards -y.
    const Eigen::Quaterniond rx(Eigen::AngleAxisd(degToRad(20.0), Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(radToDeg(axisTiltAngle(rx)), 20.0, 1e-12);
    EXPECT_NEAR(axisTilt(rx).x(), 0.0, 1e-15);
    EXPECT_NEAR(axisTilt(rx).y(), -std::sin(degToRad(20.0)), 1e-15);
    // Pointing down (half turn about x) is vertical: beta = 0; tilted 5 deg from down is 5 deg.
    const Eigen::Quaterniond down(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));
    EXPECT_NEAR(axisTiltAngle(down), 0.0, 1e-15);
    const Eigen::Quaterniond tilted =
        Eigen::AngleAxisd(degToRad(5.0), Eigen::Vector3d::UnitY()) * down;
    EXPECT_NEAR(radToDeg(axisTiltAngle(tilted)), 5.0, 1e-12);
    // A turn about z alone never tilts.
    EXPECT_NEAR(axisTiltAngle(Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()))),
                0.0, 1e-15);
    // Tilt is the horizontal part of R e_z.
    const Eigen::Quaterniond any = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
    const Eigen::Vector3d z = any.toRotationMatrix().col(2);
    EXPECT_TRUE(axisTilt(any).isApprox(z.head<2>(), 1e-14));
}

TEST(AxisTilt, GradientMatchesFiniteDifferences) {
    const Eigen::Quaterniond r = Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();
    const Eigen::Matrix<double, 2, 4> g = axisTiltGradient(r);
    constexpr double h = 1e-7;
    for (int i = 0; i < 4; ++i) {
        Eigen::Vector4d dp = vec4(r), dm = vec4(r);
        dp(i) += h;
        dm(i) -= h;
        const Eigen::Vector2d fd =
            (axisTilt(quaternionFromVec4(dp)) - axisTilt(quaternionFromVec4(dm))) / (2.0 * h);
        EXPECT_LT((g.col(i) - fd).norm(), 1e-8);
    }
}

TEST(InsertionTask, BetaJacobianMatchesFiniteDifferencesAwayFromVertical) {
    const SerialManipulator arm = armWithNeedleHolder();
    std::mt19937_64 rng(40);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    constexpr double h = 1e-7;
    int checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        JointVector q = deg(0, -45, 135, 0, 90, 0);
        for (int i = 0; i < kArmJoints; ++i) {
            q(i) += 0.8 * u(rng);
        }
        const InsertionTaskKinematics k = insertionTaskKinematics(arm, q);
        if (k.beta < 1e-3 || k.beta > kPi / 2.0 - 1e-3) {
            continue;  // the FD check needs beta differentiable on both sides
        }
        ASSERT_TRUE(k.beta_differentiable);
        for (int i = 0; i < kArmJoints; ++i) {
            JointVector qp = q, qm = q;
            qp(i) += h;
            qm(i) -= h;
            const double fd =
                (insertionTaskKinematics(arm, qp).beta - insertionTaskKinematics(arm, qm).beta) /
                (2.0 * h);
            EXPECT_NEAR(k.beta_jacobian(i), fd, 1e-7) << "joint " << i;
            const Eigen::Vector2d fd_tilt =
                (insertionTaskKinematics(arm, qp).tilt - insertionTaskKinematics(arm, qm).tilt) /
                (2.0 * h);
            EXPECT_LT((k.tilt_jacobian.col(i) - fd_tilt).norm(), 1e-7);
            const double fd_nu = k.axis.dot(insertionTaskKinematics(arm, qp).position -
                                            insertionTaskKinematics(arm, qm).position) /
                                 (2.0 * h);
            EXPECT_NEAR(k.nu_jacobian(i), fd_nu, 1e-7);
        }
        ++checked;
    }
    EXPECT_GT(checked, 40);
}

TEST(InsertionTask, TiltJacobianIsTheHorizontalPartOfOmegaCrossZ) {
    // Two derivations must agree: the paper's, through the rotation quaternion and the primary
    // rows of the pose Jacobian, and the geometric one, d z_e / dt = omega x z_e.
    const SerialManipulator arm = armWithNeedleHolder();
    const JointVector q = deg(15, -50, 140, 10, 80, 30);
    const InsertionTaskKinematics k = insertionTaskKinematics(arm, q);
    for (int i = 0; i < kArmJoints; ++i) {
        const Eigen::Vector3d w = k.arm.geometric_jacobian.col(i).tail<3>();
        EXPECT_LT((k.tilt_jacobian.col(i) - w.cross(k.axis).head<2>()).norm(), 1e-12);
    }
}

TEST(InsertionTask, AtTheVerticalOperatingPointBetaHasOneSidedSlopes) {
    const SerialManipulator arm = armWithNeedleHolder();
    const VerticalPoseSolution home =
        solveVerticalPose(arm, {0.45, 0.05, 0.30}, verticalPoseSeed({0.45, 0.05, 0.30}));
    ASSERT_TRUE(home.converged);
    const InsertionTaskKinematics k = insertionTaskKinematics(arm, home.q);
    EXPECT_LT(k.beta, 1e-11);
    EXPECT_FALSE(k.beta_differentiable);
    // The tilt Jacobian is well conditioned there, together with x, y and nu: the 5x5 task
    // Jacobian the controller inverts has a smallest singular value far from zero.
    Eigen::Matrix<double, 5, 5> j;
    j.topRows<2>() = k.tilt_jacobian.leftCols<5>();
    j.middleRows<2>(2) = k.arm.geometric_jacobian.topRows<2>().leftCols<5>();
    j.row(4) = k.nu_jacobian.leftCols<5>();
    const Eigen::JacobiSVD<Eigen::Matrix<double, 5, 5>> svd(j);
    EXPECT_GT(svd.singularValues()(4), 0.05);
    // The one-sided slope of beta along each joint matches a forward difference.
    constexpr double h = 1e-7;
    for (int i = 0; i < 5; ++i) {
        JointVector qp = home.q;
        qp(i) += h;
        const double fd = insertionTaskKinematics(arm, qp).beta / h;
        EXPECT_NEAR(k.beta_jacobian(i), fd, 1e-5) << "joint " << i;
    }
}

TEST(InsertionTask, TaskJacobianRowsAreBetaXYNu) {
    const SerialManipulator arm = armWithNeedleHolder();
    const JointVector q = deg(15, -50, 140, 10, 80, 30);
    const InsertionTaskKinematics k = insertionTaskKinematics(arm, q);
    const Eigen::Matrix<double, 4, 5> j = insertionTaskJacobian(k);
    EXPECT_TRUE(j.row(0).isApprox(k.beta_jacobian.leftCols<5>()));
    EXPECT_TRUE(j.row(1).isApprox(k.arm.geometric_jacobian.row(0).leftCols<5>()));
    EXPECT_TRUE(j.row(2).isApprox(k.arm.geometric_jacobian.row(1).leftCols<5>()));
    EXPECT_TRUE(j.row(3).isApprox(k.nu_jacobian.leftCols<5>()));
}

TEST(VerticalPoseSolver, FindsTheNeedleVerticalAbovePoints) {
    const SerialManipulator arm = armWithNeedleHolder();
    for (const Eigen::Vector3d& target :
         {Eigen::Vector3d(0.45, 0.0, 0.25), Eigen::Vector3d(0.40, -0.15, 0.10),
          Eigen::Vector3d(0.35, 0.20, 0.35)}) {
        const VerticalPoseSolution s = solveVerticalPose(arm, target, verticalPoseSeed(target));
        ASSERT_TRUE(s.converged) << target.transpose() << " residual " << s.residual;
        const Eigen::Isometry3d t = arm.fkm(s.q).toTransform();
        EXPECT_LT((t.translation() - target).norm(), 1e-12);
        EXPECT_NEAR(t.linear().col(2).z(), -1.0, 1e-12);
        EXPECT_EQ(s.q(5), 0.0);  // joint 6 stays where the paper put it
        EXPECT_LT(s.iterations, 50);
    }
}

TEST(VerticalPoseSolver, ReportsAnUnreachablePoint) {
    const SerialManipulator arm = armWithNeedleHolder();
    const Eigen::Vector3d far(1.5, 0.0, 0.2);
    const VerticalPoseSolution s = solveVerticalPose(arm, far, verticalPoseSeed(far));
    EXPECT_FALSE(s.converged);
    EXPECT_GT(s.residual, 0.5);
}

}  // namespace
}  // namespace needlesteer
