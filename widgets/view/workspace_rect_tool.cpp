#include "widgets/view/workspace_rect_tool.h"

#include <algorithm>
#include <cmath>

namespace needlesteer::widgets {

WorkspaceRectTool::WorkspaceRectTool(ToolContext& context)
    : DragTool(PlaneTool::WorkspaceRect, context) {}

std::optional<Scenario> WorkspaceRectTool::dragTo(const Drag& drag, const QPointF&,
                                                  const Eigen::Vector2d& p) {
    Scenario s = document().scenario();
    const Eigen::Vector2d& a = drag.press_mm;
    s.workspace = Workspace::rect(std::min(p.x(), a.x()), std::min(p.y(), a.y()),
                                  std::max(p.x(), a.x()), std::max(p.y(), a.y()));
    return s;
}

void WorkspaceRectTool::commit(const Drag& drag, const Scenario* preview) {
    if (preview == nullptr) {
        return;
    }
    const auto& v = preview->workspace.polygon.vertices;
    if (!drag.moved || std::abs(v[2].x() - v[0].x()) < 2.0 || std::abs(v[2].y() - v[0].y()) < 2.0) {
        emit refused(
            tr("Workspace not drawn: drag from one corner to the opposite corner (at least 2 mm "
               "each way)."));
        return;
    }
    if (!document().setWorkspace(preview->workspace)) {
        emit refused(document().lastError());
    }
}

}  // namespace needlesteer::widgets
