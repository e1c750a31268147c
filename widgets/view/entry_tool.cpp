#include "widgets/view/entry_tool.h"

namespace needlesteer::widgets {

EntryTool::EntryTool(ToolContext& context) : DragTool(PlaneTool::Entry, context) {}

QString EntryTool::press(const QPointF& px) {
    if (context().entry_locked) {
        emit refused(tr("The entry point cannot move during an insertion."));
        return tr("refused (entry locked)");
    }
    return DragTool::press(px);
}

std::optional<Scenario> EntryTool::dragTo(const Drag& drag, const QPointF&,
                                          const Eigen::Vector2d& p) {
    Scenario s = document().scenario();
    s.entry.position = drag.press_mm;
    if (drag.moved) {  // a click keeps the angle
        s.entry.angle_rad = context().snapping.angle(headingOf(p - drag.press_mm));
    }
    return s;
}

void EntryTool::commit(const Drag&, const Scenario* preview) {
    if (preview != nullptr && !document().setEntry(preview->entry, tr("Set entry point"))) {
        emit refused(document().lastError());
    }
}

}  // namespace needlesteer::widgets
