// The click tools of PlaneView: hit testing, drags with live preview, polygon drawing and
// keyboard edits. Every completed gesture becomes one undoable document edit.
#include <algorithm>
#include <cmath>

#include <QMouseEvent>
#include <QPolygonF>

#include "core/common/angles.h"
#include "widgets/view/plane_view.h"
#include "widgets/view/tool_cursors.h"

namespace needlesteer::widgets {

namespace {

constexpr double kGrabPx = 9.0;       // how close a press must be to grab a point
constexpr double kRimPx = 5.0;        // how close to a circle's rim to resize it
constexpr double kClickMovePx = 4.0;  // below this a press and release is a click

double distance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

void translate(Obstacle& obstacle, const Eigen::Vector2d& delta) {
    if (auto* c = std::get_if<Circle>(&obstacle.shape)) {
        c->center += delta;
    } else {
        for (auto& v : std::get<Polygon>(obstacle.shape).vertices) {
            v += delta;
        }
    }
}

// Moving corner `i` of a rectangle keeps it a rectangle: the opposite corner stays.
Workspace dragRectCorner(const Workspace& w, int i, const Eigen::Vector2d& p) {
    const Eigen::Vector2d opposite = w.polygon.vertices[static_cast<std::size_t>((i + 2) % 4)];
    return Workspace::rect(std::min(p.x(), opposite.x()), std::min(p.y(), opposite.y()),
                           std::max(p.x(), opposite.x()), std::max(p.y(), opposite.y()));
}

double angleOf(const Eigen::Vector2d& v) {
    return std::atan2(v.y(), v.x());
}

}  // namespace

Eigen::Vector2d PlaneView::planePoint(const QPointF& px) const {
    Eigen::Vector2d p = transform_.toPlane(px);
    if (snapping_) {
        p = (p / grid_step_mm_).array().round().matrix() * grid_step_mm_;
    }
    return p;
}

double PlaneView::snapAngle(double rad) const {
    if (!snapping_) {
        return rad;
    }
    const double step = degToRad(5.0);
    return std::round(rad / step) * step;
}

PlaneView::Hit PlaneView::hitTest(const QPointF& px) const {
    const Scenario& s = document_->scenario();
    const QPointF entry = transform_.toWidget(s.entry.position);
    const QPointF handle =
        entry + QPointF(std::cos(s.entry.angle_rad), std::sin(s.entry.angle_rad)) * kEntryHandlePx;
    if (!entry_locked_ && distance(px, handle) <= kGrabPx) {
        return {Drag::TurnEntry};
    }
    if (!entry_locked_ && distance(px, entry) <= kGrabPx) {
        return {Drag::MoveEntry};
    }
    const QPointF target = transform_.toWidget(s.target.position);
    const double target_r = std::max(transform_.toPixels(s.target.radius_mm), 5.0);
    const double to_target = distance(px, target);
    if (target_r > 12.0 && std::abs(to_target - target_r) <= kRimPx) {
        return {Drag::ResizeTarget};
    }
    if (to_target <= target_r + 4.0) {
        return {Drag::MoveTarget};
    }
    for (int i = static_cast<int>(s.obstacles.size()) - 1; i >= 0; --i) {
        const Obstacle& o = s.obstacles[static_cast<std::size_t>(i)];
        if (const auto* c = std::get_if<Circle>(&o.shape)) {
            const double d = distance(px, transform_.toWidget(c->center));
            const double r = transform_.toPixels(c->radius);
            if (std::abs(d - r) <= kRimPx) {
                return {Drag::ResizeCircle, i};
            }
            if (d < r) {
                return {Drag::MoveObstacle, i};
            }
            continue;
        }
        const auto& vertices = std::get<Polygon>(o.shape).vertices;
        QPolygonF polygon;
        for (std::size_t k = 0; k < vertices.size(); ++k) {
            const QPointF v = transform_.toWidget(vertices[k]);
            if (distance(px, v) <= kGrabPx) {
                return {Drag::MoveObstacleVertex, i, static_cast<int>(k)};
            }
            polygon << v;
        }
        if (polygon.containsPoint(px, Qt::OddEvenFill)) {
            return {Drag::MoveObstacle, i};
        }
    }
    const auto& ws = s.workspace.polygon.vertices;
    for (std::size_t k = 0; k < ws.size(); ++k) {
        if (distance(px, transform_.toWidget(ws[k])) <= kGrabPx) {
            return {Drag::MoveWorkspaceVertex, -1, static_cast<int>(k)};
        }
    }
    return {Drag::None};
}

void PlaneView::beginDrag(Drag kind, const QPointF& px, int index, int vertex) {
    drag_ = DragState{};
    drag_.kind = kind;
    drag_.press_px = px;
    drag_.last_px = px;
    drag_.press_mm = planePoint(px);
    drag_.index = index;
    drag_.vertex = vertex;
    if (kind != Drag::Pan) {
        previewDrag(px);
    }
}

void PlaneView::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    const QPointF px = event->pos();
    if (event->button() == Qt::MiddleButton) {
        beginDrag(Drag::Pan, px);
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (event->button() == Qt::RightButton) {
        if (tool_ == PlaneTool::WorkspacePolygon || tool_ == PlaneTool::PolygonObstacle) {
            closePolygon();
        } else {
            cancelGesture();
        }
        return;
    }
    if (event->button() != Qt::LeftButton) {
        return;
    }
    QString action = tr("press");
    switch (tool_) {
        case PlaneTool::Select: {
            const Hit hit = hitTest(px);
            switch (hit.drag) {
                case Drag::MoveEntry:
                case Drag::TurnEntry:
                    selection_ = {PlaneSelection::Kind::Entry, -1};
                    break;
                case Drag::MoveTarget:
                case Drag::ResizeTarget:
                    selection_ = {PlaneSelection::Kind::Target, -1};
                    break;
                case Drag::MoveObstacle:
                case Drag::ResizeCircle:
                case Drag::MoveObstacleVertex:
                    selection_ = {PlaneSelection::Kind::Obstacle, hit.index};
                    break;
                default:
                    selection_ = PlaneSelection{};
            }
            if (hit.drag == Drag::None) {
                beginDrag(Drag::Pan, px);  // dragging empty space pans
                setCursor(Qt::ClosedHandCursor);
            } else {
                beginDrag(hit.drag, px, hit.index, hit.vertex);
            }
            action = dragName(drag_.kind);
            break;
        }
        case PlaneTool::Pan:
            beginDrag(Drag::Pan, px);
            setCursor(Qt::ClosedHandCursor);
            action = dragName(drag_.kind);
            break;
        case PlaneTool::WorkspaceRect:
            beginDrag(Drag::DrawRect, px);
            break;
        case PlaneTool::CircleObstacle:
            beginDrag(Drag::DrawCircle, px);
            break;
        case PlaneTool::Entry:
            if (entry_locked_) {
                refuse(tr("The entry point cannot move during an insertion."));
                action = tr("refused (entry locked)");
                break;
            }
            beginDrag(Drag::PlaceEntry, px);
            break;
        case PlaneTool::Target:
            beginDrag(Drag::PlaceTarget, px);
            break;
        case PlaneTool::TipCorrection:
            beginDrag(Drag::PlaceTip, px);
            break;
        case PlaneTool::WorkspacePolygon:
        case PlaneTool::PolygonObstacle:
            action = gesture_.polygon.empty() ? tr("first corner") : tr("add corner");
            addPolygonCorner(px);
            break;
    }
    const Eigen::Vector2d mm = transform_.toPlane(px);
    emit clicked(tool_, action, mm.x(), mm.y());
    update();
}

QString PlaneView::dragName(Drag kind) {
    switch (kind) {
        case Drag::None:
            return tr("nothing");
        case Drag::Pan:
            return tr("pan");
        case Drag::DrawRect:
            return tr("draw workspace");
        case Drag::DrawCircle:
            return tr("draw obstacle");
        case Drag::PlaceEntry:
            return tr("place entry");
        case Drag::PlaceTarget:
            return tr("place target");
        case Drag::PlaceTip:
            return tr("place tip");
        case Drag::MoveEntry:
            return tr("move entry");
        case Drag::TurnEntry:
            return tr("turn entry");
        case Drag::MoveTarget:
            return tr("move target");
        case Drag::ResizeTarget:
            return tr("resize target");
        case Drag::MoveObstacle:
            return tr("move obstacle");
        case Drag::ResizeCircle:
            return tr("resize obstacle");
        case Drag::MoveObstacleVertex:
            return tr("move obstacle corner");
        case Drag::MoveWorkspaceVertex:
            return tr("move workspace corner");
    }
    return tr("press");
}

void PlaneView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF px = event->pos();
    cursor_mm_ = transform_.toPlane(px);
    emit cursorMoved(cursor_mm_->x(), cursor_mm_->y());
    if (drag_.kind != Drag::None) {
        updateDrag(px);
    } else {
        if (!gesture_.polygon.empty()) {
            gesture_.rubber_to = planePoint(px);
        }
        updateCursor(px);
    }
    update();
}

