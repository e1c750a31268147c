#include "core/vision/curvature_identification.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

namespace needlesteer::vision {
namespace {

// Geometric distance of each point to a circle written so that it stays well conditioned
// down to a straight line (kappa -> 0), which the paper's low-steerability needle (radius
// about 250 mm over a 120 mm insertion) comes close to. Parameters (t, theta, kappa): the
// circle passes through p0 = reference + t n, n = (cos theta, sin theta), with its centre
// at p0 + n / kappa. For D = p - p0 and u = kappa^2 |D|^2 - 2 kappa D.n the distance is
// (|p - c| - 1/kappa) = (kappa |D|^2 - 2 D.n) / (1 + sqrt(1 + u)).
struct ArcDistance {
    using Scalar = double;
    using InputType = Eigen::VectorXd;
    using ValueType = Eigen::VectorXd;
    using JacobianType = Eigen::MatrixXd;
    enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };

    const std::vector<Eigen::Vector2d>* points;
    Eigen::Vector2d reference;

    int inputs() const { return 3; }
    int values() const { return static_cast<int>(points->size()); }

    int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& f) const {
        const Eigen::Vector2d n(std::cos(x(1)), std::sin(x(1)));
        const Eigen::Vector2d p0 = reference + x(0) * n;
        const double kappa = x(2);
        for (std::size_t i = 0; i < points->size(); ++i) {
            const Eigen::Vector2d d = (*points)[i] - p0;
            const double a = kappa * d.squaredNorm() - 2.0 * d.dot(n);
            const double u = kappa * a;
            f(static_cast<Eigen::Index>(i)) = a / (1.0 + std::sqrt(std::max(0.0, 1.0 + u)));
        }
        return 0;
    }
};

std::string formatted(const char* format, double a, double b) {
    char text[160];
    std::snprintf(text, sizeof text, format, a, b);
    return text;
}

}  // namespace

InsertionArcFit fitInsertionArc(const std::vector<Eigen::Vector2d>& points,
                                const CurvatureFitOptions& options) {
    if (static_cast<int>(points.size()) < std::max(options.min_points, 3)) {
        throw InvalidTrajectory(
            -1, "too few points: " + std::to_string(points.size()) + " tip positions, at least " +
                    std::to_string(std::max(options.min_points, 3)) + " are needed for an arc fit");
    }
    for (const Eigen::Vector2d& p : points) {
        if (!p.allFinite()) {
            throw InvalidTrajectory(-1, "a tip position is not a finite number");
        }
    }
    InsertionArcFit fit;
    fit.points = static_cast<int>(points.size());

    // Start from the principal line through the points (kappa = 0) and the signed
    // curvature of the circle through first, middle and last points.
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : points) {
        mean += p;
    }
    mean /= static_cast<double>(points.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& p : points) {
        scatter += (p - mean) * (p - mean).transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(scatter);
    Eigen::Vector2d tangent = eigen.eigenvectors().col(1);
    if (tangent.dot(points.back() - points.front()) < 0.0) {
        tangent = -tangent;
    }
    const Eigen::Vector2d left(-tangent.y(), tangent.x());
    if (eigen.eigenvalues()(1) <= 1e-12) {
        throw InvalidTrajectory(-1, "the tip positions are all the same point");
    }
    const Eigen::Vector2d a = points.front();
    const Eigen::Vector2d b = points[points.size() / 2];
    const Eigen::Vector2d c = points.back();
    const double cross = (b - a).x() * (c - b).y() - (b - a).y() * (c - b).x();
    const double menger = 2.0 * cross / ((b - a).norm() * (c - b).norm() * (c - a).norm() + 1e-300);

    Eigen::VectorXd x(3);
    x << 0.0, std::atan2(left.y(), left.x()), menger;
    ArcDistance functor{&points, mean};
    Eigen::NumericalDiff<ArcDistance> numerical(functor);
    Eigen::LevenbergMarquardt<Eigen::NumericalDiff<ArcDistance>> lm(numerical);
    lm.parameters.maxfev = 2000;
    const auto status = lm.minimize(x);

    Eigen::VectorXd residual(functor.values());
    functor(x, residual);
    fit.rms_residual_mm = std::sqrt(residual.squaredNorm() / fit.points);
    fit.max_residual_mm = residual.cwiseAbs().maxCoeff();

    // Covariance of the parameters: sigma^2 (J^T J)^-1 with sigma^2 from the residuals.
    Eigen::MatrixXd jacobian(functor.values(), 3);
    numerical.df(x, jacobian);
    const double dof = std::max(1, fit.points - 3);
    const Eigen::Matrix3d normal = jacobian.transpose() * jacobian;
    const double sigma2 = residual.squaredNorm() / dof;
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
    fit.kappa_sigma_per_mm = lu.isInvertible()
                                 ? std::sqrt(std::max(0.0, sigma2 * lu.inverse()(2, 2)))
                                 : std::numeric_limits<double>::infinity();

    // The fit's kappa is positive when the centre is on the side of n; in the scenario's
    // convention it is positive when the centre is to the left of the direction of travel.
    const Eigen::Vector2d n(std::cos(x(1)), std::sin(x(1)));
    fit.kappa_per_mm = n.dot(left) >= 0.0 ? x(2) : -x(2);

    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters ||
        !std::isfinite(fit.kappa_per_mm)) {
        fit.poor = true;
        fit.flag = "the arc fit did not converge";
    } else if (fit.rms_residual_mm > options.max_rms_mm) {
        fit.poor = true;
        fit.flag = formatted("rms residual %.3f mm above %.3f mm: not a single arc",
                             fit.rms_residual_mm, options.max_rms_mm);
    } else if (fit.kappa_sigma_per_mm > options.max_relative_sigma * std::abs(fit.kappa_per_mm)) {
        fit.poor = true;
        fit.flag = formatted("curvature too uncertain (+-%.2g 1/mm for %.2g 1/mm): insert deeper",
                             fit.kappa_sigma_per_mm, std::abs(fit.kappa_per_mm));
    }
    return fit;
}

