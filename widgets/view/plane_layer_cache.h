#pragma once

#include <cstdint>

#include <QFont>
#include <QImage>
#include <QSize>

#include "widgets/view/plane_painter.h"
#include "widgets/view/view_transform.h"

namespace needlesteer::widgets {

// The costly parts of a plane view frame, kept between frames: the scenario's widget-space
// paths and the scene layer image (plane_painter.h). Each is rebuilt only when something it
// shows changed. The view counts the changes it cannot compare cheaply: `scenario_revision`
// changes with every edit and every preview of the scenario, `plans_revision` with every
// plan or tree.
class PlaneLayerCache {
  public:
    const PlaneGeometry& geometry(const ViewTransform& transform, const QSize& size,
                                  const Scenario& scenario, std::uint64_t scenario_revision);
    // `scene.geometry` must be this cache's geometry of the same frame.
    const QImage& sceneLayer(const ViewTransform& transform, const QSize& size,
                             const PlaneScene& scene, std::uint64_t scenario_revision,
                             std::uint64_t plans_revision, qreal device_pixel_ratio,
                             const QFont& font);

  private:
    struct GeometryKey {
        std::uint64_t revision = ~0ULL;
        double scale = 0.0;
        QPointF offset;
        QSize size;
        bool operator==(const GeometryKey& o) const {
            return revision == o.revision && scale == o.scale && offset == o.offset &&
                   size == o.size;
        }
    };
    struct LayerKey {
        GeometryKey geometry;
        std::uint64_t plans = ~0ULL;
        bool show_tree = false;
        qreal device_pixel_ratio = 0.0;
        PlaneSelection::Kind selection = PlaneSelection::Kind::None;
        int selection_index = -1;
        bool operator==(const LayerKey& o) const {
            return geometry == o.geometry && plans == o.plans && show_tree == o.show_tree &&
                   device_pixel_ratio == o.device_pixel_ratio && selection == o.selection &&
                   selection_index == o.selection_index;
        }
    };

    GeometryKey geometry_key_;
    PlaneGeometry geometry_;
    LayerKey layer_key_;
    QImage scene_layer_;
};

}  // namespace needlesteer::widgets
