#include "core/kinematics/viper_s650.h"

#include "core/common/angles.h"

namespace needlesteer {
namespace {

DhJoint row(double a, double d, double alpha, double offset, double lower_deg, double upper_deg,
            double speed_deg_s) {
    DhJoint j;
    j.a = a;
    j.d = d;
    j.alpha = alpha;
    j.theta_offset = offset;
    j.lower_limit = degToRad(lower_deg);
    j.upper_limit = degToRad(upper_deg);
    j.max_speed = degToRad(speed_deg_s);
    return j;
}

}  // namespace

std::array<DhJoint, kArmJoints> viperS650Joints() {
    return {
        row(0.075, 0.335, -kPi / 2.0, 0.0, -170.0, 170.0, 328.0),
        row(0.270, 0.0, 0.0, 0.0, -190.0, 45.0, 300.0),
        row(0.090, 0.0, -kPi / 2.0, -kPi, -29.0, 256.0, 375.0),
        row(0.0, 0.295, kPi / 2.0, 0.0, -190.0, 190.0, 375.0),
        row(0.0, 0.0, -kPi / 2.0, 0.0, -120.0, 120.0, 375.0),
        row(0.0, 0.0800 + 0.1016, 0.0, -kPi, -360.0, 360.0, 600.0),
    };
}

SerialManipulator viperS650() {
    return SerialManipulator(viperS650Joints());
}

}  // namespace needlesteer
