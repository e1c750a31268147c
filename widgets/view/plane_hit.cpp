#include "widgets/view/plane_hit.h"

#include <algorithm>
#include <cmath>

#include <QPolygonF>

#include "widgets/view/click_tool.h"

namespace needlesteer::widgets {

namespace {

constexpr double kRimPx = 5.0;  // how close to a circle's rim to resize it

}  // namespace

PlaneHit hitTest(const Scenario& s, const ViewTransform& transform, bool entry_locked,
                 const QPointF& px) {
    using Kind = PlaneHit::Kind;
    const QPointF entry = transform.toWidget(s.entry.position);
    const QPointF handle =
        entry + QPointF(std::cos(s.entry.angle_rad), std::sin(s.entry.angle_rad)) * kEntryHandlePx;
    if (!entry_locked && pixelDistance(px, handle) <= kGrabPx) {
        return {Kind::TurnEntry};
    }
    if (!entry_locked && pixelDistance(px, entry) <= kGrabPx) {
        return {Kind::MoveEntry};
    }
    const QPointF target = transform.toWidget(s.target.position);
    const double target_r = std::max(transform.toPixels(s.target.radius_mm), 5.0);
    const double to_target = pixelDistance(px, target);
    if (target_r > 12.0 && std::abs(to_target - target_r) <= kRimPx) {
        return {Kind::ResizeTarget};
    }
    if (to_target <= target_r + 4.0) {
        return {Kind::MoveTarget};
    }
    for (int i = static_cast<int>(s.obstacles.size()) - 1; i >= 0; --i) {
        const Obstacle& o = s.obstacles[static_cast<std::size_t>(i)];
        if (const auto* c = std::get_if<Circle>(&o.shape)) {
            const double d = pixelDistance(px, transform.toWidget(c->center));
            const double r = transform.toPixels(c->radius);
            if (std::abs(d - r) <= kRimPx) {
                return {Kind::ResizeCircle, i};
            }
            if (d < r) {
                return {Kind::MoveObstacle, i};
            }
            continue;
        }
        const auto& vertices = std::get<Polygon>(o.shape).vertices;
        QPolygonF polygon;
        for (std::size_t k = 0; k < vertices.size(); ++k) {
            const QPointF v = transform.toWidget(vertices[k]);
            if (pixelDistance(px, v) <= kGrabPx) {
                return {Kind::MoveObstacleVertex, i, static_cast<int>(k)};
            }
            polygon << v;
        }
        if (polygon.containsPoint(px, Qt::OddEvenFill)) {
            return {Kind::MoveObstacle, i};
        }
    }
    const auto& ws = s.workspace.polygon.vertices;
    for (std::size_t k = 0; k < ws.size(); ++k) {
        if (pixelDistance(px, transform.toWidget(ws[k])) <= kGrabPx) {
            return {Kind::MoveWorkspaceVertex, -1, static_cast<int>(k)};
        }
    }
    return {Kind::None};
}

}  // namespace needlesteer::widgets