void PlaneView::mouseReleaseEvent(QMouseEvent* event) {
    if (drag_.kind == Drag::None) {
        return;
    }
    finishDrag(event->pos());
    setCursor(toolCursor(tool_));
    update();
}

void PlaneView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton &&
        (tool_ == PlaneTool::WorkspacePolygon || tool_ == PlaneTool::PolygonObstacle)) {
        closePolygon();
        return;
    }
    mousePressEvent(event);  // elsewhere a double-click is just another press
}

void PlaneView::updateDrag(const QPointF& px) {
    if (distance(px, drag_.press_px) > kClickMovePx) {
        drag_.moved = true;
    }
    if (drag_.kind == Drag::Pan) {
        transform_.panBy(px - drag_.last_px);
    } else {
        previewDrag(px);
    }
    drag_.last_px = px;
}

void PlaneView::previewDrag(const QPointF& px) {
    Scenario s = document_->scenario();
    const Eigen::Vector2d p = planePoint(px);
    const Eigen::Vector2d delta = p - drag_.press_mm;
    switch (drag_.kind) {
        case Drag::DrawRect:
            s.workspace = Workspace::rect(
                std::min(p.x(), drag_.press_mm.x()), std::min(p.y(), drag_.press_mm.y()),
                std::max(p.x(), drag_.press_mm.x()), std::max(p.y(), drag_.press_mm.y()));
            break;
        case Drag::DrawCircle:
            s.obstacles.push_back({document_->freshObstacleId(),
                                   Circle{drag_.press_mm, (p - drag_.press_mm).norm()}});
            break;
        case Drag::PlaceEntry:
            s.entry.position = drag_.press_mm;
            if (drag_.moved) {
                s.entry.angle_rad = snapAngle(angleOf(p - drag_.press_mm));
            }
            break;
        case Drag::PlaceTarget:
            s.target.position = drag_.press_mm;
            if (drag_.moved) {
                s.target.radius_mm = std::max((p - drag_.press_mm).norm(), 0.1);
            }
            break;
        case Drag::PlaceTip: {
            Configuration tip;
            tip.position = drag_.press_mm;
            if (drag_.moved) {
                tip.angle_rad = snapAngle(angleOf(p - drag_.press_mm));
            } else if (overlays_.measured_tip) {
                tip.angle_rad = overlays_.measured_tip->angle_rad;
            } else if (overlays_.predicted_tip) {
                tip.angle_rad = overlays_.predicted_tip->angle_rad;
            } else {
                tip.angle_rad = s.entry.angle_rad;
            }
            gesture_.tip = tip;
            return;  // a tip correction does not edit the scenario
        }
        case Drag::MoveEntry:
            s.entry.position += delta;
            break;
        case Drag::TurnEntry:
            s.entry.angle_rad = snapAngle(angleOf(p - s.entry.position));
            break;
        case Drag::MoveTarget:
            s.target.position += delta;
            break;
        case Drag::ResizeTarget:
            s.target.radius_mm = std::max((p - s.target.position).norm(), 0.1);
            break;
        case Drag::MoveObstacle:
            translate(s.obstacles[static_cast<std::size_t>(drag_.index)], delta);
            break;
        case Drag::ResizeCircle: {
            auto& c = std::get<Circle>(s.obstacles[static_cast<std::size_t>(drag_.index)].shape);
            c.radius = (p - c.center).norm();
            break;
        }
        case Drag::MoveObstacleVertex:
            std::get<Polygon>(s.obstacles[static_cast<std::size_t>(drag_.index)].shape)
                .vertices[static_cast<std::size_t>(drag_.vertex)] = p;
            break;
        case Drag::MoveWorkspaceVertex:
            if (s.workspace.is_rect) {
                s.workspace = dragRectCorner(s.workspace, drag_.vertex, p);
            } else {
                s.workspace.polygon.vertices[static_cast<std::size_t>(drag_.vertex)] = p;
            }
            break;
        case Drag::None:
        case Drag::Pan:
            return;
    }
    preview_ = std::move(s);
    ++scenario_revision_;
}

