#include "core/planning/path_simplifier.h"

#include <cmath>

namespace needlesteer {
namespace {

class ChainSearch {
  public:
    ChainSearch(const std::vector<Eigen::Vector2d>& waypoints, const ArcChainLimits& limits,
                const ArcMotionValidator& validator)
        : waypoints_(waypoints), limits_(limits), validator_(validator) {}

    bool search(const Configuration& from, std::size_t next, double used) {
        const std::size_t last = waypoints_.size() - 1;
        for (std::size_t k = last + 1; k-- > next;) {
            double kappa = 0.0;
            double length = 0.0;
            if (!arcThroughShape(from, waypoints_[k], &kappa, &length) ||
                std::abs(kappa) > limits_.kappa_max_per_mm ||
                used + length > limits_.length_budget_mm) {
                continue;
            }
            if (checks_ >= limits_.max_motion_checks) {
                return false;
            }
            ++checks_;
            const Arc arc{from, kappa, length};
            if (!validator_.checkMotion(arc)) {
                continue;
            }
            chain_.push_back(arc);
            if (k == last || search(arc.end(), k + 1, used + length)) {
                return true;
            }
            chain_.pop_back();
        }
        return false;
    }

    std::vector<Arc>& chain() { return chain_; }

  private:
    const std::vector<Eigen::Vector2d>& waypoints_;
    const ArcChainLimits& limits_;
    const ArcMotionValidator& validator_;
    std::vector<Arc> chain_;
    int checks_ = 0;
};

}  // namespace

std::optional<std::vector<Arc>> connectThroughWaypoints(
    const Configuration& start, const std::vector<Eigen::Vector2d>& waypoints,
    const ArcChainLimits& limits, const ArcMotionValidator& validator) {
    if (waypoints.empty()) {
        return std::nullopt;
    }
    ChainSearch search(waypoints, limits, validator);
    if (!search.search(start, 0, 0.0)) {
        return std::nullopt;
    }
    return std::move(search.chain());
}

std::vector<Arc> simplifyPath(const std::vector<Arc>& arcs, const ArcChainLimits& limits,
                              const ArcMotionValidator& validator) {
    if (arcs.size() < 2) {
        return arcs;
    }
    std::vector<Eigen::Vector2d> waypoints;
    for (const Arc& a : arcs) {
        waypoints.push_back(a.end().position);
    }
    auto shorter = connectThroughWaypoints(arcs.front().start, waypoints, limits, validator);
    if (shorter && shorter->size() < arcs.size()) {
        return std::move(*shorter);
    }
    return arcs;
}

}  // namespace needlesteer
