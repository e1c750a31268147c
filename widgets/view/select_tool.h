#pragma once

#include "widgets/view/drag_tool.h"
#include "widgets/view/plane_hit.h"

namespace needlesteer::widgets {

// Select: a press selects what it hits (plane_hit.h) and a drag moves, turns or resizes it;
// a drag on empty space pans. The arrow keys nudge the selection (0.5 mm, 5 mm with Shift,
// one undo step per object) and Delete removes a selected obstacle. The cursor shows what a
// press would grab.
class SelectTool final : public DragTool {
  public:
    explicit SelectTool(ToolContext& context);

    QString press(const QPointF& px) override;
    void move(const QPointF& px) override;
    void release(const QPointF& px) override;
    void cancel() override;
    void key(int key, Qt::KeyboardModifiers modifiers) override;
    void documentChanged() override;
    QCursor cursor() const override;

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
    void ended() override;

  private:
    void nudge(const Eigen::Vector2d& delta_mm);
    void deleteSelection();

    PlaneHit grab_;                   // what the drag in progress moves; None: it pans
    QCursor hover_{Qt::ArrowCursor};  // what a press here would grab
};

}  // namespace needlesteer::widgets