void PlaneView::finishDrag(const QPointF& px) {
    updateDrag(px);
    if (drag_.kind != Drag::Pan) {
        commitDrag(px);
    }
    drag_ = DragState{};
    preview_.reset();
    ++scenario_revision_;
    gesture_.tip.reset();
}

void PlaneView::commitDrag(const QPointF&) {
    if (!preview_ && drag_.kind != Drag::PlaceTip) {
        return;
    }
    const bool moved = drag_.moved;
    bool ok = true;
    switch (drag_.kind) {
        case Drag::DrawRect: {
            const auto& v = preview_->workspace.polygon.vertices;
            if (!moved || std::abs(v[2].x() - v[0].x()) < 2.0 ||
                std::abs(v[2].y() - v[0].y()) < 2.0) {
                refuse(
                    tr("Workspace not drawn: drag from one corner to the opposite corner "
                       "(at least 2 mm each way)."));
                return;
            }
            ok = document_->setWorkspace(preview_->workspace);
            break;
        }
        case Drag::DrawCircle: {
            const Obstacle& added = preview_->obstacles.back();
            if (!moved || std::get<Circle>(added.shape).radius < 0.5) {
                refuse(
                    tr("Obstacle not added: press at its centre and drag out a radius of at "
                       "least 0.5 mm."));
                return;
            }
            ok = document_->addObstacle(added);
            break;
        }
        case Drag::PlaceEntry:
            ok = document_->setEntry(preview_->entry, tr("Set entry point"));
            break;
        case Drag::PlaceTarget:
            ok = document_->setTarget(preview_->target, tr("Set target"));
            break;
        case Drag::PlaceTip:
            if (gesture_.tip) {
                emit tipCorrected(*gesture_.tip);
            }
            return;
        case Drag::MoveEntry:
            ok = !moved || document_->setEntry(preview_->entry, tr("Move entry point"));
            break;
        case Drag::TurnEntry:
            ok = !moved || document_->setEntry(preview_->entry, tr("Turn entry angle"));
            break;
        case Drag::MoveTarget:
            ok = !moved || document_->setTarget(preview_->target, tr("Move target"));
            break;
        case Drag::ResizeTarget:
            ok = !moved || document_->setTarget(preview_->target, tr("Resize target"));
            break;
        case Drag::MoveObstacle:
        case Drag::ResizeCircle:
        case Drag::MoveObstacleVertex: {
            const auto i = static_cast<std::size_t>(drag_.index);
            const QString what = drag_.kind == Drag::MoveObstacle   ? tr("Move")
                                 : drag_.kind == Drag::ResizeCircle ? tr("Resize")
                                                                    : tr("Reshape");
            ok = !moved || document_->replaceObstacle(drag_.index, preview_->obstacles[i], what);
            break;
        }
        case Drag::MoveWorkspaceVertex:
            ok = !moved || document_->setWorkspace(preview_->workspace);
            break;
        case Drag::None:
        case Drag::Pan:
            break;
    }
    if (!ok) {
        refuse(document_->lastError());
    }
}

