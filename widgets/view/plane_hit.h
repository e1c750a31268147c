#pragma once

#include <QPointF>

#include "core/scenario/scenario.h"
#include "widgets/view/view_transform.h"

namespace needlesteer::widgets {

// What a press of the Select tool grabs.
struct PlaneHit {
    enum class Kind {
        None,
        MoveEntry,
        TurnEntry,  // the entry's angle handle
        MoveTarget,
        ResizeTarget,  // the target's rim
        MoveObstacle,
        ResizeCircle,  // a circle obstacle's rim
        MoveObstacleVertex,
        MoveWorkspaceVertex,
    };
    Kind kind = Kind::None;
    int index = -1;   // obstacle
    int vertex = -1;  // polygon corner
};

// The thing under `px` (widget pixels), in the order the operator sees them: the entry's
// handle and point (unless `entry_locked`), the target's rim and disc, the obstacles from
// the last drawn down, the workspace's corners.
PlaneHit hitTest(const Scenario& scenario, const ViewTransform& transform, bool entry_locked,
                 const QPointF& px);

}  // namespace needlesteer::widgets
