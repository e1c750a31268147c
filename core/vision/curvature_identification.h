#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

// Identification of the natural curvature kappa_max (section VI-A): "a series of pure
// insertions is performed ... for each insertion, a curve fitting optimization is done"
// (the paper used Matlab's nlinfit, Gauss-Newton with Levenberg-Marquardt modifications);
// "the final estimated natural curvature is given by the mean of the obtained values".
// Here each insertion's tip trajectory gets a geometric circle fit by Eigen's
// Levenberg-Marquardt, with its residuals, its curvature's standard error, and a flag when
// the fit cannot be trusted.
namespace needlesteer::vision {

struct CurvatureFitOptions {
    int min_points = 5;               // fewer is an error, not a fit
    double max_rms_mm = 0.5;          // a larger residual flags the fit
    double max_relative_sigma = 0.2;  // a curvature less certain than this is flagged
    double outlier_fraction = 0.25;   // |kappa_i - median| above this fraction flags it
};

struct InsertionArcFit {
    // Signed curvature in the scenario's convention (dphi/ds, positive turning from +x
    // towards +y), the trajectory being taken in its order (entry first).
    double kappa_per_mm = 0.0;
    double kappa_sigma_per_mm = 0.0;  // standard error from the fit's covariance
    double rms_residual_mm = 0.0;     // geometric distance of the points to the arc
    double max_residual_mm = 0.0;
    int points = 0;
    bool poor = false;
    std::string flag;  // why it is poor
};

struct CurvatureIdentification {
    bool valid = false;             // at least one good fit
    std::string reason;             // why not valid
    double kappa_max_per_mm = 0.0;  // mean |kappa| of the good fits
    double std_per_mm = 0.0;        // their sample standard deviation (0 for one fit)
    int used = 0;                   // good fits in the mean
    std::vector<InsertionArcFit> insertions;
};

// A trajectory no arc can be fitted to (too few points, not finite, all one point).
class InvalidTrajectory : public std::invalid_argument {
  public:
    InvalidTrajectory(int index, const std::string& message)
        : std::invalid_argument(message), index_(index) {}
    int index() const { return index_; }  // which trajectory, from 0; -1 for a single fit

  private:
    int index_;
};

// Fits one trajectory. Throws InvalidTrajectory when it has fewer than
// `options.min_points` points or they are not finite.
InsertionArcFit fitInsertionArc(const std::vector<Eigen::Vector2d>& tip_positions_mm,
                                const CurvatureFitOptions& options = {});

// Fits every trajectory and combines the good ones; flags the insertions whose curvature
// disagrees with the others' median. Throws InvalidTrajectory naming the insertion.
CurvatureIdentification identifyCurvature(
    const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
    const CurvatureFitOptions& options = {});

}  // namespace needlesteer::vision
