#include "widgets/view/plane_painter.h"

#include <cmath>

#include <QCoreApplication>
#include <QPainterPath>
#include <QPainterPathStroker>

#include "core/common/angles.h"
#include "widgets/view/overlay_style.h"

namespace needlesteer::widgets {

namespace {

namespace style = overlay_style;

QPolygonF toWidget(const ViewTransform& t, const Polyline& points) {
    QPolygonF out;
    out.reserve(static_cast<int>(points.size()));
    for (const auto& p : points) {
        out << t.toWidget(p);
    }
    return out;
}

QPainterPath obstaclePath(const ViewTransform& t, const Obstacle& obstacle) {
    QPainterPath path;
    if (const auto* c = std::get_if<Circle>(&obstacle.shape)) {
        const double r = t.toPixels(c->radius);
        path.addEllipse(t.toWidget(c->center), r, r);
    } else {
        path.addPolygon(toWidget(t, std::get<Polygon>(obstacle.shape).vertices));
        path.closeSubpath();
    }
    return path;
}

// The region within `margin_px` of `path` (the obstacle grown by the safety margin).
QPainterPath grown(const QPainterPath& path, double margin_px) {
    QPainterPathStroker stroker;
    stroker.setWidth(2.0 * margin_px);
    stroker.setJoinStyle(Qt::RoundJoin);
    stroker.setCapStyle(Qt::RoundCap);
    return stroker.createStroke(path).united(path).simplified();
}

// A dark halo under a bright line keeps it readable on a light phantom and a dark image.
void drawHaloPolyline(QPainter& p, const QPolygonF& line, const QColor& colour, double width,
                      Qt::PenStyle style_ = Qt::SolidLine) {
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(0, 0, 0, 120), width + 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
    p.setPen(QPen(colour, width, style_, Qt::RoundCap, Qt::RoundJoin));
    p.drawPolyline(line);
}

void drawBackground(QPainter& p, const ViewTransform& t, const QSize& size,
                    const PlaneScene& scene) {
    p.fillRect(QRect(QPoint(0, 0), size), style::canvas());
    if (scene.camera_frame != nullptr && !scene.camera_frame->isNull()) {
        const double w_mm = scene.camera_frame->width() / scene.camera_px_per_mm;
        const double h_mm = scene.camera_frame->height() / scene.camera_px_per_mm;
        const QRectF target(t.toWidget({0.0, 0.0}), t.toWidget({w_mm, h_mm}));
        p.setRenderHint(QPainter::SmoothPixmapTransform, t.scale() < scene.camera_px_per_mm * 2);
        p.drawImage(target, *scene.camera_frame);
        return;
    }
    // No camera: a neutral phantom slab a little larger than the workspace, with a 10 mm
    // grid so distances can be judged.
    const QRectF ws = toWidget(t, scene.scenario->workspace.polygon.vertices).boundingRect();
    const double pad = t.toPixels(8.0);
    const QRectF slab = ws.adjusted(-pad, -pad, pad, pad);
    p.setPen(Qt::NoPen);
    p.setBrush(style::phantom());
    p.drawRoundedRect(slab, 6, 6);
    if (!scene.show_grid) {
        return;
    }
    const Eigen::Vector2d a = t.toPlane(slab.topLeft());
    const Eigen::Vector2d b = t.toPlane(slab.bottomRight());
    const double step = t.scale() * 10.0 >= 12.0 ? 10.0 : 50.0;
    p.setPen(QPen(style::phantomGrid(), 1.0));
    for (double x = std::ceil(a.x() / step) * step; x <= b.x(); x += step) {
        p.drawLine(t.toWidget({x, a.y()}), t.toWidget({x, b.y()}));
    }
    for (double y = std::ceil(a.y() / step) * step; y <= b.y(); y += step) {
        p.drawLine(t.toWidget({a.x(), y}), t.toWidget({b.x(), y}));
    }
}

void drawWorkspace(QPainter& p, const PlaneGeometry& g) {
    p.setPen(Qt::NoPen);
    p.setBrush(style::outsideWorkspace());
    p.drawPath(g.outside_workspace);
    if (!g.workspace_band.isEmpty()) {
        QColor c = style::workspace();
        c.setAlpha(45);
        p.setBrush(QBrush(c, Qt::BDiagPattern));
        p.drawPath(g.workspace_band);
    }
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(style::workspace(), 1.6, Qt::DashLine));
    p.drawPolygon(g.workspace);
}

void drawObstacles(QPainter& p, const ViewTransform& t, const PlaneGeometry& g,
                   const PlaneScene& scene) {
    const Scenario& s = *scene.scenario;
    for (std::size_t i = 0; i < s.obstacles.size() && i < g.obstacles.size(); ++i) {
        const QPainterPath& shape = g.obstacles[i];
        if (!g.obstacle_margins[i].isEmpty()) {
            p.setBrush(Qt::NoBrush);
            p.setPen(QPen(style::margin(), 1.2, Qt::DashLine));
            p.drawPath(g.obstacle_margins[i]);
        }
        const bool selected = scene.selection.kind == PlaneSelection::Kind::Obstacle &&
                              scene.selection.index == static_cast<int>(i);
        p.setBrush(style::obstacleFill());
        p.setPen(QPen(selected ? style::selection() : style::obstacleEdge(), selected ? 2.4 : 1.4));
        p.drawPath(shape);
        if (selected) {
            // Corner and rim handles show what can be dragged.
            p.setBrush(style::selection());
            p.setPen(Qt::NoPen);
            if (const auto* c = std::get_if<Circle>(&s.obstacles[i].shape)) {
                p.drawEllipse(t.toWidget(c->center + Eigen::Vector2d(c->radius, 0.0)), 4.0, 4.0);
            } else {
                for (const auto& v : std::get<Polygon>(s.obstacles[i].shape).vertices) {
                    p.drawRect(QRectF(t.toWidget(v) - QPointF(3.5, 3.5), QSizeF(7, 7)));
                }
            }
        }
        if (t.toPixels(10.0) > 24.0) {
            p.setPen(style::hudText());
            p.drawText(shape.boundingRect(), Qt::AlignCenter,
                       QString::fromStdString(s.obstacles[i].id));
        }
    }
}

// The plans: the Arc-RRT tree, superseded plans faded (Fig. 8) and the plan in force.
void drawPlans(QPainter& p, const ViewTransform& t, const PlaneScene& scene) {
    const PlaneOverlays& o = *scene.overlays;
    if (scene.show_tree && !o.tree.empty()) {
        p.setPen(QPen(style::tree(), 1.0));
        for (const TreeEdge& e : o.tree) {
            p.drawLine(t.toWidget(e.from), t.toWidget(e.to));
        }
    }
    // Thin solid lines: a dashed pen costs several times more to stroke, and with automatic
    // tracking there may be a replan every millimetre. Only the latest few are drawn: older
    // ones are clutter under them (the session keeps every plan for review).
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(style::earlierPlan(), 1.3, Qt::SolidLine, Qt::RoundCap));
    const std::size_t first = o.earlier_paths.size() > kEarlierPlansShown
                                  ? o.earlier_paths.size() - kEarlierPlansShown
                                  : 0;
    for (std::size_t i = first; i < o.earlier_paths.size(); ++i) {
        p.drawPolyline(toWidget(t, o.earlier_paths[i]));
    }
    if (o.current_path.size() >= 2) {
        drawHaloPolyline(p, toWidget(t, o.current_path),
                         o.current_path_reaches_target ? style::plan() : style::planInvalid(), 2.6,
                         o.current_path_reaches_target ? Qt::SolidLine : Qt::DashLine);
    }
}

