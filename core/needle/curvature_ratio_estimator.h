#pragma once

#include <optional>

// Online estimate of how much the needle actually curves compared with the identified
// natural curvature kappa_max, from the tracked tip during the insertion. The paper's
// kappa_max comes from pure insertions before the procedure (section VI-A) and the tissue
// along the real path may differ (the `paper-single-arc` scenario curves 12% less). With
// the tip tracked at every frame the system can measure it. Integrating (2), the heading at
// depth s is theta(s) = theta_0 + r C(s) with C(s) = integral of kappa_max (1 - DC) sign ds
// the commanded turn and r the ratio of achieved to identified curvature; every tracked
// heading is one sample, and r, theta_0 are their least-squares line. A line through all
// samples (rather than differences of neighbours) keeps the tracker's per-frame heading noise
// from dominating: the slope's error falls as 1 / (spread of C * sqrt(samples)). The fit is
// reported once the commanded turn spans `min_commanded_turn_rad`.
//
// The tracker's heading errors are correlated from frame to frame (a bias that drifts over
// millimetres, not white noise), so the residuals of the line understate how wrong the slope
// can be: over a short spread of C one such bias at either end moves it by
// sqrt(2) heading_error / spread. The estimate reported is therefore the fit shrunk towards the
// identification (r = 1), weighted by their variances -- the posterior mean of r with the
// identified kappa_max as a prior of standard deviation `identified_ratio_sd`:
//   w = sd_prior^2 / (sd_prior^2 + sd_fit^2),  r = 1 + w (r_fit - 1).
// Early in the turn the identification wins; once the turn spans a few tenths of a radian
// the measurement does. Why these values: docs/planner.md.
namespace needlesteer {

struct CurvatureRatioSettings {
    double min_commanded_turn_rad = 0.03;  // spread of C the fit needs (about 1.7 degrees)
    int min_samples = 20;
    double min_ratio = 0.5;  // a fit outside [min, max] is the tracker's, not the tissue's
    double max_ratio = 1.5;
    // The tracker's heading error, correlated over millimetres (measured on the simulated
    // rig, docs/planner.md), and how far the tissue along the path may curve from the
    // identified kappa_max.
    double heading_error_rad = 0.01;
    double identified_ratio_sd = 0.15;
    // The ratio in force is replaced only when the fit has moved by more than this: each
    // replacement replans, and a fit wandering by a percent is noise, not news.
    double min_change = 0.02;
};

class CurvatureRatioEstimator {
  public:
    explicit CurvatureRatioEstimator(CurvatureRatioSettings settings = {}) : settings_(settings) {}

    // Every control cycle: the depth gained and the mean curvature commanded over it, (2).
    void addCommanded(double depth_increment_mm, double curvature_per_mm) {
        commanded_turn_rad_ += depth_increment_mm * curvature_per_mm;
    }

    // Every tracked tip: its heading (any branch; unwrapped against the first one).
    void addObservation(double heading_rad);

    // r, once the fit is reliable (see above); nullopt before.
    std::optional<double> ratio() const;
    int samples() const { return n_; }

    // addObservation(), then: the new ratio in force when the fit has moved by more than
    // min_change from it (the plans should change to it), else nullopt.
    std::optional<double> observe(double heading_rad);
    // The ratio the plans use: 1 (the identified kappa_max) until observe() replaces it.
    double ratioInForce() const { return ratio_in_force_; }

  private:
    CurvatureRatioSettings settings_;
    double commanded_turn_rad_ = 0.0;
    double first_heading_rad_ = 0.0;
    double min_c_ = 0.0;
    double max_c_ = 0.0;
    int n_ = 0;
    double sum_c_ = 0.0;
    double sum_t_ = 0.0;
    double sum_cc_ = 0.0;
    double sum_ct_ = 0.0;
    double ratio_in_force_ = 1.0;
};

}  // namespace needlesteer
