#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Entry point: press at the entry point, drag towards the insertion direction; the angle
// is the drag's heading. Refused while the entry is locked (an insertion is underway).
class EntryTool final : public DragTool {
  public:
    explicit EntryTool(ToolContext& context);

    QString press(const QPointF& px) override;

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
};

}  // namespace needlesteer::widgets