void PlaneView::addPolygonCorner(const QPointF& px) {
    const Eigen::Vector2d p = planePoint(px);
    auto& corners = gesture_.polygon;
    if (corners.size() >= 3 && distance(px, transform_.toWidget(corners.front())) <= kGrabPx) {
        closePolygon();
        return;
    }
    if (!corners.empty() && distance(px, transform_.toWidget(corners.back())) <= 2.0) {
        return;  // the second press of a double-click
    }
    corners.push_back(p);
    gesture_.rubber_to = p;
    update();
}

void PlaneView::closePolygon() {
    if (tool_ != PlaneTool::WorkspacePolygon && tool_ != PlaneTool::PolygonObstacle) {
        return;
    }
    if (gesture_.polygon.size() < 3) {
        refuse(tr("A polygon needs at least 3 corners; it has %1. Click more corners, or "
                  "right-click to give up.")
                   .arg(gesture_.polygon.size()));
        if (gesture_.polygon.empty()) {
            cancelGesture();
        }
        return;
    }
    Polygon polygon{gesture_.polygon};
    const bool ok = tool_ == PlaneTool::WorkspacePolygon
                        ? document_->setWorkspace(Workspace{false, polygon})
                        : document_->addObstacle(Obstacle{"", polygon});
    if (!ok) {
        refuse(document_->lastError() +
               tr(" Backspace removes the last corner; right-click twice starts again."));
        return;  // keep the corners so the operator can fix them
    }
    cancelGesture();
}

