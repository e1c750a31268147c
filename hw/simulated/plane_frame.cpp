#include "hw/simulated/plane_frame.h"

#include <cmath>

#include <Eigen/Geometry>

namespace needlesteer {

PlaneFrame::PlaneFrame(const Configuration& entry, const Eigen::Vector3d& entry_base_m,
                       const Eigen::Vector3d& image_x_base)
    : entry_(entry), entry_base_m_(entry_base_m) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d u = image_x_base - image_x_base.dot(z) * z;  // horizontal part
    u = u.norm() > 0.0 ? Eigen::Vector3d(u.normalized()) : Eigen::Vector3d::UnitY();
    const double a = entry.angle_rad;
    const Eigen::Vector3d plane_x = std::sin(a) * u - std::cos(a) * z;
    const Eigen::Vector3d plane_y = -std::cos(a) * u - std::sin(a) * z;
    axes_.col(0) = plane_x;
    axes_.col(1) = plane_y;
    axes_.col(2) = plane_x.cross(plane_y);
}

Eigen::Vector3d PlaneFrame::toBase(const Eigen::Vector2d& plane_mm, double out_of_plane_mm) const {
    const Eigen::Vector3d local(plane_mm.x() - entry_.position.x(),
                                plane_mm.y() - entry_.position.y(), out_of_plane_mm);
    return entry_base_m_ + 1e-3 * (axes_ * local);
}

Eigen::Vector3d PlaneFrame::toPlane(const Eigen::Vector3d& base_m) const {
    const Eigen::Vector3d local = 1e3 * (axes_.transpose() * (base_m - entry_base_m_));
    return {local.x() + entry_.position.x(), local.y() + entry_.position.y(), local.z()};
}

}  // namespace needlesteer
