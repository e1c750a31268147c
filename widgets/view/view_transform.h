#pragma once

#include <algorithm>

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <Eigen/Core>

namespace needlesteer::widgets {

// Plane millimetres <-> widget pixels: a uniform scale and an offset (plane y down, like
// the screen, so no flip). Zoom keeps the point under the cursor fixed.
class ViewTransform {
  public:
    static constexpr double kMinScale = 0.2;   // px per mm: a whole 5 m scene fits
    static constexpr double kMaxScale = 80.0;  // px per mm: 12 µm per pixel, enough

    double scale() const { return scale_; }
    QPointF offset() const { return offset_; }

    QPointF toWidget(const Eigen::Vector2d& mm) const {
        return {offset_.x() + mm.x() * scale_, offset_.y() + mm.y() * scale_};
    }
    Eigen::Vector2d toPlane(const QPointF& px) const {
        return {(px.x() - offset_.x()) / scale_, (px.y() - offset_.y()) / scale_};
    }
    double toPixels(double mm) const { return mm * scale_; }
    double toMm(double px) const { return px / scale_; }

    void zoomAround(const QPointF& widget_point, double factor) {
        const Eigen::Vector2d anchor = toPlane(widget_point);
        scale_ = std::clamp(scale_ * factor, kMinScale, kMaxScale);
        offset_ = widget_point - QPointF(anchor.x() * scale_, anchor.y() * scale_);
    }
    void panBy(const QPointF& delta_px) { offset_ += delta_px; }

    // Shows `plane_rect` (mm) whole and centred in `widget` with `margin_px` around it.
    void fit(const QRectF& plane_rect, const QSizeF& widget, double margin_px) {
        if (plane_rect.width() <= 0.0 || plane_rect.height() <= 0.0) {
            return;
        }
        const double sx = (widget.width() - 2.0 * margin_px) / plane_rect.width();
        const double sy = (widget.height() - 2.0 * margin_px) / plane_rect.height();
        scale_ = std::clamp(std::min(sx, sy), kMinScale, kMaxScale);
        const QPointF centre_px(widget.width() / 2.0, widget.height() / 2.0);
        offset_ = centre_px - plane_rect.center() * scale_;
    }

  private:
    double scale_ = 4.0;
    QPointF offset_{20.0, 20.0};
};

}  // namespace needlesteer::widgets
