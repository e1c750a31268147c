#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Circle obstacle: press at its centre, drag out its radius.
class CircleObstacleTool final : public DragTool {
  public:
    explicit CircleObstacleTool(ToolContext& context);

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
};

}  // namespace needlesteer::widgets
