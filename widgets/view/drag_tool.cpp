#include "widgets/view/drag_tool.h"

#include <utility>

namespace needlesteer::widgets {

QString DragTool::press(const QPointF& px) {
    Drag drag;
    drag.press_px = px;
    drag.last_px = px;
    drag.press_mm = context().planePoint(px);
    drag_ = drag;
    preview_ = dragTo(drag, px, drag.press_mm);
    return tr("press");
}

void DragTool::move(const QPointF& px) {
    if (!drag_) {
        return;
    }
    if (pixelDistance(px, drag_->press_px) > kClickMovePx) {
        drag_->moved = true;
    }
    preview_ = dragTo(*drag_, px, context().planePoint(px));
    drag_->last_px = px;
}

void DragTool::release(const QPointF& px) {
    if (!drag_) {
        return;
    }
    move(px);
    const Drag drag = *drag_;
    const std::optional<Scenario> preview = std::move(preview_);
    preview_.reset();
    commit(drag, preview ? &*preview : nullptr);
    cancel();
}

void DragTool::cancel() {
    drag_.reset();
    preview_.reset();
    ended();
}

void DragTool::documentChanged() {
    preview_.reset();  // the next move previews from the changed document
}

void DragTool::ended() {}

}  // namespace needlesteer::widgets
