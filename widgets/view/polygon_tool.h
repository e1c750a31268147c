#pragma once

#include <optional>

#include "widgets/view/click_tool.h"

namespace needlesteer::widgets {

// The two polygon tools, which share their gesture: click the corners one by one; a click
// on the first corner, a double-click, a right-click or Enter closes the polygon into the
// workspace (WorkspacePolygon) or a new obstacle (PolygonObstacle). Backspace takes back the
// last corner. A polygon the document refuses stays drawn, to be fixed.
class PolygonTool final : public ClickTool {
  public:
    // `kind`: WorkspacePolygon or PolygonObstacle.
    PolygonTool(PlaneTool kind, ToolContext& context);

    QString press(const QPointF& px) override;
    void move(const QPointF& px) override;
    void release(const QPointF& px) override;
    bool doubleClick(const QPointF& px) override;
    bool rightPress() override;
    void key(int key, Qt::KeyboardModifiers modifiers) override;
    void cancel() override;

    bool dragging() const override { return false; }
    bool inProgress() const override { return !corners_.empty(); }
    GesturePreview gesture() const override;

  private:
    void addCorner(const QPointF& px);
    void close();

    Polyline corners_;                          // plane mm, as placed
    std::optional<Eigen::Vector2d> rubber_to_;  // the cursor, for the next edge
};

}  // namespace needlesteer::widgets
