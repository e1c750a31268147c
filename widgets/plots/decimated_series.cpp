#include "widgets/plots/decimated_series.h"

#include <algorithm>
#include <cmath>

namespace needlesteer::widgets {

DecimatedSeries::DecimatedSeries(double bucket_s, int max_points)
    : bucket_s_(bucket_s > 0.0 ? bucket_s : 0.02),
      initial_bucket_s_(bucket_s_),
      max_points_(std::max(max_points, 16)) {}

void DecimatedSeries::clear() {
    bucket_s_ = initial_bucket_s_;
    buckets_.clear();
    points_.clear();
    ++revision_;
    open_ = false;
    last_t_ = 0.0;
    has_range_ = false;
}

void DecimatedSeries::add(double t_s, double value) {
    if (!std::isfinite(t_s) || !std::isfinite(value) || (open_ && t_s < last_t_)) {
        return;
    }
    last_t_ = t_s;
    if (!has_range_) {
        low_ = high_ = value;
        has_range_ = true;
    } else {
        low_ = std::min(low_, value);
        high_ = std::max(high_, value);
    }
    if (open_ && t_s >= open_start_ + bucket_s_) {
        closeBucket();
    }
    if (!open_) {
        open_ = true;
        open_start_ = std::floor(t_s / bucket_s_) * bucket_s_;
        current_ = Bucket{t_s, value, t_s, value};
        return;
    }
    if (value < current_.v_min) {
        current_.v_min = value;
        current_.t_min = t_s;
    }
    if (value > current_.v_max) {
        current_.v_max = value;
        current_.t_max = t_s;
    }
}

void DecimatedSeries::appendPoints(const Bucket& b) {
    if (b.t_min == b.t_max) {
        points_.emplace_back(b.t_min, b.v_min);
        if (b.v_max != b.v_min) {
            points_.emplace_back(b.t_max, b.v_max);
        }
    } else if (b.t_min < b.t_max) {
        points_.emplace_back(b.t_min, b.v_min);
        points_.emplace_back(b.t_max, b.v_max);
    } else {
        points_.emplace_back(b.t_max, b.v_max);
        points_.emplace_back(b.t_min, b.v_min);
    }
}

void DecimatedSeries::closeBucket() {
    buckets_.push_back(current_);
    appendPoints(current_);
    open_ = false;
    if (static_cast<int>(points_.size()) > max_points_) {
        coarsen();
    }
}

void DecimatedSeries::coarsen() {
    bucket_s_ *= 2.0;
    std::vector<Bucket> merged;
    merged.reserve(buckets_.size() / 2 + 1);
    for (std::size_t i = 0; i < buckets_.size(); i += 2) {
        Bucket b = buckets_[i];
        if (i + 1 < buckets_.size()) {
            const Bucket& n = buckets_[i + 1];
            if (n.v_min < b.v_min) {
                b.v_min = n.v_min;
                b.t_min = n.t_min;
            }
            if (n.v_max > b.v_max) {
                b.v_max = n.v_max;
                b.t_max = n.t_max;
            }
        }
        merged.push_back(b);
    }
    buckets_ = std::move(merged);
    points_.clear();
    for (const Bucket& b : buckets_) {
        appendPoints(b);
    }
    ++revision_;
}

bool DecimatedSeries::valueRange(double& low, double& high) const {
    if (!has_range_) {
        return false;
    }
    low = low_;
    high = high_;
    return true;
}

}  // namespace needlesteer::widgets
