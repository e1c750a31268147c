#include "widgets/view/plane_layer_cache.h"

#include <QPainter>

namespace needlesteer::widgets {

const PlaneGeometry& PlaneLayerCache::geometry(const ViewTransform& transform, const QSize& size,
                                               const Scenario& scenario,
                                               std::uint64_t scenario_revision) {
    const GeometryKey key{scenario_revision, transform.scale(), transform.offset(), size};
    if (!(key == geometry_key_)) {
        geometry_ = buildPlaneGeometry(transform, size, scenario);
        geometry_key_ = key;
    }
    return geometry_;
}

const QImage& PlaneLayerCache::sceneLayer(const ViewTransform& transform, const QSize& size,
                                          const PlaneScene& scene, std::uint64_t scenario_revision,
                                          std::uint64_t plans_revision, qreal device_pixel_ratio,
                                          const QFont& font) {
    const LayerKey key{{scenario_revision, transform.scale(), transform.offset(), size},
                       plans_revision,
                       scene.show_tree,
                       device_pixel_ratio,
                       scene.selection.kind,
                       scene.selection.index};
    if (!(key == layer_key_)) {
        scene_layer_ = QImage(size * device_pixel_ratio, QImage::Format_ARGB32_Premultiplied);
        scene_layer_.setDevicePixelRatio(device_pixel_ratio);
        scene_layer_.fill(Qt::transparent);
        QPainter layer(&scene_layer_);
        layer.setFont(font);
        paintPlaneSceneLayer(layer, transform, size, scene);
        layer_key_ = key;
    }
    return scene_layer_;
}

}  // namespace needlesteer::widgets
