#include "hw/simulated/needle_tissue_model.h"

#include <algorithm>
#include <cmath>

#include "core/common/angles.h"

namespace needlesteer {
namespace {

// Largest spinning fraction used in (1 - f)^(e - 1), which diverges at f = 1 for e < 1 (where
// the needle spins all the time and the curvature averages out anyway).
constexpr double kMaxSpinFraction = 0.999;
// Insertion is integrated in steps no longer than this (mm).
constexpr double kMaxStepMm = 0.05;

}  // namespace

NeedleTissueModel::NeedleTissueModel(const Scenario& scenario, const PlaneFrame& plane,
                                     const TissueOptions& options)
    : plane_(plane), options_(options) {
    const SimulationTruth truth = scenario.simulation.value_or(SimulationTruth{});
    kappa_true_ =
        scenario.simulation ? truth.kappa_max_true_per_mm : scenario.needle.kappa_max_per_mm;
    exponent_ = truth.dc_curvature_exponent;
    noise_ = truth.curvature_noise;
    rng_.seed(truth.seed);
    true_entry_.position = scenario.entry.position + truth.initial_position_error_mm;
    true_entry_.angle_rad = scenario.entry.angle_rad + degToRad(truth.initial_angle_error_deg);
    const std::size_t capacity = static_cast<std::size_t>(std::max(2, options_.polyline_capacity));
    polyline_.reserve(capacity);
    polyline_depth_.reserve(capacity);
    reset(Eigen::Isometry3d::Identity());
}

void NeedleTissueModel::reset(const Eigen::Isometry3d& holder_home) {
    home_position_ = holder_home.translation();
    home_axis_ = holder_home.linear().col(2);
    last_rotation_ = Eigen::Quaterniond(holder_home.linear()).normalized();

    // Tip frame in the plane's 3D frame: x the heading, y the bevel side (+1: the in-plane
    // normal towards positive curvature), z out of the plane.
    const double phi = true_entry_.angle_rad;
    Eigen::Matrix3d r;
    r.col(0) = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
    r.col(1) = Eigen::Vector3d(-std::sin(phi), std::cos(phi), 0.0);
    r.col(2) = Eigen::Vector3d::UnitZ();
    needle_ =
        BevelTipNeedle(Eigen::Vector3d(true_entry_.position.x(), true_entry_.position.y(), 0.0),
                       Eigen::Quaterniond(r));
    needle_.spin(options_.bevel_roll_error_rad);
    deepest_mm_ = 0.0;
    pending_spin_rad_ = 0.0;
    noise_mm_ = -1;
    noise_factor_ = 1.0;
    bin_length_.fill(0.0);
    bin_spinning_.fill(0.0);
    bin_ = 0;
    polyline_.clear();
    polyline_depth_.clear();
    polyline_.push_back(true_entry_.position);
    polyline_depth_.push_back(0.0);
    truth_ = NeedleTruth{};
    truth_.tip = true_entry_;
    truth_.curvature_per_mm = kappa_true_;
}

double NeedleTissueModel::spinFraction() const {
    double length = 0.0, spinning = 0.0;
    for (int i = 0; i < kWindowBins; ++i) {
        length += bin_length_[static_cast<std::size_t>(i)];
        spinning += bin_spinning_[static_cast<std::size_t>(i)];
    }
    return length > 0.0 ? spinning / length : 0.0;
}

void NeedleTissueModel::insert(double ds, double spin_rad, bool spinning) {
    // The spinning fraction over the last window of insertion.
    const double bin_capacity = std::max(options_.dc_window_mm, 1e-3) / kWindowBins;
    double left = ds;
    while (left > 0.0) {
        const std::size_t b = static_cast<std::size_t>(bin_);
        const double room = bin_capacity - bin_length_[b];
        const double piece = std::min(left, room);
        bin_length_[b] += piece;
        bin_spinning_[b] += spinning ? piece : 0.0;
        left -= piece;
        if (bin_length_[b] >= bin_capacity - 1e-15) {
            bin_ = (bin_ + 1) % kWindowBins;
            bin_length_[static_cast<std::size_t>(bin_)] = 0.0;
            bin_spinning_[static_cast<std::size_t>(bin_)] = 0.0;
        }
    }
    const double f = spinFraction();
    const double law =
        exponent_ == 1.0 ? 1.0 : std::pow(1.0 - std::min(f, kMaxSpinFraction), exponent_ - 1.0);

    // Spin and insertion together, in short steps (the two inputs of the unicycle).
    const int steps = std::max(1, static_cast<int>(std::ceil(ds / kMaxStepMm)));
    for (int i = 0; i < steps; ++i) {
        const double depth = deepest_mm_ + ds * (i + 0.5) / steps;
        const int mm = static_cast<int>(std::floor(depth));
        while (noise_mm_ < mm) {
            noise_factor_ = 1.0 + noise_ * normal_(rng_);  // one draw per millimetre
            ++noise_mm_;
        }
        const double kappa = kappa_true_ * noise_factor_ * law;
        needle_.spin(spin_rad / steps);
        needle_.insert(ds / steps, kappa);
        truth_.curvature_per_mm = kappa;
    }
    truth_.spin_fraction = f;
}

void NeedleTissueModel::recordPolyline() {
    const Eigen::Vector2d tip = truth_.tip.position;
    if (polyline_.size() == 1) {  // the entry point stays; a last point follows the tip
        polyline_.push_back(tip);
        polyline_depth_.push_back(deepest_mm_);
        return;
    }
    if ((polyline_[polyline_.size() - 2] - tip).norm() < options_.polyline_spacing_mm) {
        polyline_.back() = tip;  // move the last point with the tip
        polyline_depth_.back() = deepest_mm_;
        return;
    }
    // The last point is now a spacing away from its predecessor: it stays, and a new last
    // point follows the tip from here (unless the polyline is full: then the last point keeps
    // following the tip).
    polyline_.back() = tip;
    polyline_depth_.back() = deepest_mm_;
    if (polyline_.size() < polyline_.capacity()) {
        polyline_.push_back(tip);
        polyline_depth_.push_back(deepest_mm_);
    }
}

void NeedleTissueModel::retraceTo(double depth_mm) {
    // The tip back along its own channel, interpolated on the polyline.
    std::size_t i = polyline_depth_.size() - 1;
    while (i > 0 && polyline_depth_[i - 1] > depth_mm) {
        --i;
    }
    if (i == 0) {
        truth_.tip = true_entry_;
        return;
    }
    const double d0 = polyline_depth_[i - 1], d1 = polyline_depth_[i];
    const double w = d1 > d0 ? (depth_mm - d0) / (d1 - d0) : 1.0;
    const Eigen::Vector2d a = polyline_[i - 1], b = polyline_[i];
    truth_.tip.position = a + std::clamp(w, 0.0, 1.0) * (b - a);
    truth_.tip.angle_rad = std::atan2((b - a).y(), (b - a).x());
}

void NeedleTissueModel::update(const Eigen::Isometry3d& holder, double dt) {
    const Eigen::Quaterniond rotation = Eigen::Quaterniond(holder.linear()).normalized();
    // The roll about the holder's own z axis since the last update (the twist of the relative
    // rotation).
    const Eigen::Quaterniond relative = last_rotation_.conjugate() * rotation;
    const double roll = wrapAngle(2.0 * std::atan2(relative.z(), relative.w()));
    last_rotation_ = rotation;
    const bool spinning = dt > 0.0 && std::abs(roll) > options_.spin_detection_rad_s * dt;

    const double depth = 1e3 * home_axis_.dot(holder.translation() - home_position_);
    truth_.depth_mm = depth;
    pending_spin_rad_ += roll;
    if (depth > deepest_mm_) {
        insert(depth - deepest_mm_, pending_spin_rad_, spinning);
        pending_spin_rad_ = 0.0;
        deepest_mm_ = depth;
        truth_.inserted = true;
        const Eigen::Vector3d p = needle_.position();
        const Eigen::Vector3d h = needle_.heading();
        truth_.tip.position = p.head<2>();
        truth_.tip.angle_rad = std::atan2(h.y(), h.x());
        truth_.out_of_plane_mm = p.z();
        recordPolyline();
    } else if (depth < deepest_mm_) {
        retraceTo(std::max(depth, 0.0));
    }
    if (depth <= 0.0) {
        // Not in the tissue: the roll turns the bevel freely (it lies against nothing).
        needle_.spin(pending_spin_rad_);
        pending_spin_rad_ = 0.0;
    }
}

}  // namespace needlesteer
