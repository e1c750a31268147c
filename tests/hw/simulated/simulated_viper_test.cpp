#include "hw/simulated/simulated_viper.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/angles.h"
#include "core/kinematics/viper_s650.h"
#include "hw/robot/robot.h"

namespace needlesteer {
namespace {

constexpr double kDt = 0.001;

class SimulatedViperTest : public ::testing::Test {
  protected:
    explicit SimulatedViperTest(SimulatedViperOptions o = options())
        : arm_(viperS650()), viper_(arm_, o) {}
    static SimulatedViperOptions options() {
        SimulatedViperOptions o;
        o.initial_position << 0.0, -0.5, 2.0, 0.0, 1.0, 0.0;
        o.encoder_resolution_rad = 0.0;
        return o;
    }
    // Steps the servo for `seconds` with a constant command.
    void hold(const JointVector& command, double seconds) {
        const int n = static_cast<int>(std::lround(seconds / kDt));
        for (int i = 0; i < n; ++i) {
            viper_.read(t_, kDt);
            viper_.commands() = command;
            viper_.write(t_, kDt);
            t_ += kDt;
        }
        viper_.read(t_, kDt);
    }
    SerialManipulator arm_;
    SimulatedViper viper_;
    double t_ = 0.0;
};

TEST_F(SimulatedViperTest, FirstOrderLagReachesSixtyThreePercentAfterTau) {
    JointVector command = options().initial_position;
    command(0) += 0.01;  // small: well under the speed limit
    hold(command, 0.010);
    // The command written at t is in force from t: after tau = 10 ms, 1 - 1/e of the step.
    EXPECT_NEAR(viper_.truePositions()(0), 0.01 * (1.0 - std::exp(-1.0)), 1e-9);
    hold(command, 0.1);
    EXPECT_NEAR(viper_.truePositions()(0), 0.01, 1e-6);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(1), -0.5);  // the others hold
}

TEST_F(SimulatedViperTest, SpeedIsLimitedToTheJointMaximum) {
    JointVector command = options().initial_position;
    command(5) += 2.0;  // joint 6: 600 deg/s at most
    hold(command, 0.1);
    EXPECT_NEAR(viper_.truePositions()(5), degToRad(600.0) * 0.1, 1e-9);
}

TEST_F(SimulatedViperTest, NotCommandedJointsHold) {
    JointVector command = RobotHardware::notCommanded();
    command(2) = 2.05;
    hold(command, 0.2);
    EXPECT_NEAR(viper_.truePositions()(2), 2.05, 1e-6);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(0), 0.0);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(4), 1.0);
}

TEST_F(SimulatedViperTest, EmergencyStopFreezesTheArmAndIgnoresCommands) {
    JointVector command = options().initial_position;
    command(0) += 0.1;
    hold(command, 0.01);
    viper_.emergencyStop();
    const double at_stop = viper_.truePositions()(0);
    hold(command, 0.1);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(0), at_stop);
    EXPECT_NE(viper_.faults() & robotFaultBit(RobotFault::EmergencyStop), 0U);
    viper_.releaseEmergencyStop();
    viper_.read(t_, kDt);
    EXPECT_EQ(viper_.faults(), 0U);
    hold(RobotHardware::notCommanded(), 0.05);  // after release it holds, no jump
    EXPECT_DOUBLE_EQ(viper_.truePositions()(0), at_stop);
}

TEST_F(SimulatedViperTest, EndStopClampsAndReportsAHardStop) {
    JointVector command = options().initial_position;
    command(4) = degToRad(150.0);  // joint 5 stops at 120 deg
    hold(command, 1.0);
    EXPECT_NEAR(viper_.truePositions()(4), degToRad(120.0), 1e-12);
    EXPECT_NE(viper_.faults() & robotFaultBit(RobotFault::HardStop), 0U);
}

TEST_F(SimulatedViperTest, StuckJointAndNoiseBurstAreInjected) {
    viper_.injectStuckJoint(1, 0.05, 0.15);
    viper_.injectEncoderNoiseBurst(0.01, 0.3, 0.4);
    JointVector command = options().initial_position;
    command(1) += 0.02;
    hold(command, 0.05);
    const double before = viper_.truePositions()(1);
    hold(command, 0.09);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(1), before);  // stuck
    hold(command, 0.1);
    EXPECT_NEAR(viper_.truePositions()(1), -0.48, 1e-4);  // moving again
    hold(command, 0.1);                                   // t = 0.34: inside the burst
    EXPECT_GT(std::abs(viper_.positions()(0) - viper_.truePositions()(0)), 1e-5);
    hold(command, 0.1);  // t = 0.44: after it
    EXPECT_DOUBLE_EQ(viper_.positions()(0), viper_.truePositions()(0));
}

