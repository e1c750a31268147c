#include "widgets/view/select_tool.h"

#include <algorithm>

namespace needlesteer::widgets {

namespace {

using Kind = PlaneHit::Kind;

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

// Whether `hit` still names something in `s` (an undo may have taken it away mid-drag).
bool stillThere(const Scenario& s, const PlaneHit& hit) {
    const auto i = static_cast<std::size_t>(hit.index);
    const auto k = static_cast<std::size_t>(hit.vertex);
    switch (hit.kind) {
        case Kind::MoveObstacle:
            return i < s.obstacles.size();
        case Kind::ResizeCircle:
            return i < s.obstacles.size() && std::holds_alternative<Circle>(s.obstacles[i].shape);
        case Kind::MoveObstacleVertex:
            return i < s.obstacles.size() &&
                   std::holds_alternative<Polygon>(s.obstacles[i].shape) &&
                   k < std::get<Polygon>(s.obstacles[i].shape).vertices.size();
        case Kind::MoveWorkspaceVertex:
            return k < s.workspace.polygon.vertices.size();
        default:
            return true;
    }
}

// What a press started, for the session record.
QString grabName(Kind kind) {
    switch (kind) {
        case Kind::None:
            return SelectTool::tr("pan");
        case Kind::MoveEntry:
            return SelectTool::tr("move entry");
        case Kind::TurnEntry:
            return SelectTool::tr("turn entry");
        case Kind::MoveTarget:
            return SelectTool::tr("move target");
        case Kind::ResizeTarget:
            return SelectTool::tr("resize target");
        case Kind::MoveObstacle:
            return SelectTool::tr("move obstacle");
        case Kind::ResizeCircle:
            return SelectTool::tr("resize obstacle");
        case Kind::MoveObstacleVertex:
            return SelectTool::tr("move obstacle corner");
        case Kind::MoveWorkspaceVertex:
            return SelectTool::tr("move workspace corner");
    }
    return SelectTool::tr("press");
}

Qt::CursorShape hoverShape(Kind kind) {
    switch (kind) {
        case Kind::MoveEntry:
        case Kind::MoveTarget:
        case Kind::MoveObstacle:
            return Qt::SizeAllCursor;
        case Kind::TurnEntry:
            return Qt::CrossCursor;
        case Kind::ResizeTarget:
        case Kind::ResizeCircle:
            return Qt::SizeFDiagCursor;
        case Kind::MoveObstacleVertex:
        case Kind::MoveWorkspaceVertex:
            return Qt::PointingHandCursor;
        case Kind::None:
            break;
    }
    return Qt::ArrowCursor;
}

}  // namespace

SelectTool::SelectTool(ToolContext& context) : DragTool(PlaneTool::Select, context) {}

QString SelectTool::press(const QPointF& px) {
    grab_ = hitTest(document().scenario(), transform(), context().entry_locked, px);
    PlaneSelection& selection = context().selection;
    switch (grab_.kind) {
        case Kind::MoveEntry:
        case Kind::TurnEntry:
            selection = {PlaneSelection::Kind::Entry, -1};
            break;
        case Kind::MoveTarget:
        case Kind::ResizeTarget:
            selection = {PlaneSelection::Kind::Target, -1};
            break;
        case Kind::MoveObstacle:
        case Kind::ResizeCircle:
        case Kind::MoveObstacleVertex:
            selection = {PlaneSelection::Kind::Obstacle, grab_.index};
            break;
        default:
            selection = PlaneSelection{};
    }
    const Kind grabbed = grab_.kind;
    DragTool::press(px);
    return grabName(grabbed);
}

void SelectTool::move(const QPointF& px) {
    if (dragging()) {
        DragTool::move(px);
    } else {
        hover_ = QCursor(hoverShape(
            hitTest(document().scenario(), transform(), context().entry_locked, px).kind));
    }
}

void SelectTool::release(const QPointF& px) {
    if (dragging()) {
        DragTool::release(px);  // ends in cancel()
    }
}

void SelectTool::cancel() {
    DragTool::cancel();
    hover_ = QCursor(Qt::ArrowCursor);  // until the cursor moves again
}

QCursor SelectTool::cursor() const {
    if (dragging() && grab_.kind == Kind::None) {
        return QCursor(Qt::ClosedHandCursor);
    }
    return hover_;
}

void SelectTool::documentChanged() {
    DragTool::documentChanged();
    if (dragging() && !stillThere(document().scenario(), grab_)) {
        cancel();
    }
}

std::optional<Scenario> SelectTool::dragTo(const Drag& drag, const QPointF& px,
                                           const Eigen::Vector2d& p) {
    if (grab_.kind == Kind::None) {
        context().transform->panBy(px - drag.last_px);
        return std::nullopt;
    }
    Scenario s = document().scenario();
    const Eigen::Vector2d delta = p - drag.press_mm;
    const auto i = static_cast<std::size_t>(grab_.index);
    switch (grab_.kind) {
        case Kind::MoveEntry:
            s.entry.position += delta;
            break;
        case Kind::TurnEntry:
            s.entry.angle_rad = context().snapping.angle(headingOf(p - s.entry.position));
            break;
        case Kind::MoveTarget:
            s.target.position += delta;
            break;
        case Kind::ResizeTarget:
            s.target.radius_mm = std::max((p - s.target.position).norm(), 0.1);
            break;
        case Kind::MoveObstacle:
            translate(s.obstacles[i], delta);
            break;
        case Kind::ResizeCircle: {
            auto& c = std::get<Circle>(s.obstacles[i].shape);
            c.radius = (p - c.center).norm();
            break;
        }
        case Kind::MoveObstacleVertex:
            std::get<Polygon>(s.obstacles[i].shape)
                .vertices[static_cast<std::size_t>(grab_.vertex)] = p;
            break;
        case Kind::MoveWorkspaceVertex:
            if (s.workspace.is_rect) {
                s.workspace = dragRectCorner(s.workspace, grab_.vertex, p);
            } else {
                s.workspace.polygon.vertices[static_cast<std::size_t>(grab_.vertex)] = p;
            }
            break;
        case Kind::None:
            break;
    }
    return s;
}

void SelectTool::commit(const Drag& drag, const Scenario* preview) {
    const PlaneHit grab = grab_;  // an edit's slots may end the drag
    if (preview == nullptr || !drag.moved) {
        return;  // a click selects and edits nothing
    }
    ScenarioDocument& doc = document();
    bool ok = true;
    switch (grab.kind) {
        case Kind::MoveEntry:
            ok = doc.setEntry(preview->entry, tr("Move entry point"));
            break;
        case Kind::TurnEntry:
            ok = doc.setEntry(preview->entry, tr("Turn entry angle"));
            break;
        case Kind::MoveTarget:
            ok = doc.setTarget(preview->target, tr("Move target"));
            break;
        case Kind::ResizeTarget:
            ok = doc.setTarget(preview->target, tr("Resize target"));
            break;
        case Kind::MoveObstacle:
        case Kind::ResizeCircle:
        case Kind::MoveObstacleVertex: {
            const QString what = grab.kind == Kind::MoveObstacle   ? tr("Move")
                                 : grab.kind == Kind::ResizeCircle ? tr("Resize")
                                                                   : tr("Reshape");
            ok = doc.replaceObstacle(
                grab.index, preview->obstacles[static_cast<std::size_t>(grab.index)], what);
            break;
        }
        case Kind::MoveWorkspaceVertex:
            ok = doc.setWorkspace(preview->workspace);
            break;
        case Kind::None:
            break;
    }
    if (!ok) {
        emit refused(doc.lastError());
    }
}

void SelectTool::ended() {
    grab_ = PlaneHit{};
}

void SelectTool::key(int key, Qt::KeyboardModifiers modifiers) {
    const double step = (modifiers & Qt::ShiftModifier) ? 5.0 : 0.5;
    switch (key) {
        case Qt::Key_Delete:
        case Qt::Key_Backspace:
            deleteSelection();
            return;
        case Qt::Key_Left:
            nudge({-step, 0.0});
            return;
        case Qt::Key_Right:
            nudge({step, 0.0});
            return;
        case Qt::Key_Up:
            nudge({0.0, -step});
            return;
        case Qt::Key_Down:
            nudge({0.0, step});
            return;
        default:
            return;
    }
}

void SelectTool::nudge(const Eigen::Vector2d& delta_mm) {
    const Scenario& s = document().scenario();
    const PlaneSelection selection = context().selection;
    bool ok = true;
    switch (selection.kind) {
        case PlaneSelection::Kind::Obstacle: {
            Obstacle moved = s.obstacles[static_cast<std::size_t>(selection.index)];
            translate(moved, delta_mm);
            ok = document().replaceObstacle(selection.index, moved, tr("Move"), selection.index);
            break;
        }
        case PlaneSelection::Kind::Target: {
            Target t = s.target;
            t.position += delta_mm;
            ok = document().setTarget(t, tr("Move target"), 9000);
            break;
        }
        case PlaneSelection::Kind::Entry: {
            Configuration e = s.entry;
            e.position += delta_mm;
            ok = document().setEntry(e, tr("Move entry point"), 9001);
            break;
        }
        case PlaneSelection::Kind::None:
            return;
    }
    if (!ok) {
        emit refused(document().lastError());
    }
}

void SelectTool::deleteSelection() {
    const PlaneSelection selection = context().selection;
    if (selection.kind != PlaneSelection::Kind::Obstacle) {
        return;
    }
    if (!document().removeObstacle(selection.index)) {
        emit refused(document().lastError());
    }
    context().selection = PlaneSelection{};
}

}  // namespace needlesteer::widgets