void PlaneView::nudgeSelection(const Eigen::Vector2d& delta_mm) {
    const Scenario& s = document_->scenario();
    bool ok = true;
    switch (selection_.kind) {
        case PlaneSelection::Kind::Obstacle: {
            Obstacle moved = s.obstacles[static_cast<std::size_t>(selection_.index)];
            translate(moved, delta_mm);
            ok = document_->replaceObstacle(selection_.index, moved, tr("Move"), selection_.index);
            break;
        }
        case PlaneSelection::Kind::Target: {
            Target t = s.target;
            t.position += delta_mm;
            ok = document_->setTarget(t, tr("Move target"), 9000);
            break;
        }
        case PlaneSelection::Kind::Entry: {
            Configuration e = s.entry;
            e.position += delta_mm;
            ok = document_->setEntry(e, tr("Move entry point"), 9001);
            break;
        }
        case PlaneSelection::Kind::None:
            return;
    }
    if (!ok) {
        refuse(document_->lastError());
    }
}

void PlaneView::deleteSelection() {
    if (selection_.kind != PlaneSelection::Kind::Obstacle) {
        return;
    }
    if (!document_->removeObstacle(selection_.index)) {
        refuse(document_->lastError());
    }
    clearSelection();
}

void PlaneView::updateCursor(const QPointF& px) {
    if (tool_ != PlaneTool::Select) {
        return;
    }
    switch (hitTest(px).drag) {
        case Drag::MoveEntry:
        case Drag::MoveTarget:
        case Drag::MoveObstacle:
            setCursor(Qt::SizeAllCursor);
            break;
        case Drag::TurnEntry:
            setCursor(Qt::CrossCursor);
            break;
        case Drag::ResizeTarget:
        case Drag::ResizeCircle:
            setCursor(Qt::SizeFDiagCursor);
            break;
        case Drag::MoveObstacleVertex:
        case Drag::MoveWorkspaceVertex:
            setCursor(Qt::PointingHandCursor);
            break;
        default:
            setCursor(Qt::ArrowCursor);
    }
}

}  // namespace needlesteer::widgets
