#pragma once

#include <optional>
#include <vector>

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <QString>

#include "core/scenario/scenario.h"
#include "widgets/view/plane_overlays.h"
#include "widgets/view/view_transform.h"

namespace needlesteer::widgets {

// What is selected in the plane view (Select tool).
struct PlaneSelection {
    enum class Kind { None, Obstacle, Entry, Target };
    Kind kind = Kind::None;
    int index = -1;  // obstacle index when kind == Obstacle
};

// A drawing gesture in progress, drawn on top of everything.
struct GesturePreview {
    Polyline polygon;                          // corners placed so far
    std::optional<Eigen::Vector2d> rubber_to;  // the cursor, for the next edge
    std::optional<Configuration> tip;          // tip correction being dragged
};

// The widget-space paths of the scenario's shapes: they change only when the scenario, the
// zoom or the widget size does, and the grown margins (path unions) are the costly part of a
// frame, so the view builds them once per change, not once per frame.
struct PlaneGeometry {
    QPolygonF workspace;
    QPainterPath outside_workspace;  // dimmed
    QPainterPath workspace_band;     // the safety margin along the border
    std::vector<QPainterPath> obstacles;
    std::vector<QPainterPath> obstacle_margins;  // empty paths when the margin is 0
};
PlaneGeometry buildPlaneGeometry(const ViewTransform& transform, const QSize& size,
                                 const Scenario& scenario);

// Everything one frame of the plane view shows. Pointers are not owned.
struct PlaneScene {
    const Scenario* scenario = nullptr;
    const PlaneGeometry* geometry = nullptr;  // of `scenario`; built on the fly when null
    const PlaneOverlays* overlays = nullptr;
    const QImage* camera_frame = nullptr;  // rectified; pixel (0, 0) at plane (0, 0)
    double camera_px_per_mm = 1.0;
    bool show_tree = false;
    bool show_grid = true;
    PlaneSelection selection;
    GesturePreview gesture;
    QString hint;                              // the active tool's instruction
    std::optional<Eigen::Vector2d> cursor_mm;  // shown in the corner
};

// Paints one frame: background (camera frame or a neutral phantom drawn from the
// workspace), overlays in plane millimetres, then the gesture and the heads-up text. The
// same as the three layers below, in order.
void paintPlaneScene(QPainter& painter, const ViewTransform& transform, const QSize& size,
                     const PlaneScene& scene);

// The layers of a frame. The scene layer holds what changes only with the scenario, a plan,
// the selection or the zoom (workspace, obstacles with their margins, the tree, earlier and
// current plans): the view caches it as an image, since with automatic tracking dozens of
// superseded dashed plans would otherwise be stroked every frame. The live layer is what
// moves every frame (needle trace, tips, gesture, heads-up text) and the entry and target
// markers, which stay on top of the needle.
void paintPlaneBackground(QPainter& painter, const ViewTransform& transform, const QSize& size,
                          const PlaneScene& scene);
void paintPlaneSceneLayer(QPainter& painter, const ViewTransform& transform, const QSize& size,
                          const PlaneScene& scene);
void paintPlaneLiveLayer(QPainter& painter, const ViewTransform& transform, const QSize& size,
                         const PlaneScene& scene);

// How many of the latest superseded plans the view draws (faded).
constexpr std::size_t kEarlierPlansShown = 8;

// Screen length of the entry's angle handle: constant in pixels so it stays grabbable.
constexpr double kEntryHandlePx = 46.0;

}  // namespace needlesteer::widgets