class LatencyTest : public SimulatedViperTest {
  protected:
    LatencyTest() : SimulatedViperTest(withLatency()) {}
    static SimulatedViperOptions withLatency() {
        SimulatedViperOptions o = options();
        o.command_latency_s = 0.005;
        o.servo_time_constant_s.setConstant(1e-9);  // a stiff servo shows the delay clearly
        return o;
    }
};

TEST_F(LatencyTest, CommandsTakeEffectAfterTheLatencyAndInOrderAfterASpike) {
    JointVector command = options().initial_position;
    command(0) = 0.001;
    hold(command, 0.004);
    EXPECT_DOUBLE_EQ(viper_.truePositions()(0), 0.0);  // still on the way
    hold(command, 0.002);
    EXPECT_NEAR(viper_.truePositions()(0), 0.001, 1e-12);
    // A 50 ms spike: a command sent inside it waits 55 ms.
    viper_.injectLatencySpike(0.05, t_, t_ + 0.01);
    command(0) = 0.002;
    hold(command, 0.04);
    EXPECT_NEAR(viper_.truePositions()(0), 0.001, 1e-12);
    hold(command, 0.03);
    EXPECT_NEAR(viper_.truePositions()(0), 0.002, 1e-12);
}

TEST(SimulatedViperEncoders, QuantiseAndAddNoise) {
    const SerialManipulator arm = viperS650();
    SimulatedViperOptions o;
    o.initial_position.setConstant(0.1234567);
    o.encoder_resolution_rad = 1e-4;
    SimulatedViper quantised(arm, o);
    quantised.read(0.0, kDt);
    EXPECT_NEAR(quantised.positions()(0), 0.1235, 1e-12);
    o.encoder_resolution_rad = 0.0;
    o.encoder_noise_rad = 1e-3;
    SimulatedViper noisy(arm, o);
    double sum2 = 0.0;
    for (int i = 0; i < 2000; ++i) {
        noisy.read(i * kDt, kDt);
        sum2 += std::pow(noisy.positions()(3) - 0.1234567, 2);
    }
    EXPECT_NEAR(std::sqrt(sum2 / 2000.0), 1e-3, 1e-4);
}

TEST(RobotLifecycle, EnforcesTransitionsAndRefusesCommandsUnlessActive) {
    const SerialManipulator arm = viperS650();
    SimulatedViperOptions o;
    o.initial_position << 0.0, -0.5, 2.0, 0.0, 1.0, 0.0;
    SimulatedViper viper(arm, o);
    Robot robot(viper);
    EXPECT_EQ(robot.state(), LifecycleState::Unconfigured);
    EXPECT_FALSE(robot.activate());  // not configured yet
    EXPECT_FALSE(robot.read(0.0, kDt));
    EXPECT_TRUE(robot.configure());
    EXPECT_EQ(robot.state(), LifecycleState::Inactive);
    EXPECT_TRUE(robot.read(0.0, kDt));
    EXPECT_FALSE(robot.setCommand(JointVector::Zero()));
    EXPECT_FALSE(robot.write(0.0, kDt));
    EXPECT_NE(robot.faults() & robotFaultBit(RobotFault::NotActive), 0U);
    EXPECT_TRUE(robot.activate());
    EXPECT_TRUE(std::isnan(viper.commands()(0)));  // commands start as not commanded
    EXPECT_EQ(robot.faults(), 0U);
    EXPECT_TRUE(robot.setCommand(o.initial_position));
    EXPECT_TRUE(robot.write(0.0, kDt));
    EXPECT_TRUE(robot.deactivate());
    EXPECT_FALSE(robot.deactivate());
    EXPECT_TRUE(robot.activate());

    // The e-stop, from any thread, puts the robot in Error at the next read.
    robot.emergencyStop();
    robot.read(0.001, kDt);
    EXPECT_EQ(robot.state(), LifecycleState::Error);
    EXPECT_FALSE(robot.setCommand(o.initial_position));
    EXPECT_FALSE(robot.recover());  // the e-stop is still engaged
    viper.releaseEmergencyStop();
    EXPECT_TRUE(robot.recover());
    EXPECT_EQ(robot.state(), LifecycleState::Unconfigured);
    EXPECT_TRUE(robot.configure());
    EXPECT_TRUE(robot.activate());
}

}  // namespace
}  // namespace needlesteer