CurvatureIdentification identifyCurvature(
    const std::vector<std::vector<Eigen::Vector2d>>& trajectories,
    const CurvatureFitOptions& options) {
    CurvatureIdentification out;
    if (trajectories.empty()) {
        out.reason = "no insertion to identify the curvature from";
        return out;
    }
    for (std::size_t i = 0; i < trajectories.size(); ++i) {
        try {
            out.insertions.push_back(fitInsertionArc(trajectories[i], options));
        } catch (const InvalidTrajectory& e) {
            throw InvalidTrajectory(static_cast<int>(i),
                                    "insertion " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    // Insertions that disagree with the others (a bad insertion, a lost track) are flagged
    // against the median, which one outlier cannot drag.
    if (out.insertions.size() >= 3) {
        std::vector<double> magnitudes;
        for (const InsertionArcFit& f : out.insertions) {
            magnitudes.push_back(std::abs(f.kappa_per_mm));
        }
        std::nth_element(magnitudes.begin(), magnitudes.begin() + magnitudes.size() / 2,
                         magnitudes.end());
        const double median = magnitudes[magnitudes.size() / 2];
        for (InsertionArcFit& f : out.insertions) {
            if (!f.poor &&
                std::abs(std::abs(f.kappa_per_mm) - median) > options.outlier_fraction * median) {
                f.poor = true;
                f.flag = formatted(
                    "curvature %.4g 1/mm differs from the median %.4g 1/mm of the "
                    "insertions",
                    std::abs(f.kappa_per_mm), median);
            }
        }
    }
    double sum = 0.0;
    for (const InsertionArcFit& f : out.insertions) {
        if (!f.poor) {
            sum += std::abs(f.kappa_per_mm);
            ++out.used;
        }
    }
    if (out.used == 0) {
        out.reason = "no insertion gave a good arc fit";
        return out;
    }
    out.kappa_max_per_mm = sum / out.used;
    double squares = 0.0;
    for (const InsertionArcFit& f : out.insertions) {
        if (!f.poor) {
            squares += std::pow(std::abs(f.kappa_per_mm) - out.kappa_max_per_mm, 2);
        }
    }
    out.std_per_mm = out.used > 1 ? std::sqrt(squares / (out.used - 1)) : 0.0;
    out.valid = true;
    return out;
}

}  // namespace needlesteer::vision
