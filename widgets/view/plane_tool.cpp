#include "widgets/view/plane_tool.h"

#include <QObject>

namespace needlesteer::widgets {

QString toolName(PlaneTool tool) {
    switch (tool) {
        case PlaneTool::Select:
            return QObject::tr("Select");
        case PlaneTool::Pan:
            return QObject::tr("Pan");
        case PlaneTool::WorkspaceRect:
            return QObject::tr("Workspace rectangle");
        case PlaneTool::WorkspacePolygon:
            return QObject::tr("Workspace polygon");
        case PlaneTool::CircleObstacle:
            return QObject::tr("Circle obstacle");
        case PlaneTool::PolygonObstacle:
            return QObject::tr("Polygon obstacle");
        case PlaneTool::Entry:
            return QObject::tr("Entry point");
        case PlaneTool::Target:
            return QObject::tr("Target");
        case PlaneTool::TipCorrection:
            return QObject::tr("Tip correction");
    }
    return {};
}

QString toolHint(PlaneTool tool) {
    switch (tool) {
        case PlaneTool::Select:
            return QObject::tr(
                "Select: drag an obstacle, a corner, the entry, its arrow or the "
                "target. Delete removes the selected obstacle.");
        case PlaneTool::Pan:
            return QObject::tr("Pan: drag to move the view, wheel to zoom.");
        case PlaneTool::WorkspaceRect:
            return QObject::tr("Workspace: drag from one corner to the opposite corner.");
        case PlaneTool::WorkspacePolygon:
            return QObject::tr(
                "Workspace polygon: click the corners; click the first corner, "
                "double-click or press Enter to close.");
        case PlaneTool::CircleObstacle:
            return QObject::tr("Circle obstacle: press at its centre and drag out its radius.");
        case PlaneTool::PolygonObstacle:
            return QObject::tr(
                "Polygon obstacle: click the corners; click the first corner, "
                "double-click or press Enter to close.");
        case PlaneTool::Entry:
            return QObject::tr(
                "Entry: press at the entry point and drag towards the insertion "
                "direction.");
        case PlaneTool::Target:
            return QObject::tr("Target: click the target; drag to set its radius.");
        case PlaneTool::TipCorrection:
            return QObject::tr(
                "Tip correction: press on the needle tip and drag along the "
                "needle's direction. The plan adapts at once.");
    }
    return {};
}

}  // namespace needlesteer::widgets
