#pragma once

#include <Eigen/Core>

#include "core/geometry/configuration.h"

// Temporal filtering of the tip configuration q = (x, y, phi): an extended Kalman filter
// whose prediction is the needle's own kinematic model (section II: a unicycle with
// omega_z = nu kappa), so that between frames the tip moves along an arc of the expected
// curvature by the insertion depth the robot reports, and a measurement from the image
// corrects it. The state carries, besides q, the error of the expected curvature
// (delta kappa, a slow random walk): when the tissue curves otherwise than the plan expects
// — the very uncertainty the adaptive replanning compensates — the filter learns it from
// the images instead of lagging behind a wrong prior.
namespace needlesteer::vision {

struct TipFilterNoise {
    double position_sigma_per_sqrt_mm = 0.05;     // lateral wander per mm inserted (mm/sqrt(mm))
    double curvature_sigma_per_mm = 0.002;        // short-term curvature noise (tissue), 1/mm
    double curvature_error_sigma_per_mm = 0.004;  // initial uncertainty of the expected curvature
    double curvature_error_drift_per_sqrt_mm = 0.0003;  // its random walk per sqrt(mm) inserted
    double depth_sigma_fraction = 0.15;                 // relative error of the depth increment
    double depth_sigma_mm = 0.05;                       // and its floor
    double angle_sigma_deg_per_frame = 0.15;            // heading wander per frame
};

class TipKalmanFilter {
  public:
    using Vector4 = Eigen::Vector4d;
    using Matrix4 = Eigen::Matrix4d;
    using Matrix3 = Eigen::Matrix3d;

    explicit TipKalmanFilter(const TipFilterNoise& noise = {});

    // Starts at `q` with covariance `q_covariance` and no curvature error yet.
    void reset(const Configuration& q, const Matrix3& q_covariance);

    // Prediction by the insertion model: the tip advances `depth_increment_mm` along an arc
    // of signed curvature kappa = `expected_curvature_per_mm` + delta kappa: phi' = phi +
    // kappa ds, and (x, y) follow the closed-form arc. `depth_sigma_mm` overrides the
    // increment's uncertainty when >= 0.
    void predict(double depth_increment_mm, double expected_curvature_per_mm,
                 double depth_sigma_mm = -1.0);

    // Squared Mahalanobis distance of a measured q from the prediction (3 dof).
    double mahalanobis2(const Configuration& z, const Matrix3& measurement_covariance) const;

    // Kalman update with a measured q (angle innovation wrapped).
    void update(const Configuration& z, const Matrix3& measurement_covariance);

    Configuration state() const;
    Matrix3 covariance() const { return p_.topLeftCorner<3, 3>(); }
    double curvatureError() const { return x_(3); }
    double curvatureErrorSigma() const;

  private:
    TipFilterNoise noise_;
    Vector4 x_ = Vector4::Zero();  // x, y (mm), phi (rad), delta kappa (1/mm)
    Matrix4 p_ = Matrix4::Identity();
};

}  // namespace needlesteer::vision
