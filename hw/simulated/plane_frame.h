#pragma once

#include <Eigen/Core>

#include "core/geometry/configuration.h"

// Where the phantom's plane is in the robot's world. The plane frame (docs/scenario-format.md)
// is the rectified image: millimetres, x right, y down, angles from +x towards +y. The phantom
// plane is vertical, facing the camera, and contains the needle: the robot inserts straight
// down (-z of its base frame), so the scenario's entry heading maps to -z_base. With a = the
// entry angle, h = (cos a, sin a) the entry heading and n = (-sin a, cos a) its in-plane normal,
// and U the horizontal base-frame direction the image's x axis has for a = 90 deg:
//   h -> -Z,  n -> -U,  so  plane x -> sin(a) U - cos(a) Z,  plane y -> -cos(a) U - sin(a) Z,
// and the out-of-plane axis is plane x cross plane y (a right-handed frame, so a spin about the
// needle is the same rotation in both frames). For the usual a = 90 deg (needle pointing down
// the image) plane x is U and plane y is -Z. The entry point (plane mm) sits at `entry_base_m`.
namespace needlesteer {

class PlaneFrame {
  public:
    PlaneFrame(const Configuration& entry, const Eigen::Vector3d& entry_base_m,
               const Eigen::Vector3d& image_x_base = Eigen::Vector3d::UnitY());

    // A plane point (mm) and an out-of-plane offset (mm, along plane x cross plane y) in the
    // base frame (m).
    Eigen::Vector3d toBase(const Eigen::Vector2d& plane_mm, double out_of_plane_mm = 0.0) const;
    // A base-frame point (m) as (x_mm, y_mm, out_of_plane_mm).
    Eigen::Vector3d toPlane(const Eigen::Vector3d& base_m) const;
    // Columns: the plane's x, y and out-of-plane axes in the base frame (a rotation).
    const Eigen::Matrix3d& planeToBase() const { return axes_; }
    const Configuration& entry() const { return entry_; }
    const Eigen::Vector3d& entryBase() const { return entry_base_m_; }

  private:
    Configuration entry_;
    Eigen::Vector3d entry_base_m_;
    Eigen::Matrix3d axes_;
};

}  // namespace needlesteer
