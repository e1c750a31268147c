#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/geometry/configuration.h"

namespace needlesteer::widgets {

using Polyline = std::vector<Eigen::Vector2d>;  // plane mm

struct TreeEdge {
    Eigen::Vector2d from{0.0, 0.0};
    Eigen::Vector2d to{0.0, 0.0};
};

// What the plane view draws over the scenario, all in plane millimetres. The console fills
// it from the planner, the control telemetry and the tracker; the view only draws it.
struct PlaneOverlays {
    Polyline current_path;  // the plan in force, sampled along its arcs
    bool current_path_reaches_target = true;
    std::vector<Polyline> earlier_paths;         // superseded plans, drawn faded (Fig. 8)
    std::vector<TreeEdge> tree;                  // the Arc-RRT tree of the last plan (optional)
    Polyline needle_trace;                       // where the tip has been, as the model predicts it
    std::optional<Configuration> predicted_tip;  // the model's tip (q_tip estimate)
    std::optional<Configuration> measured_tip;   // last click or tracked tip
    bool measured_tip_tracked = false;           // true: from automatic tracking
    // The part of the last frame automatic tracking read (its region of interest), while it
    // follows the needle; empty while it searches the whole frame.
    std::optional<Eigen::AlignedBox2d> tracker_region;
};

}  // namespace needlesteer::widgets