void drawNeedleTrace(QPainter& p, const ViewTransform& t, const PlaneScene& scene) {
    const PlaneOverlays& o = *scene.overlays;
    if (o.needle_trace.size() >= 2) {
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(style::needle(), 2.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(toWidget(t, o.needle_trace));
    }
}

// An arrow from `from` along `angle`, `length_px` long.
void drawArrow(QPainter& p, const QPointF& from, double angle, double length_px) {
    const QPointF dir(std::cos(angle), std::sin(angle));
    const QPointF tip = from + dir * length_px;
    p.drawLine(from, tip);
    const QPointF n(-dir.y(), dir.x());
    QPolygonF head;
    head << tip << tip - dir * 9.0 + n * 4.5 << tip - dir * 9.0 - n * 4.5;
    p.setBrush(p.pen().color());
    p.drawPolygon(head);
}

void drawEntryAndTarget(QPainter& p, const ViewTransform& t, const PlaneScene& scene) {
    const Scenario& s = *scene.scenario;
    const QPointF e = t.toWidget(s.entry.position);
    const bool entry_selected = scene.selection.kind == PlaneSelection::Kind::Entry;
    p.setPen(QPen(QColor(0, 0, 0, 120), 4.5));
    drawArrow(p, e, s.entry.angle_rad, kEntryHandlePx);
    p.setPen(QPen(style::entry(), 2.2));
    drawArrow(p, e, s.entry.angle_rad, kEntryHandlePx);
    p.setBrush(entry_selected ? style::selection() : style::entry());
    p.setPen(QPen(QColor(0, 0, 0, 160), 1.0));
    p.drawEllipse(e, 5.0, 5.0);

    const QPointF c = t.toWidget(s.target.position);
    const double r = std::max(t.toPixels(s.target.radius_mm), 5.0);
    const bool target_selected = scene.selection.kind == PlaneSelection::Kind::Target;
    QColor fill = style::target();
    fill.setAlpha(70);
    p.setBrush(fill);
    p.setPen(QPen(target_selected ? style::selection() : style::target(), 2.0));
    p.drawEllipse(c, r, r);
    p.setPen(QPen(style::target(), 1.2));
    const double arm = r + 9.0;
    p.drawLine(c - QPointF(arm, 0), c - QPointF(r * 0.4, 0));
    p.drawLine(c + QPointF(r * 0.4, 0), c + QPointF(arm, 0));
    p.drawLine(c - QPointF(0, arm), c - QPointF(0, r * 0.4));
    p.drawLine(c + QPointF(0, r * 0.4), c + QPointF(0, arm));
}

void drawTip(QPainter& p, const ViewTransform& t, const Configuration& q, const QColor& colour,
             bool filled) {
    const QPointF c = t.toWidget(q.position);
    p.setPen(QPen(QColor(0, 0, 0, 140), 4.0));
    p.drawLine(c, c + QPointF(std::cos(q.angle_rad), std::sin(q.angle_rad)) * 26.0);
    p.setPen(QPen(colour, 2.0));
    p.drawLine(c, c + QPointF(std::cos(q.angle_rad), std::sin(q.angle_rad)) * 26.0);
    p.setBrush(filled ? QBrush(colour) : QBrush(Qt::NoBrush));
    p.drawEllipse(c, 5.5, 5.5);
}

// Where automatic tracking looks: a dashed box, named at its corner, so that an operator sees
// why a needle outside it is not followed until the tracker searches the whole frame again.
void drawTrackerRegion(QPainter& p, const ViewTransform& t, const PlaneScene& scene) {
    const PlaneOverlays& o = *scene.overlays;
    if (!o.tracker_region || o.tracker_region->isEmpty()) {
        return;
    }
    const QRectF box =
        QRectF(t.toWidget(o.tracker_region->min()), t.toWidget(o.tracker_region->max()))
            .normalized();
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(style::trackerRegion(), 1.2, Qt::DashLine));
    p.drawRect(box);
    // The name beside the box's top right corner, off the needle inside it.
    const QString name = QCoreApplication::translate("PlaneView", "tracking looks here");
    const QFontMetrics fm = p.fontMetrics();
    const QRectF label(box.right() + 6.0, box.top(), fm.horizontalAdvance(name) + 12.0,
                       fm.height() + 6.0);
    p.setPen(Qt::NoPen);
    p.setBrush(style::hudBackground());
    p.drawRoundedRect(label, 3, 3);
    p.setPen(style::measuredTip());
    p.drawText(label, Qt::AlignCenter, name);
}

