#pragma once

#include <Eigen/Core>

#include "core/kinematics/serial_manipulator.h"

// Inverse kinematics for the insertion posture: joints 1-5 that put the end-effector origin
// at a given point with its z axis pointing straight down (the tilt t of insertion_task.h
// zero, R33 < 0), joint 6 left where it is. Newton iterations on the task Jacobian with
// damped least squares -- the same Jacobian the insertion controller uses -- so the home
// pose of the rig is found by the kinematics, not copied from elsewhere.
namespace needlesteer {

struct VerticalPoseSolution {
    JointVector q = JointVector::Zero();
    bool converged = false;  // residual below tolerance, z axis down, within joint limits
    double residual = 0.0;   // |[t; p - p_target]|, (unitless; m)
    int iterations = 0;
    int joint_outside_limits = -1;  // first joint outside its limits, or -1
};

// A rough elbow-up, wrist-down starting guess for a point in front of the Viper: joint 1
// facing the point, the upper arm raised and the forearm folded down, the wrist bent so the
// flange faces the table. Only a seed: the solver finds the exact pose from it.
JointVector verticalPoseSeed(const Eigen::Vector3d& target);

VerticalPoseSolution solveVerticalPose(const SerialManipulator& arm, const Eigen::Vector3d& target,
                                       const JointVector& seed, double tolerance = 1e-12,
                                       int max_iterations = 200);

}  // namespace needlesteer
