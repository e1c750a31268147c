#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Workspace rectangle: press at one corner, drag to the opposite one.
class WorkspaceRectTool final : public DragTool {
  public:
    explicit WorkspaceRectTool(ToolContext& context);

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
};

}  // namespace needlesteer::widgets
