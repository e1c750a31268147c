#pragma once

#include "core/kinematics/serial_manipulator.h"

// The Adept Viper s650 of the paper's experiments (Fig. 6), as a standard DH chain in metres
// and radians. The last translation (0.0800 + 0.1016 m) is the flange plus the tool changer,
// so with no tool frame the end effector is the tool-changer face; the needle holder is a
// further tool transform (SerialManipulator::setToolFrame).
namespace needlesteer {

// (a, d, alpha, theta offset), joint limits and joint speed limits of the Viper s650:
//   1 (0.075, 0.335, -pi/2, 0)     +-170 deg        328 deg/s
//   2 (0.270, 0,      0,    0)     -190/+45 deg     300 deg/s
//   3 (0.090, 0,     -pi/2, -pi)   -29/+256 deg     375 deg/s
//   4 (0,     0.295,  pi/2, 0)     +-190 deg        375 deg/s
//   5 (0,     0,     -pi/2, 0)     +-120 deg        375 deg/s
//   6 (0,     0.1816, 0,    -pi)   +-360 deg        600 deg/s
std::array<DhJoint, kArmJoints> viperS650Joints();

// The arm with identity base and tool frames.
SerialManipulator viperS650();

}  // namespace needlesteer
