#include "core/control/insertion_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/control/faults.h"
#include "core/kinematics/vertical_pose_solver.h"
#include "core/kinematics/viper_s650.h"

namespace needlesteer {
namespace {

constexpr double kDt = 0.001;

SerialManipulator needleArm(std::array<DhJoint, kArmJoints> joints = viperS650Joints()) {
    SerialManipulator arm(joints);
    arm.setToolFrame(DualQuaternion::fromTranslation({0.0, 0.0, 0.06}));
    return arm;
}

JointVector home(const SerialManipulator& arm) {
    JointVector seed = verticalPoseSeed({0.45, 0.0, 0.30});
    seed(5) = -kPi / 2.0;
    const VerticalPoseSolution s = solveVerticalPose(arm, {0.45, 0.0, 0.30}, seed);
    EXPECT_TRUE(s.converged);
    return s.q;
}

// The controller against an ideal servo (the measured joints are the previous command) or a
// frozen one.
struct Loop {
    const SerialManipulator& arm;
    InsertionController controller;
    JointVector measured;
    std::uint32_t faults = 0;
    bool frozen = false;

    Loop(const SerialManipulator& a, const JointVector& q, InsertionControllerConfig c = {})
        : arm(a), controller(a, c), measured(q) {
        controller.reset(q);
    }
    void step(double nu_des, double joint6) {
        const InsertionTaskKinematics k = insertionTaskKinematics(arm, measured);
        controller.measure(k, kDt);
        faults |= controller.update(kDt, measured, nu_des, joint6);
        if (!frozen) {
            measured = controller.command();
        }
    }
};

TEST(InsertionController, InsertsVerticallyAtTheCommandedVelocity) {
    const SerialManipulator arm = needleArm();
    const JointVector q0 = home(arm);
    Loop loop(arm, q0);
    for (int k = 0; k < 10000; ++k) {
        loop.step(0.001, q0(5));  // 1 mm/s for 10 s
    }
    EXPECT_EQ(loop.faults, 0U);
    const InsertionTaskState& s = loop.controller.state();
    EXPECT_NEAR(s.depth_m, 0.010, 2e-6);
    EXPECT_LT(std::abs(s.x_error_m), 1e-7);
    EXPECT_LT(std::abs(s.y_error_m), 1e-7);
    EXPECT_LT(s.beta_rad, 1e-7);
    EXPECT_NEAR(s.nu_m_s, 0.001, 1e-7);
    // The end effector went straight down: 10 mm lower, same x and y.
    const Eigen::Vector3d p = arm.fkm(loop.measured).translation();
    EXPECT_NEAR(p.z(), 0.30 - 0.010, 2e-6);
    EXPECT_NEAR(p.x(), 0.45, 1e-7);
}

TEST(InsertionController, CorrectsAnInitialPoseErrorAndKeepsJointSixFromTheFsm) {
    const SerialManipulator arm = needleArm();
    const JointVector q0 = home(arm);
    Loop loop(arm, q0);
    // Knock the arm off: about 2 mm and 1.5 deg.
    loop.measured.head<5>() +=
        (Eigen::Matrix<double, 5, 1>() << 0.004, -0.003, 0.003, 0.02, -0.02).finished();
    const InsertionTaskKinematics k = insertionTaskKinematics(arm, loop.measured);
    EXPECT_GT(k.beta, degToRad(1.0));
    double spin = q0(5);
    for (int i = 0; i < 1000; ++i) {
        spin += 2.0 * kPi * kDt;  // joint 6 spinning at 360 deg/s meanwhile
        loop.step(0.0, spin);
    }
    EXPECT_EQ(loop.faults, 0U);
    const InsertionTaskState& s = loop.controller.state();
    EXPECT_LT(std::abs(s.x_error_m), 1e-6);
    EXPECT_LT(std::abs(s.y_error_m), 1e-6);
    EXPECT_LT(s.beta_rad, 1e-5);
    EXPECT_LT(std::abs(s.depth_error_m), 1e-6);
    EXPECT_DOUBLE_EQ(loop.controller.command()(5), spin);
}

TEST(InsertionController, JointLimitFaultsAndHoldsInsteadOfClipping) {
    // Tighten joint 3's upper limit to just above the home pose; inserting (the forearm
    // unfolds) must run into it.
    std::array<DhJoint, kArmJoints> joints = viperS650Joints();
    const SerialManipulator free_arm = needleArm();
    const JointVector q0 = home(free_arm);
    SerialManipulator probe = needleArm();
    Loop probe_loop(probe, q0);
    for (int k = 0; k < 100; ++k) {
        probe_loop.step(0.002, q0(5));
    }
    const double direction = probe_loop.measured(2) > q0(2) ? 1.0 : -1.0;
    if (direction > 0) {
        joints[2].upper_limit = q0(2) + degToRad(1.0) + 0.002;
    } else {
        joints[2].lower_limit = q0(2) - degToRad(1.0) - 0.002;
    }
    const SerialManipulator arm = needleArm(joints);
    Loop loop(arm, q0);
    int fault_step = -1;
    for (int k = 0; k < 100000 && fault_step < 0; ++k) {
        const JointVector before = loop.measured;
        loop.step(0.002, q0(5));
        if (loop.faults != 0) {
            fault_step = k;
            // The command that would cross the limit was not sent: it holds the measurement.
            EXPECT_TRUE(loop.controller.command().isApprox(before));
        }
    }
    ASSERT_GE(fault_step, 0);
    EXPECT_TRUE(hasFault(loop.faults, Fault::JointLimit));
    EXPECT_FALSE(hasFault(loop.faults, Fault::JointSpeed));
    // Never beyond the margin of 1 deg.
    EXPECT_LE(direction * (loop.measured(2) - q0(2)), 0.002 + 1e-12);
}

TEST(InsertionController, SpeedLimitFaultsInsteadOfSaturating) {
    const SerialManipulator arm = needleArm();
    const JointVector q0 = home(arm);
    Loop loop(arm, q0);
    loop.step(0.001, q0(5));
    EXPECT_EQ(loop.faults, 0U);
    loop.step(5.0, q0(5));  // 5 m/s: far beyond what the joints can do
    EXPECT_TRUE(hasFault(loop.faults, Fault::JointSpeed));
    EXPECT_TRUE(loop.controller.command().isApprox(loop.measured));
    // Joint 6 too fast is caught as well.
    Loop spin(arm, q0);
    spin.step(0.0, q0(5) + degToRad(700.0) * kDt);
    EXPECT_TRUE(hasFault(spin.faults, Fault::JointSpeed));
}

TEST(InsertionController, DampedLeastSquaresKeepsStepsFiniteAtTheWristSingularity) {
    // At q = 0 the arm stands upright with joint 5 at 0: the axes of joints 4 and 6 line up,
    // joint 4 then only turns the end effector about its own (vertical) z axis, which none of
    // the five task rows sees, so J is singular.
    const SerialManipulator arm = needleArm();
    const JointVector q = JointVector::Zero();
    Loop loop(arm, q);
    loop.measured(0) += 0.002;  // about 0.5 mm sideways to correct
    loop.step(0.0, q(5));
    EXPECT_GT(loop.controller.damping(), 0.04);
    EXPECT_LT(loop.controller.manipulability(), 1e-12);
    EXPECT_EQ(loop.faults, 0U);
    EXPECT_TRUE(loop.controller.command().allFinite());
    EXPECT_LT((loop.controller.command() - loop.measured).norm(), 1e-3);
    for (int k = 0; k < 2000; ++k) {
        loop.step(0.0, q(5));
    }
    EXPECT_EQ(loop.faults, 0U);
    // The error is still corrected: y through joint 1, which the singularity does not touch.
    EXPECT_LT(std::abs(loop.controller.state().y_error_m), 1e-6);
    EXPECT_LT(std::abs(loop.controller.state().x_error_m), 1e-6);
}

TEST(InsertionController, IntegrationPausesWhileTheArmCannotFollow) {
    const SerialManipulator arm = needleArm();
    const JointVector q0 = home(arm);
    Loop loop(arm, q0);
    loop.measured(0) += 0.002;  // about 0.9 mm sideways
    loop.frozen = true;         // the arm does not move for 3 s
    for (int k = 0; k < 3000; ++k) {
        loop.step(0.0, q0(5));
    }
    // Unpaused, 3 s of a 0.9 mm error would integrate to 2.7 mm s; the integration stopped as
    // soon as the command led the arm by 0.002 rad, within 0.1 s (under 0.09 mm s).
    EXPECT_LT(std::abs(loop.controller.integral()(3)), 0.0009 * 0.1);
    EXPECT_GT(std::abs(loop.controller.integral()(3)), 0.0);
}

TEST(InsertionController, IntegralIsClampedUnderAPersistentError) {
    const SerialManipulator arm = needleArm();
    const JointVector q0 = home(arm);
    InsertionControllerConfig config;
    config.integration_lead_limit_rad = 1.0;  // only the clamp
    Loop loop(arm, q0, config);
    loop.measured(0) += 0.002;  // 0.9 mm sideways, and the arm does not move
    loop.frozen = true;
    for (int k = 0; k < 1000; ++k) {
        loop.step(0.0, q0(5));
    }
    // 1 s of 0.9 mm would be 0.9 mm s; the clamp holds it at 0.02 mm s.
    EXPECT_DOUBLE_EQ(std::abs(loop.controller.integral()(3)), config.lateral_integral_limit_m);
}

}  // namespace
}  // namespace needlesteer