void drawTips(QPainter& p, const ViewTransform& t, const PlaneScene& scene) {
    const PlaneOverlays& o = *scene.overlays;
    if (o.predicted_tip) {
        drawTip(p, t, *o.predicted_tip, style::predictedTip(), false);
    }
    if (o.measured_tip) {
        drawTip(p, t, *o.measured_tip, style::measuredTip(), true);
    }
}

void drawGesture(QPainter& p, const ViewTransform& t, const GesturePreview& g) {
    if (!g.polygon.empty()) {
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(style::gesture(), 1.6));
        p.drawPolyline(toWidget(t, g.polygon));
        if (g.rubber_to) {
            p.setPen(QPen(style::gesture(), 1.2, Qt::DashLine));
            p.drawLine(t.toWidget(g.polygon.back()), t.toWidget(*g.rubber_to));
        }
        p.setPen(Qt::NoPen);
        p.setBrush(style::gesture());
        for (const auto& v : g.polygon) {
            p.drawEllipse(t.toWidget(v), 3.0, 3.0);
        }
        // The first corner is larger: clicking it closes the polygon.
        p.setBrush(Qt::NoBrush);
        p.setPen(QPen(style::gesture(), 1.5));
        p.drawEllipse(t.toWidget(g.polygon.front()), 7.0, 7.0);
    }
    if (g.tip) {
        drawTip(p, t, *g.tip, style::gesture(), true);
    }
}

void drawHudBox(QPainter& p, const QRectF& box, const QString& text, int flags) {
    p.setPen(Qt::NoPen);
    p.setBrush(style::hudBackground());
    p.drawRoundedRect(box, 4, 4);
    p.setPen(style::hudText());
    p.drawText(box.adjusted(8, 0, -8, 0), flags, text);
}

