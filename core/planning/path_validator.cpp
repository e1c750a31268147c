#include "core/planning/path_validator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace needlesteer {
namespace {

// Tip pose at arc length s: the circle about its centre, or for small turns the Taylor
// series of the unicycle model, which stays accurate where 1/kappa would not.
struct Pose {
    double x;
    double y;
    double phi;
};

Pose poseAlong(const Arc& arc, double s) {
    const double k = arc.kappa;
    const double phi0 = arc.start.angle_rad;
    const double hx = std::cos(phi0);
    const double hy = std::sin(phi0);
    const double turn = k * s;
    double along = 0.0;
    double aside = 0.0;
    if (std::abs(turn) < 1e-3) {
        const double t2 = turn * turn;
        along = s * (1.0 - t2 / 6.0 + t2 * t2 / 120.0);
        aside = s * turn * (0.5 - t2 / 24.0 + t2 * t2 / 720.0);
    } else {
        along = std::sin(turn) / k;
        aside = (1.0 - std::cos(turn)) / k;
    }
    // Left normal of the heading (towards the centre of a positive-kappa turn).
    return {arc.start.position.x() + along * hx - aside * hy,
            arc.start.position.y() + along * hy + aside * hx, phi0 + turn};
}

double segmentDistance(double px, double py, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double ex = b.x() - a.x();
    const double ey = b.y() - a.y();
    const double len2 = ex * ex + ey * ey;
    double t = len2 > 0.0 ? ((px - a.x()) * ex + (py - a.y()) * ey) / len2 : 0.0;
    t = std::min(1.0, std::max(0.0, t));
    return std::hypot(px - (a.x() + t * ex), py - (a.y() + t * ey));
}

// Winding number of the polygon around (px, py); non-zero inside.
int windingNumber(const Polygon& polygon, double px, double py) {
    int wn = 0;
    const auto& v = polygon.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const auto& a = v[i];
        const auto& b = v[(i + 1) % v.size()];
        const double side = (b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y());
        if (a.y() <= py) {
            if (b.y() > py && side > 0.0) {
                ++wn;
            }
        } else if (b.y() <= py && side < 0.0) {
            --wn;
        }
    }
    return wn;
}

double boundaryDistance(const Polygon& polygon, double px, double py) {
    double best = std::numeric_limits<double>::infinity();
    const auto& v = polygon.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
        best = std::min(best, segmentDistance(px, py, v[i], v[(i + 1) % v.size()]));
    }
    return best;
}

// Smallest clearance at a point, naming what it is closest to.
double pointClearance(const PlanningProblem& problem, double px, double py, std::string* what) {
    const double border = boundaryDistance(problem.workspace.polygon, px, py);
    double best = windingNumber(problem.workspace.polygon, px, py) != 0 ? border : -border;
    *what = "the workspace border";
    for (const Obstacle& o : problem.obstacles) {
        double c = 0.0;
        if (const auto* circle = std::get_if<Circle>(&o.shape)) {
            c = std::hypot(px - circle->center.x(), py - circle->center.y()) - circle->radius;
        } else {
            const auto& polygon = std::get<Polygon>(o.shape);
            const double d = boundaryDistance(polygon, px, py);
            c = windingNumber(polygon, px, py) != 0 ? -d : d;
        }
        if (c < best) {
            best = c;
            *what = "obstacle \"" + o.id + "\"";
        }
    }
    return best;
}

std::string number(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

double angleGap(double a, double b) {
    return std::abs(std::remainder(a - b, 2.0 * 3.14159265358979323846));
}

}  // namespace

PathValidation validatePath(const PlanningProblem& problem, const Plan& plan, double margin_mm,
                            const PathValidatorSettings& settings) {
    PathValidation v;
    v.min_clearance_mm = std::numeric_limits<double>::infinity();
    auto problem_at = [&](std::size_t i, const std::string& text) {
        v.problems.push_back("arc " + std::to_string(i) + ": " + text);
    };
    if (plan.arcs.empty()) {
        v.problems.push_back("the plan has no arcs");
        return v;
    }
    if ((plan.start.position - problem.start.position).norm() > settings.position_tolerance_mm ||
        angleGap(plan.start.angle_rad, problem.start.angle_rad) > settings.angle_tolerance_rad) {
        v.problems.push_back("the plan does not start at the problem's start configuration");
    }
    Pose expected{plan.start.position.x(), plan.start.position.y(), plan.start.angle_rad};
    // The worst margin violation, reported once at the end.
    double worst = std::numeric_limits<double>::infinity();
    std::string worst_text;
    for (std::size_t i = 0; i < plan.arcs.size(); ++i) {
        const Arc& arc = plan.arcs[i];
        if (!std::isfinite(arc.kappa) || !std::isfinite(arc.length) || !(arc.length > 0.0)) {
            problem_at(i, "curvature and length must be finite with length > 0, got kappa " +
                              number(arc.kappa) + ", length " + number(arc.length));
            continue;
        }
        const double gap =
            std::hypot(arc.start.position.x() - expected.x, arc.start.position.y() - expected.y);
        if (gap > settings.position_tolerance_mm ||
            angleGap(arc.start.angle_rad, expected.phi) > settings.angle_tolerance_rad) {
            problem_at(i, "does not start where the previous arc ends (position gap " +
                              number(gap) + " mm)");
        }
        if (std::abs(arc.kappa) > problem.kappa_max_per_mm * (1.0 + 1e-9)) {
            problem_at(i, "|kappa| = " + number(std::abs(arc.kappa)) + " exceeds kappa_max " +
                              number(problem.kappa_max_per_mm));
        }
        const int steps =
            std::max(1, static_cast<int>(std::ceil(arc.length / settings.sample_step_mm)));
        for (int k = 0; k <= steps; ++k) {
            const Pose p = poseAlong(arc, arc.length * k / steps);
            std::string what;
            const double c = pointClearance(problem, p.x, p.y, &what);
            ++v.samples;
            if (c < v.min_clearance_mm) {
                v.min_clearance_mm = c;
            }
            if (c < margin_mm - settings.clearance_tolerance_mm && c < worst) {
                worst = c;
                worst_text = "arc " + std::to_string(i) + ": comes within " + number(c) +
                             " mm of " + what + " at s = " + number(arc.length * k / steps) +
                             " mm (margin " + number(margin_mm) + " mm)";
            }
        }
        expected = poseAlong(arc, arc.length);
        v.length_mm += arc.length;
    }
    if (!worst_text.empty()) {
        v.problems.push_back(worst_text);
    }
    if (v.length_mm > problem.depthBudgetMm() + settings.position_tolerance_mm) {
        v.problems.push_back("the path is " + number(v.length_mm) + " mm long but only " +
                             number(problem.depthBudgetMm()) + " mm of insertion are left");
    }
    v.end_distance_to_target_mm = std::hypot(expected.x - problem.target.position.x(),
                                             expected.y - problem.target.position.y());
    if (v.end_distance_to_target_mm > problem.target.radius_mm + 1e-9) {
        v.problems.push_back("the path ends " + number(v.end_distance_to_target_mm) +
                             " mm from the target, outside its radius " +
                             number(problem.target.radius_mm) + " mm");
    }
    v.valid = v.problems.empty();
    return v;
}

}  // namespace needlesteer
