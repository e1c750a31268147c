#include "widgets/view/tip_correction_tool.h"

namespace needlesteer::widgets {

TipCorrectionTool::TipCorrectionTool(ToolContext& context)
    : DragTool(PlaneTool::TipCorrection, context) {}

GesturePreview TipCorrectionTool::gesture() const {
    GesturePreview g;
    g.tip = tip_;
    return g;
}

std::optional<Scenario> TipCorrectionTool::dragTo(const Drag& drag, const QPointF&,
                                                  const Eigen::Vector2d& p) {
    // A click moves the tip and keeps the orientation last known: measured, else predicted,
    // else the entry's.
    const PlaneOverlays& overlays = *context().overlays;
    Configuration tip;
    tip.position = drag.press_mm;
    if (drag.moved) {
        tip.angle_rad = context().snapping.angle(headingOf(p - drag.press_mm));
    } else if (overlays.measured_tip) {
        tip.angle_rad = overlays.measured_tip->angle_rad;
    } else if (overlays.predicted_tip) {
        tip.angle_rad = overlays.predicted_tip->angle_rad;
    } else {
        tip.angle_rad = document().scenario().entry.angle_rad;
    }
    tip_ = tip;
    return std::nullopt;  // a tip correction does not edit the scenario
}

void TipCorrectionTool::commit(const Drag&, const Scenario*) {
    if (tip_) {
        const Configuration tip = *tip_;  // a slot may end the gesture, and tip_ with it
        emit tipCorrected(tip);
    }
}

void TipCorrectionTool::ended() {
    tip_.reset();
}

}  // namespace needlesteer::widgets
