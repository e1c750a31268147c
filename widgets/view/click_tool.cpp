#include "widgets/view/click_tool.h"

#include "widgets/view/circle_obstacle_tool.h"
#include "widgets/view/entry_tool.h"
#include "widgets/view/pan_tool.h"
#include "widgets/view/polygon_tool.h"
#include "widgets/view/select_tool.h"
#include "widgets/view/target_tool.h"
#include "widgets/view/tip_correction_tool.h"
#include "widgets/view/tool_cursors.h"
#include "widgets/view/workspace_rect_tool.h"

namespace needlesteer::widgets {

ClickTool::ClickTool(PlaneTool kind, ToolContext& context)
    : kind_(kind), context_(context), cursor_(toolCursor(kind)) {}

bool ClickTool::doubleClick(const QPointF&) {
    return false;
}

bool ClickTool::rightPress() {
    return false;
}

void ClickTool::key(int, Qt::KeyboardModifiers) {}

void ClickTool::documentChanged() {}

bool ClickTool::inProgress() const {
    return dragging();
}

const Scenario* ClickTool::preview() const {
    return nullptr;
}

GesturePreview ClickTool::gesture() const {
    return {};
}

QCursor ClickTool::cursor() const {
    return cursor_;
}

std::unique_ptr<ClickTool> makeClickTool(PlaneTool kind, ToolContext& context) {
    switch (kind) {
        case PlaneTool::Select:
            return std::make_unique<SelectTool>(context);
        case PlaneTool::Pan:
            return std::make_unique<PanTool>(context);
        case PlaneTool::WorkspaceRect:
            return std::make_unique<WorkspaceRectTool>(context);
        case PlaneTool::WorkspacePolygon:
        case PlaneTool::PolygonObstacle:
            return std::make_unique<PolygonTool>(kind, context);
        case PlaneTool::CircleObstacle:
            return std::make_unique<CircleObstacleTool>(context);
        case PlaneTool::Entry:
            return std::make_unique<EntryTool>(context);
        case PlaneTool::Target:
            return std::make_unique<TargetTool>(context);
        case PlaneTool::TipCorrection:
            return std::make_unique<TipCorrectionTool>(context);
    }
    return std::make_unique<SelectTool>(context);
}

}  // namespace needlesteer::widgets
