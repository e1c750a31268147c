#pragma once

#include <QPointF>

#include <Eigen/Core>

#include "widgets/common/scenario_document.h"
#include "widgets/view/plane_overlays.h"
#include "widgets/view/plane_painter.h"
#include "widgets/view/view_transform.h"

namespace needlesteer::widgets {

// Where the click tools put what the operator clicks: on a grid of `grid_step_mm` and at
// whole multiples of 5 degrees when on. Off by default: the operator clicks what the camera
// shows.
struct Snapping {
    bool on = false;
    double grid_step_mm = 1.0;

    Eigen::Vector2d point(const Eigen::Vector2d& mm) const;
    double angle(double rad) const;
};

// What the click tools work on. The plane view owns one and lends it to every tool: the
// document every edit goes through, the view's transform (the pan gestures move it) and
// overlays (the tip's last known orientation), and the state the view and its tools share.
// A tool's test builds one around a transform of its choosing.
struct ToolContext {
    ScenarioDocument* document = nullptr;
    ViewTransform* transform = nullptr;
    const PlaneOverlays* overlays = nullptr;
    PlaneSelection selection;  // set by the Select tool, drawn highlighted by the view
    Snapping snapping;
    bool entry_locked = false;  // during an insertion the entry cannot move

    // A widget pixel in plane millimetres, snapped when snapping is on.
    Eigen::Vector2d planePoint(const QPointF& px) const {
        return snapping.point(transform->toPlane(px));
    }
};

}  // namespace needlesteer::widgets
