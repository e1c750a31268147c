#include "widgets/view/polygon_tool.h"

namespace needlesteer::widgets {

PolygonTool::PolygonTool(PlaneTool kind, ToolContext& context) : ClickTool(kind, context) {}

QString PolygonTool::press(const QPointF& px) {
    const QString action = corners_.empty() ? tr("first corner") : tr("add corner");
    addCorner(px);
    return action;
}

void PolygonTool::move(const QPointF& px) {
    if (!corners_.empty()) {
        rubber_to_ = context().planePoint(px);
    }
}

void PolygonTool::release(const QPointF&) {}  // corners are placed by presses

bool PolygonTool::doubleClick(const QPointF&) {
    close();
    return true;
}

bool PolygonTool::rightPress() {
    close();
    return true;
}

void PolygonTool::key(int key, Qt::KeyboardModifiers) {
    switch (key) {
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
            if (!corners_.empty()) {
                corners_.pop_back();
            }
            return;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            close();
            return;
        default:
            return;
    }
}

void PolygonTool::cancel() {
    corners_.clear();
    rubber_to_.reset();
}

GesturePreview PolygonTool::gesture() const {
    GesturePreview g;
    g.polygon = corners_;
    g.rubber_to = rubber_to_;
    return g;
}

void PolygonTool::addCorner(const QPointF& px) {
    if (corners_.size() >= 3 &&
        pixelDistance(px, transform().toWidget(corners_.front())) <= kGrabPx) {
        close();
        return;
    }
    if (!corners_.empty() && pixelDistance(px, transform().toWidget(corners_.back())) <= 2.0) {
        return;  // the second press of a double-click
    }
    const Eigen::Vector2d p = context().planePoint(px);
    corners_.push_back(p);
    rubber_to_ = p;
}

void PolygonTool::close() {
    if (corners_.size() < 3) {
        emit refused(tr("A polygon needs at least 3 corners; it has %1. Click more corners, or "
                        "right-click to give up.")
                         .arg(corners_.size()));
        if (corners_.empty()) {
            cancel();
        }
        return;
    }
    const Polygon polygon{corners_};
    const bool ok = kind() == PlaneTool::WorkspacePolygon
                        ? document().setWorkspace(Workspace{false, polygon})
                        : document().addObstacle(Obstacle{"", polygon});
    if (!ok) {
        emit refused(document().lastError() +
                     tr(" Backspace removes the last corner; right-click twice starts again."));
        return;  // keep the corners so the operator can fix them
    }
    cancel();
}

}  // namespace needlesteer::widgets
