#include "core/vision/bevel_alignment.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Dense>

#include "core/common/angles.h"

namespace needlesteer::vision {
namespace {

std::string number(double x) {
    std::ostringstream s;
    s.precision(4);
    s << x;
    return s.str();
}

}  // namespace

double BevelAlignment::seenKappaAt(double roll_offset_deg) const {
    const double t = degToRad(roll_offset_deg);
    return a_per_mm * std::cos(t) + b_per_mm * std::sin(t);
}

BevelAlignment alignBevel(const std::vector<RolledInsertion>& insertions,
                          const BevelAlignmentOptions& options) {
    const int n = static_cast<int>(insertions.size());
    if (n < options.min_insertions) {
        throw InvalidBevelData("bevel alignment: " + std::to_string(n) +
                               " pure insertion(s), expected at least " +
                               std::to_string(options.min_insertions) +
                               " at different roll offsets (two for the cosine, one more for "
                               "its residual)");
    }
    double lo = insertions.front().roll_offset_deg, hi = lo;
    double largest = 0.0;
    for (int i = 0; i < n; ++i) {
        const RolledInsertion& r = insertions[static_cast<std::size_t>(i)];
        if (!std::isfinite(r.roll_offset_deg) || !std::isfinite(r.kappa_per_mm)) {
            throw InvalidBevelData("bevel alignment: insertion " + std::to_string(i + 1) +
                                   ": expected a finite roll offset and curvature, got " +
                                   number(r.roll_offset_deg) + " deg, " + number(r.kappa_per_mm) +
                                   " 1/mm");
        }
        if (std::abs(r.roll_offset_deg) > 90.0) {
            throw InvalidBevelData("bevel alignment: insertion " + std::to_string(i + 1) +
                                   ": roll offset " + number(r.roll_offset_deg) +
                                   " deg, expected one in [-90, 90] (the cosine's half period)");
        }
        lo = std::min(lo, r.roll_offset_deg);
        hi = std::max(hi, r.roll_offset_deg);
        largest = std::max(largest, std::abs(r.kappa_per_mm));
    }
    if (hi - lo < options.min_span_deg) {
        throw InvalidBevelData("bevel alignment: the roll offsets span " + number(hi - lo) +
                               " deg, expected at least " + number(options.min_span_deg) +
                               " deg (closer offsets cannot tell the cosine's peak)");
    }
    if (!(largest > 0.0)) {
        throw InvalidBevelData(
            "bevel alignment: every measured curvature is zero: the needle did not bend");
    }

    // kappa_seen_i = A cos theta_i + B sin theta_i, linear least squares in (A, B).
    Eigen::MatrixXd x(n, 2);
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) {
        const RolledInsertion& r = insertions[static_cast<std::size_t>(i)];
        x(i, 0) = std::cos(degToRad(r.roll_offset_deg));
        x(i, 1) = std::sin(degToRad(r.roll_offset_deg));
        y(i) = std::abs(r.kappa_per_mm);
    }
    const Eigen::Vector2d ab = x.colPivHouseholderQr().solve(y);
    BevelAlignment fit;
    fit.a_per_mm = ab(0);
    fit.b_per_mm = ab(1);
    fit.kappa_per_mm = std::hypot(ab(0), ab(1));
    fit.misalignment_deg = radToDeg(std::atan2(-ab(1), ab(0)));
    fit.correction_deg = -fit.misalignment_deg;
    const Eigen::VectorXd residuals = y - x * ab;
    fit.residuals_per_mm.assign(residuals.data(), residuals.data() + n);
    fit.rms_residual_per_mm = std::sqrt(residuals.squaredNorm() / n);

    // Standard error of phi: the covariance s^2 (X^T X)^-1 of (A, B), s^2 = RSS / (n - 2),
    // through the gradient of atan2(-B, A), (B, -A) / kappa^2.
    const double kappa2 = fit.kappa_per_mm * fit.kappa_per_mm;
    if (n > 2 && kappa2 > 0.0) {
        const Eigen::Matrix2d cov =
            (residuals.squaredNorm() / (n - 2)) * (x.transpose() * x).inverse();
        const Eigen::Vector2d g(ab(1) / kappa2, -ab(0) / kappa2);
        fit.misalignment_sigma_deg = radToDeg(std::sqrt(std::max(0.0, g.dot(cov * g))));
    }

    if (std::abs(fit.misalignment_deg) > options.max_misalignment_deg) {
        fit.reason = "the bevel is rolled " + number(fit.misalignment_deg) +
                     " deg in the holder, beyond the " + number(options.max_misalignment_deg) +
                     " deg an alignment corrects: the needle is mounted wrong (check its bevel "
                     "side and the holder) -- remount it and calibrate again";
        return fit;
    }
    if (fit.rms_residual_per_mm > options.max_relative_residual * fit.kappa_per_mm) {
        fit.reason = "the curvatures do not follow kappa cos(theta + phi): RMS residual " +
                     number(fit.rms_residual_per_mm) + " 1/mm is " +
                     number(100.0 * fit.rms_residual_per_mm / fit.kappa_per_mm) +
                     " % of kappa, expected at most " +
                     number(100.0 * options.max_relative_residual) +
                     " % (a poor tracking, or the tissue changed between insertions)";
        return fit;
    }
    fit.valid = true;
    return fit;
}

}  // namespace needlesteer::vision
