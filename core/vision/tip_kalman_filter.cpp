#include "core/vision/tip_kalman_filter.h"

#include <cmath>

#include <Eigen/LU>

#include "core/common/angles.h"

namespace needlesteer::vision {
namespace {

// Displacement of the unicycle along an arc of curvature kappa over ds from heading phi;
// the straight-line limit for |kappa ds| -> 0.
Eigen::Vector2d arcMove(double phi, double kappa, double ds) {
    if (std::abs(kappa * ds) < 1e-7) {
        // Second-order expansion keeps the derivative in kappa right near zero.
        const double turn = 0.5 * kappa * ds;
        return ds * Eigen::Vector2d(std::cos(phi + turn), std::sin(phi + turn));
    }
    const double phi_next = phi + kappa * ds;
    return Eigen::Vector2d(std::sin(phi_next) - std::sin(phi), std::cos(phi) - std::cos(phi_next)) /
           kappa;
}

Eigen::Vector3d innovation(const Eigen::Vector4d& x, const Configuration& z) {
    return {z.position.x() - x(0), z.position.y() - x(1), wrapAngle(z.angle_rad - x(2))};
}

}  // namespace

TipKalmanFilter::TipKalmanFilter(const TipFilterNoise& noise) : noise_(noise) {}

void TipKalmanFilter::reset(const Configuration& q, const Matrix3& q_covariance) {
    x_ << q.position.x(), q.position.y(), q.angle_rad, 0.0;
    p_.setZero();
    p_.topLeftCorner<3, 3>() = q_covariance;
    p_(3, 3) = noise_.curvature_error_sigma_per_mm * noise_.curvature_error_sigma_per_mm;
}

double TipKalmanFilter::curvatureErrorSigma() const {
    return std::sqrt(p_(3, 3));
}

void TipKalmanFilter::predict(double ds, double expected_kappa, double depth_sigma_mm) {
    const double phi = x_(2);
    const double kappa = expected_kappa + x_(3);
    const Eigen::Vector2d move = arcMove(phi, kappa, ds);
    // Jacobian: d move / d phi is the move turned by 90 degrees; d move / d kappa by
    // central differences of the closed form (well conditioned at any kappa).
    const Eigen::Vector2d d_phi(-move.y(), move.x());
    const double h = 1e-6;
    const Eigen::Vector2d d_kappa =
        (arcMove(phi, kappa + h, ds) - arcMove(phi, kappa - h, ds)) / (2.0 * h);
    Matrix4 f = Matrix4::Identity();
    f.block<2, 1>(0, 2) = d_phi;
    f.block<2, 1>(0, 3) = d_kappa;
    f(2, 3) = ds;

    // Process noise: the depth increment's error along the heading, short-term curvature
    // noise turning the heading (and displacing the tip by half of that over the step),
    // lateral wander, heading wander, and the slow drift of the curvature error.
    const double abs_ds = std::abs(ds);
    const double sigma_ds = depth_sigma_mm >= 0.0
                                ? depth_sigma_mm
                                : noise_.depth_sigma_fraction * abs_ds + noise_.depth_sigma_mm;
    const double mid = phi + 0.5 * kappa * ds;
    const Eigen::Vector2d heading(std::cos(mid), std::sin(mid));
    const Eigen::Vector2d normal(-heading.y(), heading.x());
    const double sigma_turn = noise_.curvature_sigma_per_mm * abs_ds;
    Matrix4 q = Matrix4::Zero();
    q.topLeftCorner<2, 2>() = sigma_ds * sigma_ds * heading * heading.transpose() +
                              (std::pow(0.5 * sigma_turn * abs_ds, 2) +
                               std::pow(noise_.position_sigma_per_sqrt_mm, 2) * abs_ds) *
                                  normal * normal.transpose();
    const double sigma_angle = degToRad(noise_.angle_sigma_deg_per_frame);
    q(2, 2) = sigma_turn * sigma_turn + sigma_angle * sigma_angle;
    const Eigen::Vector2d cross = 0.5 * abs_ds * sigma_turn * sigma_turn * normal;
    q(0, 2) = q(2, 0) = cross.x();
    q(1, 2) = q(2, 1) = cross.y();
    q(3, 3) = std::pow(noise_.curvature_error_drift_per_sqrt_mm, 2) * abs_ds;

    x_.head<2>() += move;
    x_(2) = wrapAngle(phi + kappa * ds);
    p_ = f * p_ * f.transpose() + q;
}

double TipKalmanFilter::mahalanobis2(const Configuration& z, const Matrix3& r) const {
    const Eigen::Vector3d y = innovation(x_, z);
    const Matrix3 s = p_.topLeftCorner<3, 3>() + r;
    return y.dot(s.inverse() * y);
}

void TipKalmanFilter::update(const Configuration& z, const Matrix3& r) {
    // The measurement is q itself: H = [I3 0].
    const Eigen::Vector3d y = innovation(x_, z);
    const Matrix3 s = p_.topLeftCorner<3, 3>() + r;
    const Eigen::Matrix<double, 4, 3> k = p_.leftCols<3>() * s.inverse();
    x_ += k * y;
    x_(2) = wrapAngle(x_(2));
    // Joseph form: stays symmetric positive definite.
    Eigen::Matrix<double, 3, 4> h = Eigen::Matrix<double, 3, 4>::Zero();
    h.leftCols<3>().setIdentity();
    const Matrix4 i_kh = Matrix4::Identity() - k * h;
    p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose();
}

Configuration TipKalmanFilter::state() const {
    Configuration q;
    q.position = x_.head<2>();
    q.angle_rad = x_(2);
    return q;
}

}  // namespace needlesteer::vision
