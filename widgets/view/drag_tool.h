#pragma once

#include <optional>

#include "widgets/view/click_tool.h"

namespace needlesteer::widgets {

// The gesture most tools share: press, drag with a live preview, release to make at most
// one undoable edit. A subclass says what a drag to a point previews (dragTo) and what
// the release makes of it (commit).
class DragTool : public ClickTool {
  public:
    // Below this (widget pixels) a press and release is a click, not a drag.
    static constexpr double kClickMovePx = 4.0;

    using ClickTool::ClickTool;

    QString press(const QPointF& px) override;
    void move(const QPointF& px) override;
    void release(const QPointF& px) override;
    void cancel() override;
    void documentChanged() override;
    bool dragging() const override { return drag_.has_value(); }
    const Scenario* preview() const override { return preview_ ? &*preview_ : nullptr; }

  protected:
    struct Drag {
        QPointF press_px;
        QPointF last_px;                     // where the previous move was
        Eigen::Vector2d press_mm{0.0, 0.0};  // snapped
        bool moved = false;                  // once beyond kClickMovePx
    };

    // The drag reached `px` (`p`: the same in plane mm, snapped), at the press too: the
    // scenario as the release there would leave it, or nothing when the drag edits no
    // scenario (a pan, a tip correction). `drag.last_px` is still the previous point.
    virtual std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                           const Eigen::Vector2d& p) = 0;
    // The release: the edit, from the last preview (null when dragTo gave none). Both are
    // copies: the edit may end the drag (a slot of the document switching the tool).
    virtual void commit(const Drag& drag, const Scenario* preview) = 0;
    // The drag is over, released or cancelled: drop what it kept.
    virtual void ended();

  private:
    std::optional<Drag> drag_;
    std::optional<Scenario> preview_;
};

}  // namespace needlesteer::widgets
