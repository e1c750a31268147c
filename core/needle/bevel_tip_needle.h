#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

// The bevel-tip needle in 3D, the model of section II (Webster et al., the paper's [1]): a
// frame at the tip whose x axis is the heading, moved by two inputs only -- insertion
// nu = nu_x and spin omega = omega_x -- under the nonholonomic constraints
// omega_y = nu_y = nu_z = 0 and omega_z = nu kappa: pushed, the tip turns about its own z
// axis, bending towards its +y axis (the bevel side). Spinning while inserting winds the
// path into a helix whose curvature tends to zero, which is what duty cycling exploits. The
// simulated tissue drives this model with the robot's true motion; it is the truth the
// camera sees, never read by the controller.
namespace needlesteer {

class BevelTipNeedle {
  public:
    BevelTipNeedle() = default;
    BevelTipNeedle(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation)
        : position_(position), orientation_(orientation.normalized()) {}

    // omega_x dt: turns the tip (and its bevel) about the heading.
    void spin(double angle_rad);
    // nu dt = ds with omega_z = nu kappa: an exact arc of curvature kappa in the tip's x-y
    // plane.
    void insert(double ds, double kappa);

    const Eigen::Vector3d& position() const { return position_; }
    const Eigen::Quaterniond& orientation() const { return orientation_; }
    Eigen::Vector3d heading() const { return orientation_ * Eigen::Vector3d::UnitX(); }
    // The direction the tip bends towards (the tip's +y axis).
    Eigen::Vector3d bevelSide() const { return orientation_ * Eigen::Vector3d::UnitY(); }

  private:
    Eigen::Vector3d position_{0.0, 0.0, 0.0};
    Eigen::Quaterniond orientation_{Eigen::Quaterniond::Identity()};
};

}  // namespace needlesteer
