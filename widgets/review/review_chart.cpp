#include "widgets/review/review_chart.h"

#include <QtCharts/QLegendMarker>

#include <algorithm>
#include <cmath>

namespace needlesteer::review {

using QtCharts::QLineSeries;
using QtCharts::QValueAxis;

ReviewChart::ReviewChart(const QString& title, const QString& left_label, double start_s,
                         double end_s, QWidget* parent)
    : QtCharts::QChartView(parent),
      time_axis_(new QValueAxis),
      left_axis_(new QValueAxis),
      cursor_(new QLineSeries) {
    auto* chart = new QtCharts::QChart;
    chart->setTitle(title);
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(4, 4, 4, 4));
    time_axis_->setTitleText(QStringLiteral("time (s)"));
    time_axis_->setRange(start_s, std::max(end_s, start_s + 1e-3));
    left_axis_->setTitleText(left_label);
    left_axis_->setLabelFormat(QStringLiteral("%.3g"));
    chart->addAxis(time_axis_, Qt::AlignBottom);
    chart->addAxis(left_axis_, Qt::AlignLeft);
    cursor_->setName(QStringLiteral("now"));
    cursor_->setPen(QPen(QColor(220, 50, 50), 1.5));
    chart->addSeries(cursor_);
    cursor_->attachAxis(time_axis_);
    cursor_->attachAxis(left_axis_);
    setChart(chart);
    // The cursor is not data: no legend entry for it.
    for (auto* legend_marker : chart->legend()->markers(cursor_)) {
        legend_marker->setVisible(false);
    }
    setRenderHint(QPainter::Antialiasing);
    setMinimumHeight(180);
}

void ReviewChart::addSeries(const PlotSeries& data, const QColor& colour, Axis axis,
                            const QString& label) {
    auto* line = new QLineSeries;
    QString name = QString::fromStdString(data.name);
    if (!data.unit.empty()) {
        name += QStringLiteral(" (%1)").arg(QString::fromStdString(data.unit));
    }
    line->setName(label.isEmpty() ? name : label);
    line->setPen(QPen(colour, 1.2));
    QVector<QPointF> points;
    points.reserve(static_cast<int>(data.t_s.size()));
    for (std::size_t i = 0; i < data.t_s.size(); ++i) {
        points.append(QPointF(data.t_s[i], data.value[i]));
    }
    line->replace(points);
    chart()->addSeries(line);
    line->attachAxis(time_axis_);
    line->attachAxis(axis == Axis::Left ? left_axis_ : right_axis_);
    series_.emplace_back(line, axis);
    fitAxis(axis);
    setCursor(cursor_t_s_);
}

void ReviewChart::setRightAxis(const QString& label) {
    if (right_axis_ == nullptr) {
        right_axis_ = new QValueAxis;
        right_axis_->setLabelFormat(QStringLiteral("%.3g"));
        chart()->addAxis(right_axis_, Qt::AlignRight);
    }
    right_axis_->setTitleText(label);
}

void ReviewChart::setFixedRange(Axis axis, double low, double high) {
    QValueAxis* target = axis == Axis::Left ? left_axis_ : right_axis_;
    if (target != nullptr) {
        target->setRange(low, high);
        (axis == Axis::Left ? left_fixed_ : right_fixed_) = true;
        setCursor(cursor_t_s_);
    }
}

void ReviewChart::fitAxis(Axis axis) {
    if ((axis == Axis::Left && left_fixed_) || (axis == Axis::Right && right_fixed_)) {
        return;
    }
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const auto& [line, side] : series_) {
        if (side != axis) {
            continue;
        }
        for (const QPointF& p : line->pointsVector()) {
            lo = any ? std::min(lo, p.y()) : p.y();
            hi = any ? std::max(hi, p.y()) : p.y();
            any = true;
        }
    }
    // A flat signal still gets a readable range around its value.
    const double pad =
        std::max({1e-3, 0.05 * (hi - lo), 0.05 * std::max(std::abs(lo), std::abs(hi))});
    QValueAxis* target = axis == Axis::Left ? left_axis_ : right_axis_;
    if (target != nullptr) {
        target->setRange(lo - pad, hi + pad);
    }
}

void ReviewChart::addMarkers(const std::vector<double>& times_s) {
    for (const double t : times_s) {
        auto* marker = new QLineSeries;
        marker->setPen(QPen(QColor(120, 120, 120), 1.0, Qt::DashLine));
        marker->append(t, left_axis_->min());
        marker->append(t, left_axis_->max());
        chart()->addSeries(marker);
        marker->attachAxis(time_axis_);
        marker->attachAxis(left_axis_);
        ++markers_;
    }
    // Markers are not data: keep them out of the legend.
    const auto markers = chart()->legend()->markers();
    for (auto* legend_marker : markers) {
        if (legend_marker->label().isEmpty()) {
            legend_marker->setVisible(false);
        }
    }
}

void ReviewChart::setCursor(double t_s) {
    cursor_t_s_ = t_s;
    cursor_->replace(QVector<QPointF>{{t_s, left_axis_->min()}, {t_s, left_axis_->max()}});
}

}  // namespace needlesteer::review
