#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Pan: a drag moves the view under the cursor. The view also pans with the middle button
// in every tool, through a tool of its own.
class PanTool final : public DragTool {
  public:
    explicit PanTool(ToolContext& context);

    QString press(const QPointF& px) override;
    QCursor cursor() const override;

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
};

}  // namespace needlesteer::widgets
