#include "core/kinematics/viper_s650.h"

#include <gtest/gtest.h>

#include <random>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

JointVector deg(double q1, double q2, double q3, double q4, double q5, double q6) {
    JointVector q;
    q << q1, q2, q3, q4, q5, q6;
    return q * kPi / 180.0;
}

JointVector randomJoints(const SerialManipulator& arm, std::mt19937_64& rng) {
    JointVector q;
    for (int i = 0; i < kArmJoints; ++i) {
        std::uniform_real_distribution<double> u(arm.joint(i).lower_limit,
                                                 arm.joint(i).upper_limit);
        q(i) = u(rng);
    }
    return q;
}

// A needle holder 60 mm below the tool changer, turned 30 deg about its axis and offset
// 5 mm sideways; a base frame lifted onto a 0.2 m pedestal and turned about z.
DualQuaternion testTool() {
    return DualQuaternion::fromRotationTranslation(
        Eigen::Quaterniond(
            Eigen::AngleAxisd(degToRad(30.0), Eigen::Vector3d(0.2, 0.1, 1.0).normalized())),
        Eigen::Vector3d(0.005, 0.0, 0.060));
}
DualQuaternion testBase() {
    return DualQuaternion::fromRotationTranslation(
        Eigen::Quaterniond(Eigen::AngleAxisd(degToRad(-40.0), Eigen::Vector3d::UnitZ())),
        Eigen::Vector3d(0.1, -0.3, 0.2));
}

void expectPose(const DualQuaternion& x, const Eigen::Matrix3d& r, const Eigen::Vector3d& p) {
    const Eigen::Isometry3d t = x.toTransform();
    EXPECT_TRUE(t.linear().isApprox(r, 1e-12)) << t.linear();
    EXPECT_LT((t.translation() - p).norm(), 1e-12) << t.translation().transpose();
    EXPECT_TRUE(x.isUnit(1e-12));
}

TEST(ViperS650, ZeroPoseIsTheArmStraightUp) {
    // At q = 0 the upper arm lies along +x (a1 + a2 = 0.345 m at shoulder height 0.335 m), the
    // forearm stands up (the -pi offset of joint 3 turns a3 = 0.09 m back towards -x), and the
    // -pi offsets of joints 3 and 6 cancel in the orientation: R = I,
    // p = (0.075 + 0.270 - 0.090, 0, 0.335 + 0.295 + 0.1816) = (0.255, 0, 0.8116).
    const SerialManipulator arm = viperS650();
    expectPose(arm.fkm(JointVector::Zero()), Eigen::Matrix3d::Identity(), {0.255, 0.0, 0.8116});
}

TEST(ViperS650, KnownConfigurations) {
    const SerialManipulator arm = viperS650();
    // Joint 1 at 90 deg swings the upright arm onto +y; joint 6 at 30 deg adds to it about the
    // same vertical axis: R = Rz(120 deg).
    expectPose(arm.fkm(deg(90, 0, 0, 0, 0, 30)),
               Eigen::AngleAxisd(degToRad(120.0), Eigen::Vector3d::UnitZ()).toRotationMatrix(),
               {0.0, 0.255, 0.8116});
    // Wrist bent 90 deg: the flange offset d6 = 0.1816 m lies along +x from the wrist centre
    // (0.255, 0, 0.335 + 0.295); the tool z axis is +x, its x axis -z.
    Eigen::Matrix3d r;
    r << 0, 0, 1, 0, 1, 0, -1, 0, 0;
    expectPose(arm.fkm(deg(0, 0, 0, 0, 90, 0)), r, {0.255 + 0.1816, 0.0, 0.63});
    // Upper arm raised vertical (joint 2 at -90 deg) and the forearm kept vertical above it
    // (joint 3 at 90 deg): the elbow at (0.075, 0, 0.335 + 0.270); a3 points back along -x.
    expectPose(arm.fkm(deg(0, -90, 90, 0, 0, 0)), Eigen::Matrix3d::Identity(),
               {0.075 - 0.090, 0.0, 0.605 + 0.295 + 0.1816});
}

TEST(ViperS650, ToolAndBaseFramesComposeOnBothSides) {
    SerialManipulator arm = viperS650();
    const JointVector q = deg(10, -30, 120, 20, 60, -45);
    const DualQuaternion bare = arm.fkm(q);
    arm.setBaseFrame(testBase());
    arm.setToolFrame(testTool());
    EXPECT_TRUE(arm.fkm(q).vec8().isApprox((testBase() * bare * testTool()).vec8(), 1e-14));
    EXPECT_TRUE(arm.fkm(q, 6).vec8().isApprox((testBase() * bare).vec8(), 1e-14));
}

