#include "widgets/view/circle_obstacle_tool.h"

namespace needlesteer::widgets {

CircleObstacleTool::CircleObstacleTool(ToolContext& context)
    : DragTool(PlaneTool::CircleObstacle, context) {}

std::optional<Scenario> CircleObstacleTool::dragTo(const Drag& drag, const QPointF&,
                                                   const Eigen::Vector2d& p) {
    Scenario s = document().scenario();
    s.obstacles.push_back(
        {document().freshObstacleId(), Circle{drag.press_mm, (p - drag.press_mm).norm()}});
    return s;
}

void CircleObstacleTool::commit(const Drag& drag, const Scenario* preview) {
    if (preview == nullptr) {
        return;
    }
    const Obstacle& added = preview->obstacles.back();
    if (!drag.moved || std::get<Circle>(added.shape).radius < 0.5) {
        emit refused(
            tr("Obstacle not added: press at its centre and drag out a radius of at least "
               "0.5 mm."));
        return;
    }
    if (!document().addObstacle(added)) {
        emit refused(document().lastError());
    }
}

}  // namespace needlesteer::widgets
