#include "widgets/plots/strip_chart.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsLayout>
#include <QtCharts/QChart>
#include <QtCharts/QLegendMarker>

namespace needlesteer::widgets {

using namespace QtCharts;

namespace {

const QColor kBackground(0x22, 0x26, 0x2c);
const QColor kPlotArea(0x1b, 0x1e, 0x23);
const QColor kText(0xb0, 0xbe, 0xc5);
const QColor kGrid(0x37, 0x3d, 0x45);
const QColor kMarker(0xe0, 0x40, 0xfb);

void styleAxis(QValueAxis* axis) {
    QFont font = axis->labelsFont();
    font.setPointSizeF(7.5);
    axis->setLabelsFont(font);
    axis->setLabelsColor(kText);
    axis->setGridLineColor(kGrid);
    axis->setLinePenColor(kGrid);
    axis->setTitleBrush(kText);
    QFont title = axis->titleFont();
    title.setPointSizeF(7.5);
    title.setBold(false);
    axis->setTitleFont(title);
}

}  // namespace

StripChart::StripChart(const QString& title, const QString& left_label, QWidget* parent)
    : QChartView(parent) {
    auto* chart = new QChart();
    chart->setBackgroundBrush(kBackground);
    chart->setPlotAreaBackgroundBrush(kPlotArea);
    chart->setPlotAreaBackgroundVisible(true);
    chart->setTitle(title);
    chart->setTitleBrush(kText);
    QFont title_font = chart->titleFont();
    title_font.setPointSizeF(8.5);
    title_font.setBold(true);
    chart->setTitleFont(title_font);
    chart->setMargins(QMargins(2, 2, 2, 2));
    chart->layout()->setContentsMargins(0, 0, 0, 0);
    chart->setBackgroundRoundness(0);
    chart->legend()->setLabelColor(kText);
    chart->legend()->setAlignment(Qt::AlignTop);
    QFont legend_font = chart->legend()->font();
    legend_font.setPointSizeF(7.5);
    chart->legend()->setFont(legend_font);
    chart->setAnimationOptions(QChart::NoAnimation);  // animations would redraw every frame

    time_axis_ = new QValueAxis(chart);
    time_axis_->setRange(0.0, 10.0);
    time_axis_->setLabelFormat(QStringLiteral("%.0f"));
    time_axis_->setTitleText(tr("time (s)"));
    styleAxis(time_axis_);
    chart->addAxis(time_axis_, Qt::AlignBottom);

    left_.axis = new QValueAxis(chart);
    left_.axis->setTitleText(left_label);
    left_.axis->setRange(-1.0, 1.0);
    // Three ticks: a short strip has room for three readable labels, not five elided ones.
    left_.axis->setTickCount(3);
    left_.axis->setLabelFormat(QStringLiteral("%.2g"));
    styleAxis(left_.axis);
    chart->addAxis(left_.axis, Qt::AlignLeft);

    setChart(chart);
    // Thin, aliased lines: thousands of points per series stay cheap for the raster engine
    // (antialiased wide lines cost several times more per frame).
    setRenderHint(QPainter::Antialiasing, false);
    setBackgroundBrush(kBackground);
    setMinimumHeight(110);
}

void StripChart::setRightAxis(const QString& label) {
    if (right_.axis == nullptr) {
        right_.axis = new QValueAxis(chart());
        styleAxis(right_.axis);
        right_.axis->setRange(-1.0, 1.0);
        right_.axis->setTickCount(3);
        right_.axis->setLabelFormat(QStringLiteral("%.3g"));
        chart()->addAxis(right_.axis, Qt::AlignRight);
    }
    right_.axis->setTitleText(label);
}

int StripChart::addSeries(const QString& name, const QColor& colour, Axis axis) {
    if (axis == Axis::Right && right_.axis == nullptr) {
        setRightAxis(QString());
    }
    Line line;
    line.series = new QLineSeries(chart());
    line.series->setName(name);
    QPen pen(colour, 1.0);
    pen.setCosmetic(true);
    line.series->setPen(pen);
    line.series->setUseOpenGL(false);
    line.axis = axis;
    chart()->addSeries(line.series);
    line.series->attachAxis(time_axis_);
    line.series->attachAxis(axisState(axis).axis);
    line.shown_revision = line.data.revision();
    lines_.push_back(std::move(line));
    return static_cast<int>(lines_.size()) - 1;
}

void StripChart::setFixedRange(Axis axis, double low, double high) {
    AxisState& state = axisState(axis);
    if (state.axis == nullptr) {
        setRightAxis(QString());
    }
    state.fixed = true;
    state.axis->setRange(low, high);
}

void StripChart::setTimeAxisText(bool labels, bool title) {
    time_axis_->setLabelsVisible(labels);
    time_axis_->setTitleVisible(title);
}

void StripChart::setLabelFormat(Axis axis, const QString& format) {
    if (QValueAxis* a = axisState(axis).axis) {
        a->setLabelFormat(format);
    }
}

void StripChart::setMinimumSpan(Axis axis, double span) {
    axisState(axis).min_span = span;
}

void StripChart::add(int series, double t_s, double value) {
    if (series < 0 || series >= static_cast<int>(lines_.size())) {
        return;
    }
    lines_[static_cast<std::size_t>(series)].data.add(t_s, value);
    last_t_ = std::max(last_t_, t_s);
}

void StripChart::placeMarker(const Marker& marker) {
    const double low = left_.axis->min();
    const double high = left_.axis->max();
    marker.line->replace(QList<QPointF>{{marker.t_s, low}, {marker.t_s, high}});
}

void StripChart::addMarker(double t_s, const QString& label) {
    Marker marker;
    marker.t_s = t_s;
    marker.line = new QLineSeries(chart());
    marker.line->setName(label);
    marker.line->setPen(QPen(kMarker, 1.6, Qt::DashLine));
    chart()->addSeries(marker.line);
    marker.line->attachAxis(time_axis_);
    marker.line->attachAxis(left_.axis);
    // One legend entry for all markers.
    const auto legend = chart()->legend()->markers(marker.line);
    for (QLegendMarker* m : legend) {
        m->setVisible(markers_.empty());
    }
    placeMarker(marker);
    markers_.push_back(marker);
}

void StripChart::updateValueAxis(Axis axis) {
    AxisState& state = axisState(axis);
    if (state.axis == nullptr || state.fixed) {
        return;
    }
    bool any = false;
    double low = 0.0;  // always show 0: errors are read against it
    double high = 0.0;
    for (const Line& line : lines_) {
        double l = 0.0;
        double h = 0.0;
        if (line.axis == axis && line.data.valueRange(l, h)) {
            low = std::min(low, l);
            high = std::max(high, h);
            any = true;
        }
    }
    if (!any) {
        return;
    }
    const double span = std::max(high - low, state.min_span);
    const double mid = (high + low) / 2.0;
    const double new_low = std::min(low, mid - span / 2.0) - 0.08 * span;
    const double new_high = std::max(high, mid + span / 2.0) + 0.08 * span;
    if (new_low != state.axis->min() || new_high != state.axis->max()) {
        state.axis->setRange(new_low, new_high);
    }
}

void StripChart::refresh() {
    for (Line& line : lines_) {
        const auto& points = line.data.points();
        if (line.shown_revision != line.data.revision()) {
            // The history was coarsened: the one full rewrite (rare, see DecimatedSeries).
            line.series->replace(QVector<QPointF>(points.begin(), points.end()));
            line.shown = static_cast<int>(points.size());
            line.shown_revision = line.data.revision();
        } else if (line.shown < static_cast<int>(points.size())) {
            line.series->append(QList<QPointF>(points.begin() + line.shown, points.end()));
            line.shown = static_cast<int>(points.size());
        }
    }
    // The time axis grows in steps, not every frame.
    if (last_t_ > time_axis_->max() * 0.98) {
        time_axis_->setRange(0.0, std::max(10.0, last_t_ * 1.25));
    }
    const double old_low = left_.axis->min();
    const double old_high = left_.axis->max();
    updateValueAxis(Axis::Left);
    updateValueAxis(Axis::Right);
    if (old_low != left_.axis->min() || old_high != left_.axis->max()) {
        for (const Marker& m : markers_) {
            placeMarker(m);
        }
    }
}

void StripChart::clear() {
    for (Line& line : lines_) {
        line.data.clear();
        line.series->clear();
        line.shown = 0;
        line.shown_revision = line.data.revision();
    }
    for (Marker& m : markers_) {
        chart()->removeSeries(m.line);
        delete m.line;
    }
    markers_.clear();
    last_t_ = 0.0;
    time_axis_->setRange(0.0, 10.0);
}

int StripChart::drawnPointCount(int series) const {
    if (series < 0 || series >= static_cast<int>(lines_.size())) {
        return 0;
    }
    return lines_[static_cast<std::size_t>(series)].series->count();
}

}  // namespace needlesteer::widgets
