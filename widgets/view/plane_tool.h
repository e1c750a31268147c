#pragma once

#include <array>

#include <QMetaType>
#include <QString>

namespace needlesteer::widgets {

// The click tools of the plane view: the paper's initialisation step (workspace, obstacles,
// entry point and angle, target) and, during the insertion, the tip correction that feeds
// the adaptive replanning (section IV-B).
enum class PlaneTool {
    Select,            // move, resize and delete what is drawn
    Pan,               // drag the view
    WorkspaceRect,     // drag corner to corner
    WorkspacePolygon,  // click corners, close on the first one
    CircleObstacle,    // press at the centre, drag the radius
    PolygonObstacle,   // click corners, close on the first one
    Entry,             // press at the entry point, drag its angle
    Target,            // click the target, drag its radius
    TipCorrection,     // press on the tip, drag its orientation
};

// Every tool, in the order of the enum (the view keeps its tools by it).
inline constexpr std::array<PlaneTool, 9> kPlaneTools{
    PlaneTool::Select,         PlaneTool::Pan,
    PlaneTool::WorkspaceRect,  PlaneTool::WorkspacePolygon,
    PlaneTool::CircleObstacle, PlaneTool::PolygonObstacle,
    PlaneTool::Entry,          PlaneTool::Target,
    PlaneTool::TipCorrection,
};

QString toolName(PlaneTool tool);
// One sentence: what to do with the tool.
QString toolHint(PlaneTool tool);

}  // namespace needlesteer::widgets

Q_DECLARE_METATYPE(needlesteer::widgets::PlaneTool)
