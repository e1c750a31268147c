#pragma once

#include <Eigen/Core>

#include "core/kinematics/serial_manipulator.h"

// The controlled variables of the insertion control (section V-B), x = [beta, x, y, nu], and
// their Jacobians over the arm's joints, derived from the end-effector dual quaternion.
//
// beta. With r = (w, x, y, z) the rotation quaternion of the end effector, its z axis in the
// base frame is the third column of R(r):
//   z_e = ( 2(xz + wy), 2(yz - wx), w^2 - x^2 - y^2 + z^2 ) = (R13, R23, R33).
// beta is the angle between the z_e axis and the base z axis, as lines (the Viper inserts
// with z_e pointing down, -z_base, and that posture must read beta = 0 just as z_e = +z_base
// does): beta = atan2(sqrt(R13^2 + R23^2), |R33|), in [0, pi/2]. atan2 keeps full precision
// near 0, where arccos(R33) loses half the digits. (The seed's (5), arcsin(2 q1 q2 - 2 q4 q2),
// is a misprint: its J_beta differentiates arcsin(2(q1 q3 + q4 q2)) = arcsin(R13), one
// horizontal component only, and it takes the dual part of the pose Jacobian where the
// rotation lives in the primary part.)
//
// J_beta. beta depends on r only, so J_beta = (d beta / d r) J_r with J_r the primary (top
// four) rows of the pose Jacobian, and, with s = sqrt(R13^2 + R23^2), c = R33:
//   d beta = (|c| ds - s sgn(c) dc) / (s^2 + c^2),  ds = (R13 dR13 + R23 dR23) / s,
//   dR13/dr = 2 (y, z, w, x),  dR23/dr = 2 (-x, -w, z, y),  dR33/dr = 2 (w, -x, -y, z).
// At beta = 0 (s = 0, the operating point) beta is a cone, |.| of the tilt: it has no
// derivative there, and the 1/s factor makes J_beta blow up just next to it. So the
// controller does not servo beta: it servoes the tilt t = (R13, R23), the horizontal
// components of z_e, which is smooth, zero exactly when beta = 0, and whose Jacobian
// J_t = (dt/dr) J_r stays well conditioned at the operating point. beta is still computed and
// reported in degrees. Where beta is not differentiable, beta_jacobian holds the one-sided
// rates d beta / d theta_j^+ = |J_t column j| / |c| (how fast beta grows when joint j moves
// alone), and beta_differentiable is false.
namespace needlesteer {

// The horizontal components (R13, R23) of the end-effector z axis.
Eigen::Vector2d axisTilt(const Eigen::Quaterniond& r);
// beta in radians, [0, pi/2].
double axisTiltAngle(const Eigen::Quaterniond& r);
// d (R13, R23) / d vec4(r).
Eigen::Matrix<double, 2, 4> axisTiltGradient(const Eigen::Quaterniond& r);

struct InsertionTaskKinematics {
    ArmKinematics arm;
    Eigen::Vector3d position{0.0, 0.0, 0.0};             // end-effector origin in the base frame, m
    Eigen::Vector3d axis{0.0, 0.0, 1.0};                 // end-effector z axis in the base frame
    double beta = 0.0;                                   // rad
    Eigen::Vector2d tilt{0.0, 0.0};                      // (R13, R23)
    Eigen::Matrix<double, 2, kArmJoints> tilt_jacobian;  // J_t = (dt/dr) J_r
    Eigen::Matrix<double, 1, kArmJoints> beta_jacobian;  // J_beta (see above at beta = 0)
    bool beta_differentiable = true;
    // nu is the velocity along z_e: J_nu_axis = z_e^T J_v (J_v the translational rows of the
    // geometric Jacobian).
    Eigen::Matrix<double, 1, kArmJoints> nu_jacobian;
};

InsertionTaskKinematics insertionTaskKinematics(const SerialManipulator& arm, const JointVector& q);

// The task Jacobian of x = [beta, x, y, nu] over joints 1-5 (4x5), as the kinematics command
// prints it: rows J_beta, the x and y rows of J_v, and the nu row.
Eigen::Matrix<double, 4, 5> insertionTaskJacobian(const InsertionTaskKinematics& k);

}  // namespace needlesteer
