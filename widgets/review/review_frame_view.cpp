#include "widgets/review/review_frame_view.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace needlesteer::review {

namespace {

QPointF toPoint(const Eigen::Vector2d& p) {
    return {p.x(), p.y()};
}

QPolygonF toPolygon(const Polygon& polygon) {
    QPolygonF out;
    for (const auto& v : polygon.vertices) {
        out << toPoint(v);
    }
    return out;
}

// A tip as a dot with a short arrow along its heading (plane mm).
void drawTip(QPainter& p, double x, double y, double angle, const QColor& colour, double scale) {
    const QPointF at(x, y);
    const double length = 8.0;  // mm
    const QPointF head = at + QPointF(std::cos(angle), std::sin(angle)) * length;
    p.setPen(QPen(colour, 2.0 / scale));
    p.setBrush(colour);
    p.drawEllipse(at, 1.2, 1.2);
    p.drawLine(at, head);
}

}  // namespace

ReviewFrameView::ReviewFrameView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 180);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void ReviewFrameView::setFrame(const QImage& picture, std::optional<std::int64_t> frame_index,
                               std::optional<double> frame_t_s, const QString& note) {
    picture_ = picture;
    frame_index_ = frame_index;
    frame_t_s_ = frame_t_s;
    note_ = note;
    update();
}

void ReviewFrameView::setOverlay(const RecordedScene& scene, const std::vector<RecordedPlan>& plans,
                                 const std::optional<TelemetrySample>& sample,
                                 double pixels_per_mm) {
    scene_ = scene;
    plan_paths_mm_.clear();
    for (const RecordedPlan& plan : plans) {
        std::vector<QPointF> path;
        for (const auto& point : planPolyline(plan, 1.0)) {
            path.push_back(toPoint(point));
        }
        plan_paths_mm_.push_back(std::move(path));
    }
    sample_ = sample;
    pixels_per_mm_ = pixels_per_mm;
    update();
}

void ReviewFrameView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), QColor(38, 41, 46));

    // Plane mm -> widget: through the frame's pixels when there is a picture, otherwise the
    // workspace's bounding box fitted into the widget.
    QTransform mm_to_widget;
    QRectF content;
    if (!picture_.isNull()) {
        const QSizeF size =
            QSizeF(picture_.size()).scaled(QSizeF(this->size()), Qt::KeepAspectRatio);
        content =
            QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
        p.drawImage(content, picture_);
        const double image_scale = size.width() / picture_.width();
        const double ppm = pixels_per_mm_ > 0.0 ? pixels_per_mm_ : 1.0;
        mm_to_widget.translate(content.left(), content.top());
        mm_to_widget.scale(image_scale * ppm, image_scale * ppm);
    } else {
        QRectF box = toPolygon(scene_.workspace.polygon).boundingRect();
        if (box.isEmpty()) {
            box = QRectF(0, 0, 100, 150);
        }
        box.adjust(-5, -5, 5, 5);
        const QSizeF size = box.size().scaled(QSizeF(this->size()), Qt::KeepAspectRatio);
        content =
            QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
        p.fillRect(content, QColor(205, 200, 185));
        const double scale = size.width() / box.width();
        mm_to_widget.translate(content.left(), content.top());
        mm_to_widget.scale(scale, scale);
        mm_to_widget.translate(-box.left(), -box.top());
    }
    const double scale = std::max(1e-6, mm_to_widget.m11());

    p.save();
    p.setTransform(mm_to_widget);
    if (scene_.valid) {
        p.setPen(QPen(QColor(255, 220, 80), 1.5 / scale, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPolygon(toPolygon(scene_.workspace.polygon));
        for (const Obstacle& o : scene_.obstacles) {
            p.setPen(QPen(QColor(230, 80, 60), 1.5 / scale));
            p.setBrush(QColor(230, 80, 60, 60));
            if (const auto* c = std::get_if<Circle>(&o.shape)) {
                p.drawEllipse(toPoint(c->center), c->radius, c->radius);
                if (scene_.safety_margin_mm > 0.0) {
                    p.setBrush(Qt::NoBrush);
                    p.setPen(QPen(QColor(230, 80, 60), 1.0 / scale, Qt::DotLine));
                    const double r = c->radius + scene_.safety_margin_mm;
                    p.drawEllipse(toPoint(c->center), r, r);
                }
            } else {
                p.drawPolygon(toPolygon(std::get<Polygon>(o.shape)));
            }
        }
        p.setPen(QPen(QColor(60, 200, 90), 2.0 / scale));
        p.setBrush(Qt::NoBrush);
        const double r = std::max(scene_.target.radius_mm, 1.0);
        p.drawEllipse(toPoint(scene_.target.position), r, r);
        p.drawLine(toPoint(scene_.target.position) - QPointF(r * 2, 0),
                   toPoint(scene_.target.position) + QPointF(r * 2, 0));
        p.drawLine(toPoint(scene_.target.position) - QPointF(0, r * 2),
                   toPoint(scene_.target.position) + QPointF(0, r * 2));
        drawTip(p, scene_.entry.position.x(), scene_.entry.position.y(), scene_.entry.angle_rad,
                QColor(200, 200, 200), scale);
    }
    for (std::size_t i = 0; i < plan_paths_mm_.size(); ++i) {
        const bool current = i + 1 == plan_paths_mm_.size();
        p.setPen(QPen(current ? QColor(80, 170, 255) : QColor(80, 170, 255, 70),
                      (current ? 2.5 : 1.5) / scale));
        const auto& path = plan_paths_mm_[i];
        if (path.size() >= 2) {
            p.drawPolyline(path.data(), static_cast<int>(path.size()));
        }
    }
    if (sample_) {
        drawTip(p, sample_->model_tip_x_mm, sample_->model_tip_y_mm, sample_->model_tip_angle_rad,
                QColor(80, 170, 255), scale);
        if (sample_->measured_tip_valid) {
            drawTip(p, sample_->measured_tip_x_mm, sample_->measured_tip_y_mm,
                    sample_->measured_tip_angle_rad, QColor(255, 120, 200), scale);
        }
    }
    p.restore();

    p.setPen(Qt::white);
    QString caption;
    if (frame_index_ && frame_t_s_) {
        caption = QStringLiteral("frame %1 at %2 s").arg(*frame_index_).arg(*frame_t_s_, 0, 'f', 3);
    }
    if (sample_) {
        caption += QStringLiteral("   depth %1 mm").arg(sample_->insertion_depth_mm, 0, 'f', 1);
    }
    if (!note_.isEmpty()) {
        caption += (caption.isEmpty() ? "" : "   ") + note_;
    }
    p.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignLeft | Qt::AlignTop, caption);
}

}  // namespace needlesteer::review
