#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/input_error.h"
#include "core/vision/curvature_identification.h"

// The bevel alignment of the calibration (section VI): "several insertions with 0% duty-cycle
// ... adjusting the needle orientation up to a few degrees until it can be completely inserted
// without going out of the plane more than a few millimeters". Here the adjustment is found
// from a handful of pure insertions rather than by trial: the bevel sits in the holder rolled
// by an unknown phi off the calibrated bevel side, so with the holder turned by a roll offset
// theta the needle bends in a plane tilted by theta + phi from the phantom plane, and the
// camera, which sees the in-plane projection, measures the curvature
//   kappa_seen(theta) = kappa cos(theta + phi) = A cos theta + B sin theta,
//   A = kappa cos phi, B = -kappa sin phi
// (the bevel-tip model of section II with the bending plane rolled about the heading). A and B
// come from a linear least-squares fit over the insertions, then phi = atan2(-B, A) and
// kappa = hypot(A, B); turning the holder by -phi puts the bevel back in the plane.
//
// The model is the first order of the projected arc: the projection of an arc of curvature
// kappa tilted by m has curvature kappa cos m / (1 - sin^2 m sin^2(kappa s))^(3/2) at arc
// length s, an even function of m as the cosine is, so its peak -- which is what phi is -- stays
// where the cosine's is; only kappa is slightly overestimated at large offsets.
namespace needlesteer::vision {

// One pure insertion: the holder's roll offset and the in-plane curvature the camera measured
// (its magnitude is used: a bevel turned to the other side sees -kappa_seen).
struct RolledInsertion {
    double roll_offset_deg = 0.0;
    double kappa_per_mm = 0.0;
};

struct BevelAlignmentOptions {
    int min_insertions = 3;               // A and B and one degree of freedom for the residual
    double min_span_deg = 10.0;           // the offsets must span at least this
    double max_misalignment_deg = 45.0;   // beyond: the needle is mounted wrong, not misaligned
    double max_relative_residual = 0.05;  // RMS residual over the fitted kappa
};

struct BevelAlignment {
    bool valid = false;
    std::string reason;                   // why the fit is refused (when not valid)
    double misalignment_deg = 0.0;        // phi
    double misalignment_sigma_deg = 0.0;  // its standard error from the fit's covariance
    double kappa_per_mm = 0.0;            // the natural curvature, in the bevel's own plane
    double a_per_mm = 0.0;                // kappa cos phi
    double b_per_mm = 0.0;                // -kappa sin phi
    double rms_residual_per_mm = 0.0;
    std::vector<double> residuals_per_mm;  // measured minus fitted, one per insertion
    double correction_deg = 0.0;           // -phi: the roll to store (needle.bevel_roll_deg)

    // The fitted curvature at a roll offset (for plots and tests).
    double seenKappaAt(double roll_offset_deg) const;
};

// Input no fit can be made from: fewer insertions than min_insertions, offsets spanning less
// than min_span_deg, a number that is not finite, or a curvature of zero everywhere.
class InvalidBevelData : public InputError {
  public:
    using InputError::InputError;
};

// Throws InvalidBevelData for unusable input; a fit whose |phi| is beyond the limit or whose
// residual is too large comes back with valid = false and the reason (its numbers filled in).
BevelAlignment alignBevel(const std::vector<RolledInsertion>& insertions,
                          const BevelAlignmentOptions& options = {});

// The whole step from the tracked tip trajectories of the insertions, one per roll offset: a
// circle fit per trajectory (fitInsertionArc), then alignBevel. A poor arc fit refuses the
// alignment (valid = false, the reason naming the insertion): its curvature cannot be trusted
// to a fraction of a percent. Throws InvalidTrajectory (naming the insertion, from 0) for a
// trajectory no arc can be fitted to and InvalidBevelData as alignBevel does.
struct BevelAlignmentRuns {
    std::vector<InsertionArcFit> arcs;      // the circle fit of each trajectory (kappa seen)
    std::vector<RolledInsertion> in_plane;  // kappa seen over the projection's shape factor:
                                            // what the cosine is fitted to
    BevelAlignment alignment;
};
BevelAlignmentRuns alignBevelFromTrajectories(
    const std::vector<double>& roll_offsets_deg,
    const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
    const BevelAlignmentOptions& options = {}, const CurvatureFitOptions& arc_options = {});

}  // namespace needlesteer::vision
