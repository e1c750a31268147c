#pragma once

#include "widgets/view/drag_tool.h"

namespace needlesteer::widgets {

// Tip correction: press on the needle tip, drag along the needle's direction. It edits no
// scenario: the release emits tipCorrected, which the adaptive replanning takes as the
// measured tip (the paper, section IV-B).
class TipCorrectionTool final : public DragTool {
  public:
    explicit TipCorrectionTool(ToolContext& context);

    GesturePreview gesture() const override;

  protected:
    std::optional<Scenario> dragTo(const Drag& drag, const QPointF& px,
                                   const Eigen::Vector2d& p) override;
    void commit(const Drag& drag, const Scenario* preview) override;
    void ended() override;

  private:
    std::optional<Configuration> tip_;  // as the release here would give it
};

}  // namespace needlesteer::widgets
