#include "widgets/calibration/bevel_plot.h"

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

namespace needlesteer::widgets {

BevelPlot::BevelPlot(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("bevelPlot"));
    setMinimumSize(320, 180);
}

void BevelPlot::setData(const std::vector<vision::RolledInsertion>& points,
                        const std::optional<vision::BevelAlignment>& fit) {
    points_ = points;
    fit_ = fit;
    update();
}

void BevelPlot::clear() {
    points_.clear();
    fit_.reset();
    update();
}

void BevelPlot::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = QRectF(rect()).adjusted(92.0, 14.0, -16.0, -36.0);
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(area);
    if (points_.empty()) {
        p.setPen(palette().color(QPalette::Text));
        p.drawText(area, Qt::AlignCenter, tr("κ against the roll offset, once the insertions ran"));
        return;
    }
    // Ranges: the offsets (and the fit's peak) with 5 deg to spare; the curvatures with 10 %.
    double t_lo = points_.front().roll_offset_deg, t_hi = t_lo;
    double k_lo = std::abs(points_.front().kappa_per_mm), k_hi = k_lo;
    for (const vision::RolledInsertion& r : points_) {
        t_lo = std::min(t_lo, r.roll_offset_deg);
        t_hi = std::max(t_hi, r.roll_offset_deg);
        k_lo = std::min(k_lo, std::abs(r.kappa_per_mm));
        k_hi = std::max(k_hi, std::abs(r.kappa_per_mm));
    }
    if (fit_) {
        const double peak = std::clamp(fit_->correction_deg, -45.0, 45.0);
        t_lo = std::min(t_lo, peak);
        t_hi = std::max(t_hi, peak);
        k_hi = std::max(k_hi, fit_->kappa_per_mm);
    }
    t_lo -= 5.0;
    t_hi += 5.0;
    const double k_span = std::max(k_hi - k_lo, 0.02 * k_hi);
    k_lo -= 0.1 * k_span;
    k_hi += 0.1 * k_span;
    const auto px = [&](double t, double k) {
        return QPointF(area.left() + (t - t_lo) / (t_hi - t_lo) * area.width(),
                       area.bottom() - (k - k_lo) / (k_hi - k_lo) * area.height());
    };

    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.0));
    p.setFont(small);
    p.setPen(palette().color(QPalette::Text));
    for (double t : {t_lo + 5.0, 0.5 * (t_lo + t_hi), t_hi - 5.0}) {
        const QPointF at = px(t, k_lo);
        p.drawText(QRectF(at.x() - 40.0, area.bottom() + 2.0, 80.0, 16.0), Qt::AlignCenter,
                   QString::number(t, 'f', 0) + QStringLiteral("°"));
    }
    for (double k : {k_lo + 0.1 * k_span, k_hi - 0.1 * k_span}) {
        const QPointF at = px(t_lo, k);
        p.drawText(QRectF(0.0, at.y() - 8.0, area.left() - 4.0, 16.0),
                   Qt::AlignRight | Qt::AlignVCenter, QString::number(k, 'f', 5));
    }
    p.drawText(QRectF(area.left(), area.bottom() + 18.0, area.width(), 16.0), Qt::AlignCenter,
               tr("holder roll offset θ"));
    p.save();
    p.translate(11.0, area.center().y());
    p.rotate(-90.0);
    p.drawText(QRectF(-90.0, -8.0, 180.0, 16.0), Qt::AlignCenter, tr("κ in plane (1/mm)"));
    p.restore();

    if (fit_) {
        QPainterPath curve;
        const int n = 120;
        for (int i = 0; i <= n; ++i) {
            const double t = t_lo + (t_hi - t_lo) * i / n;
            const QPointF q = px(t, fit_->seenKappaAt(t));
            i == 0 ? curve.moveTo(q) : curve.lineTo(q);
        }
        p.save();
        p.setClipRect(area);
        p.setPen(QPen(QColor(90, 170, 250), 2.0));
        p.drawPath(curve);
        p.restore();
        // The peak, -phi: the roll the wizard stores.
        const double peak = fit_->correction_deg;
        if (peak >= t_lo && peak <= t_hi) {
            p.setPen(QPen(QColor(240, 190, 70), 1.5, Qt::DashLine));
            p.drawLine(px(peak, k_lo), px(peak, k_hi));
            p.drawText(QRectF(px(peak, k_hi).x() + 4.0, area.top() + 2.0, 160.0, 16.0),
                       Qt::AlignLeft, tr("−φ = %1°").arg(peak, 0, 'f', 2));
        }
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(250, 120, 90));
    for (const vision::RolledInsertion& r : points_) {
        p.drawEllipse(px(r.roll_offset_deg, std::abs(r.kappa_per_mm)), 4.5, 4.5);
    }
}

}  // namespace needlesteer::widgets
