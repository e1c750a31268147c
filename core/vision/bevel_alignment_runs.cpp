#include <cmath>
#include <sstream>

#include "core/common/angles.h"
#include "core/vision/bevel_alignment.h"

namespace needlesteer::vision {
namespace {

// Corrections of the projection's shape: three are plenty (each shrinks the error by the
// correction's own relative size, a few percent).
constexpr int kShapeIterations = 3;

std::string number(double x) {
    std::ostringstream s;
    s.precision(4);
    s << x;
    return s.str();
}

double polylineLength(const std::vector<Eigen::Vector2d>& points) {
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        length += (points[i] - points[i - 1]).norm();
    }
    return length;
}

// What the circle fit says of the projection of an arc of curvature `kappa` tilted by `m` out
// of the plane, over `length` mm of projected path in `points` samples, over kappa cos m:
// the shape factor of BevelAlignmentRuns' correction.
double projectionFactor(double kappa, double m, double length, int points,
                        const CurvatureFitOptions& options) {
    const double c = std::cos(m);
    if (!(kappa > 0.0) || !(std::abs(c) > 1e-3) || points < options.min_points || !(length > 0.0)) {
        return 1.0;
    }
    // The arc length whose projection is as long as the tracked path (a few fixed-point steps:
    // the projection is shorter than the arc by a fraction of a percent).
    std::vector<Eigen::Vector2d> arc;
    const auto sample = [&](double arc_length) {
        arc.clear();
        for (int i = 0; i < points; ++i) {
            const double s = arc_length * i / (points - 1);
            arc.emplace_back(std::sin(kappa * s) / kappa, c * (1.0 - std::cos(kappa * s)) / kappa);
        }
    };
    double arc_length = length;
    for (int k = 0; k < 4; ++k) {
        sample(arc_length);
        const double projected = polylineLength(arc);
        if (!(projected > 0.0)) {
            break;
        }
        arc_length *= length / projected;
    }
    sample(arc_length);
    const double seen = std::abs(fitInsertionArc(arc, options).kappa_per_mm);
    return seen > 0.0 ? seen / (kappa * std::abs(c)) : 1.0;
}

}  // namespace

BevelAlignmentRuns alignBevelFromTrajectories(
    const std::vector<double>& roll_offsets_deg,
    const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
    const BevelAlignmentOptions& options, const CurvatureFitOptions& arc_options) {
    if (roll_offsets_deg.size() != trajectories.size()) {
        throw InvalidBevelData("bevel alignment: " + std::to_string(roll_offsets_deg.size()) +
                               " roll offset(s) for " + std::to_string(trajectories.size()) +
                               " trajectories, expected one offset per insertion");
    }
    BevelAlignmentRuns runs;
    std::vector<RolledInsertion> measured;
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        try {
            runs.arcs.push_back(fitInsertionArc(trajectories[i], arc_options));
        } catch (const InvalidTrajectory& e) {
            throw InvalidTrajectory(static_cast<int>(i),
                                    "insertion " + std::to_string(i + 1) + ": " + e.what());
        }
        measured.push_back({roll_offsets_deg[i], runs.arcs.back().kappa_per_mm});
    }
    runs.alignment = alignBevel(measured, options);
    runs.in_plane = measured;
    // The projected arc is an ellipse (semi-axes 1/kappa along the heading, cos m / kappa
    // across), whose circle fit over the insertion bends slightly more than kappa cos m, by an
    // amount even in m: the peak of kappa cos(theta + phi) stays, but offsets on one side of it
    // more than the other would pull phi towards 0. Each measured curvature is divided by the
    // factor the same fit gives on the exact projection at the fitted kappa and phi, and the
    // cosine fitted again.
    for (int iteration = 0; iteration < kShapeIterations; ++iteration) {
        const BevelAlignment& fit = runs.alignment;
        if (!(fit.kappa_per_mm > 0.0) || std::abs(fit.misalignment_deg) > 90.0) {
            break;
        }
        std::vector<RolledInsertion> corrected = measured;
        for (std::size_t i = 0; i < corrected.size(); ++i) {
            const double m = degToRad(roll_offsets_deg[i] + fit.misalignment_deg);
            corrected[i].kappa_per_mm /=
                projectionFactor(fit.kappa_per_mm, m, polylineLength(trajectories[i]),
                                 static_cast<int>(trajectories[i].size()), arc_options);
        }
        runs.alignment = alignBevel(corrected, options);
        runs.in_plane = corrected;
    }
    for (std::size_t i = 0; i < runs.arcs.size() && runs.alignment.valid; ++i) {
        if (runs.arcs[i].poor) {
            runs.alignment.valid = false;
            runs.alignment.reason = "insertion " + std::to_string(i + 1) + " (roll offset " +
                                    number(roll_offsets_deg[i]) +
                                    " deg): its arc fit is poor: " + runs.arcs[i].flag;
        }
    }
    return runs;
}

}  // namespace needlesteer::vision
