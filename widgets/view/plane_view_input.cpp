// The plane view's input: the mouse and the editing keys go to the active click tool
// (click_tool.h), the middle button to the view's own pan, the wheel and the zoom keys to
// the view.
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include "widgets/view/plane_view.h"

namespace needlesteer::widgets {

ClickTool& PlaneView::mouseTool() const {
    return middle_pan_->dragging() ? *middle_pan_ : *tool_;
}

void PlaneView::showToolEvent(bool was_previewing) {
    if (was_previewing || tool_->preview() != nullptr) {
        ++scenario_revision_;  // the shown scenario changed: its geometry is rebuilt
    }
    showToolCursor();
    update();
}

void PlaneView::showToolCursor() {
    const QCursor shown = mouseTool().cursor();
    if (!testAttribute(Qt::WA_SetCursor) || !(cursor() == shown)) {
        setCursor(shown);
    }
}

void PlaneView::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    const QPointF px = event->pos();
    const bool was_previewing = tool_->preview() != nullptr;
    switch (event->button()) {
        case Qt::MiddleButton:
            if (tool_->dragging()) {
                tool_->cancel();  // the pan takes the mouse from a drag in progress
            }
            middle_pan_->press(px);
            break;
        case Qt::RightButton:
            if (!tool_->rightPress()) {
                cancelGesture();
            }
            break;
        case Qt::LeftButton: {
            const QString action = tool_->press(px);
            if (tool_->dragging()) {
                middle_pan_->cancel();  // the drag takes the mouse from a pan
            }
            const Eigen::Vector2d mm = transform_.toPlane(px);
            emit clicked(tool_->kind(), action, mm.x(), mm.y());
            break;
        }
        default:
            return;
    }
    showToolEvent(was_previewing);
}

void PlaneView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF px = event->pos();
    cursor_mm_ = transform_.toPlane(px);
    emit cursorMoved(cursor_mm_->x(), cursor_mm_->y());
    const bool was_previewing = tool_->preview() != nullptr;
    mouseTool().move(px);
    showToolEvent(was_previewing);
}

void PlaneView::mouseReleaseEvent(QMouseEvent* event) {
    ClickTool& tool = mouseTool();
    if (!tool.dragging()) {
        return;
    }
    const bool was_previewing = tool_->preview() != nullptr;
    tool.release(event->pos());
    showToolEvent(was_previewing);
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && tool_->doubleClick(event->pos())) {
        showToolEvent(tool_->preview() != nullptr);
        return;
    }
    mousePressEvent(event);  // for most tools a double-click is just another press
}

void PlaneView::leaveEvent(QEvent*) {
    cursor_mm_.reset();
    update();
}

void PlaneView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    transform_.zoomAround(event->position(), std::pow(1.15, steps));
    update();
    event->accept();
}

void PlaneView::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
        case Qt::Key_Return:
        case Qt::Key_Enter:
        case Qt::Key_Left:
        case Qt::Key_Right:
        case Qt::Key_Up:
        case Qt::Key_Down: {
            const bool was_previewing = tool_->preview() != nullptr;
            tool_->key(event->key(), event->modifiers());
            showToolEvent(was_previewing);
            return;
        }
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomBy(1.25);
            return;
        case Qt::Key_Minus:
            zoomBy(1.0 / 1.25);
            return;
        case Qt::Key_Home:
            fitToScene();
            return;
        default:
            QWidget::keyPressEvent(event);
    }
}

}  // namespace needlesteer::widgets