TEST(ViperS650, LimitsFollowTheDatasheet) {
    const SerialManipulator arm = viperS650();
    EXPECT_NEAR(radToDeg(arm.joint(1).lower_limit), -190.0, 1e-12);
    EXPECT_NEAR(radToDeg(arm.joint(2).upper_limit), 256.0, 1e-12);
    EXPECT_NEAR(radToDeg(arm.joint(5).max_speed), 600.0, 1e-12);
    EXPECT_EQ(arm.firstJointOutsideLimits(JointVector::Zero()), -1);
    EXPECT_EQ(arm.firstJointOutsideLimits(deg(0, 50, 0, 0, 0, 0)), 1);
    EXPECT_EQ(arm.firstJointOutsideLimits(deg(0, 0, -30, 0, 0, 0)), 2);
}

class ViperJacobians : public ::testing::TestWithParam<bool> {
  protected:
    SerialManipulator arm() const {
        SerialManipulator a = viperS650();
        if (GetParam()) {
            a.setBaseFrame(testBase());
            a.setToolFrame(testTool());
        }
        return a;
    }
};

TEST_P(ViperJacobians, PoseJacobianMatchesFiniteDifferences) {
    const SerialManipulator a = arm();
    std::mt19937_64 rng(GetParam() ? 21 : 20);
    constexpr double h = 1e-6;
    for (int trial = 0; trial < 40; ++trial) {
        const JointVector q = randomJoints(a, rng);
        const PoseJacobian j = a.poseJacobian(q);
        for (int i = 0; i < kArmJoints; ++i) {
            JointVector qp = q, qm = q;
            qp(i) += h;
            qm(i) -= h;
            const Vector8d fd = (a.fkm(qp).vec8() - a.fkm(qm).vec8()) / (2.0 * h);
            EXPECT_LT((j.col(i) - fd).norm(), 1e-8) << "joint " << i << " trial " << trial;
        }
    }
}

TEST_P(ViperJacobians, GeometricJacobianMatchesFiniteDifferences) {
    const SerialManipulator a = arm();
    std::mt19937_64 rng(GetParam() ? 31 : 30);
    constexpr double h = 1e-6;
    for (int trial = 0; trial < 40; ++trial) {
        const JointVector q = randomJoints(a, rng);
        const GeometricJacobian j = a.geometricJacobian(q);
        const DualQuaternion x = a.fkm(q);
        for (int i = 0; i < kArmJoints; ++i) {
            JointVector qp = q, qm = q;
            qp(i) += h;
            qm(i) -= h;
            const DualQuaternion xp = a.fkm(qp), xm = a.fkm(qm);
            const Eigen::Vector3d v = (xp.translation() - xm.translation()) / (2.0 * h);
            // omega from r_dot = (1/2) omega r: omega = 2 r_dot r*.
            Eigen::Quaterniond r_dot;
            r_dot.coeffs() = (xp.P().coeffs() - xm.P().coeffs()) / (2.0 * h);
            const Eigen::Vector3d w = 2.0 * (r_dot * x.P().conjugate()).vec();
            EXPECT_LT((j.col(i).head<3>() - v).norm(), 1e-8) << "joint " << i;
            EXPECT_LT((j.col(i).tail<3>() - w).norm(), 1e-8) << "joint " << i;
        }
    }
}

TEST_P(ViperJacobians, OnePassKinematicsAgreesWithTheSeparateCalls) {
    const SerialManipulator a = arm();
    const JointVector q = deg(-20, -60, 150, 45, -70, 100);
    const ArmKinematics k = a.kinematics(q);
    EXPECT_TRUE(k.pose.vec8().isApprox(a.fkm(q).vec8(), 1e-14));
    EXPECT_TRUE(k.pose_jacobian.isApprox(a.poseJacobian(q), 1e-14));
    EXPECT_TRUE(k.geometric_jacobian.isApprox(a.geometricJacobian(q), 1e-14));
}

INSTANTIATE_TEST_SUITE_P(IdentityAndOffsetFrames, ViperJacobians, ::testing::Bool());

}  // namespace
}  // namespace needlesteer