void drawHud(QPainter& p, const ViewTransform& t, const QSize& size, const PlaneScene& scene) {
    const QFontMetrics fm = p.fontMetrics();
    if (!scene.hint.isEmpty()) {
        const QRectF box(10, 10, fm.horizontalAdvance(scene.hint) + 18, fm.height() + 10);
        drawHudBox(p, box, scene.hint, Qt::AlignVCenter | Qt::AlignLeft);
    }
    // Scale bar: the largest of 1, 5, 10, 20, 50 mm under 140 px.
    double bar_mm = 1.0;
    for (double candidate : {1.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
        if (t.toPixels(candidate) <= 140.0) {
            bar_mm = candidate;
        }
    }
    const double bar_px = t.toPixels(bar_mm);
    const QPointF origin(16, size.height() - 18);
    drawHudBox(p,
               QRectF(origin.x() - 8, origin.y() - fm.height() - 10, bar_px + 16, fm.height() + 22),
               QString(), 0);
    p.setPen(QPen(style::hudText(), 2.0));
    p.drawLine(origin, origin + QPointF(bar_px, 0));
    p.drawLine(origin + QPointF(0, -4), origin + QPointF(0, 4));
    p.drawLine(origin + QPointF(bar_px, -4), origin + QPointF(bar_px, 4));
    p.drawText(QRectF(origin.x(), origin.y() - fm.height() - 6, bar_px, fm.height()),
               Qt::AlignCenter, QStringLiteral("%1 mm").arg(bar_mm));
    if (scene.cursor_mm) {
        const QString text = QStringLiteral("x %1  y %2 mm")
                                 .arg(scene.cursor_mm->x(), 0, 'f', 1)
                                 .arg(scene.cursor_mm->y(), 0, 'f', 1);
        const double w = fm.horizontalAdvance(text) + 18;
        drawHudBox(
            p, QRectF(size.width() - w - 10, size.height() - fm.height() - 20, w, fm.height() + 10),
            text, Qt::AlignVCenter | Qt::AlignLeft);
    }
}

}  // namespace

PlaneGeometry buildPlaneGeometry(const ViewTransform& t, const QSize& size, const Scenario& s) {
    PlaneGeometry g;
    g.workspace = toWidget(t, s.workspace.polygon.vertices);
    g.outside_workspace.setFillRule(Qt::OddEvenFill);
    g.outside_workspace.addRect(QRectF(QPointF(0, 0), QSizeF(size)));
    g.outside_workspace.addPolygon(g.workspace);
    const double margin_px = t.toPixels(s.safety_margin_mm);
    if (s.safety_margin_mm > 0.0) {
        QPainterPath inside;
        inside.addPolygon(g.workspace);
        inside.closeSubpath();
        QPainterPathStroker stroker;
        stroker.setWidth(2.0 * margin_px);
        g.workspace_band = stroker.createStroke(inside).intersected(inside);
    }
    for (const Obstacle& o : s.obstacles) {
        g.obstacles.push_back(obstaclePath(t, o));
        g.obstacle_margins.push_back(s.safety_margin_mm > 0.0 ? grown(g.obstacles.back(), margin_px)
                                                              : QPainterPath());
    }
    return g;
}

void paintPlaneBackground(QPainter& painter, const ViewTransform& transform, const QSize& size,
                          const PlaneScene& scene) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawBackground(painter, transform, size, scene);
    painter.restore();
}

void paintPlaneSceneLayer(QPainter& painter, const ViewTransform& transform, const QSize& size,
                          const PlaneScene& scene) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    PlaneGeometry local;
    if (scene.geometry == nullptr) {
        local = buildPlaneGeometry(transform, size, *scene.scenario);
    }
    const PlaneGeometry& geometry = scene.geometry != nullptr ? *scene.geometry : local;
    drawWorkspace(painter, geometry);
    drawObstacles(painter, transform, geometry, scene);
    drawPlans(painter, transform, scene);
    painter.restore();
}

void paintPlaneLiveLayer(QPainter& painter, const ViewTransform& transform, const QSize& size,
                         const PlaneScene& scene) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    drawNeedleTrace(painter, transform, scene);
    drawTrackerRegion(painter, transform, scene);
    drawEntryAndTarget(painter, transform, scene);
    drawTips(painter, transform, scene);
    drawGesture(painter, transform, scene.gesture);
    drawHud(painter, transform, size, scene);
    painter.restore();
}

void paintPlaneScene(QPainter& painter, const ViewTransform& transform, const QSize& size,
                     const PlaneScene& scene) {
    paintPlaneBackground(painter, transform, size, scene);
    paintPlaneSceneLayer(painter, transform, size, scene);
    paintPlaneLiveLayer(painter, transform, size, scene);
}

}  // namespace needlesteer::widgets
