#include "widgets/view/pan_tool.h"

namespace needlesteer::widgets {

PanTool::PanTool(ToolContext& context) : DragTool(PlaneTool::Pan, context) {}

QString PanTool::press(const QPointF& px) {
    DragTool::press(px);
    return tr("pan");
}

QCursor PanTool::cursor() const {
    return QCursor(dragging() ? Qt::ClosedHandCursor : Qt::OpenHandCursor);
}

std::optional<Scenario> PanTool::dragTo(const Drag& drag, const QPointF& px,
                                        const Eigen::Vector2d&) {
    context().transform->panBy(px - drag.last_px);
    return std::nullopt;
}

void PanTool::commit(const Drag&, const Scenario*) {}  // a pan edits nothing

}  // namespace needlesteer::widgets
