#include "widgets/view/target_tool.h"

#include <algorithm>

namespace needlesteer::widgets {

TargetTool::TargetTool(ToolContext& context) : DragTool(PlaneTool::Target, context) {}

std::optional<Scenario> TargetTool::dragTo(const Drag& drag, const QPointF&,
                                           const Eigen::Vector2d& p) {
    Scenario s = document().scenario();
    s.target.position = drag.press_mm;
    if (drag.moved) {  // a click keeps the radius
        s.target.radius_mm = std::max((p - drag.press_mm).norm(), 0.1);
    }
    return s;
}

void TargetTool::commit(const Drag&, const Scenario* preview) {
    if (preview != nullptr && !document().setTarget(preview->target, tr("Set target"))) {
        emit refused(document().lastError());
    }
}

}  // namespace needlesteer::widgets
