#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Target: a click places it (keeping its radius), a drag from there sets the radius.
class TargetTool final : public DragTool {
  public:
    explicit TargetTool(ToolContext& context);

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
};

}  // namespace needlesteer::widgets
