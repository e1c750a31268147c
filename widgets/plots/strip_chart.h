#pragma once

#include <vector>

#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include "widgets/plots/decimated_series.h"

namespace needlesteer::widgets {

// A live time plot on Qt Charts: samples go into decimated series at any rate; refresh()
// (called by the console's 25-30 Hz timer) appends only the points completed since the
// last refresh, so drawing cost does not grow with the history. Vertical markers flag
// instants such as the operator's tip corrections (the arrows of Fig. 9).
class StripChart : public QtCharts::QChartView {
    Q_OBJECT

  public:
    enum class Axis { Left, Right };

    StripChart(const QString& title, const QString& left_label, QWidget* parent = nullptr);

    int addSeries(const QString& name, const QColor& colour, Axis axis = Axis::Left);
    void setRightAxis(const QString& label);
    // A fixed value range; otherwise the axis follows the data (and always shows 0).
    void setFixedRange(Axis axis, double low, double high);
    // printf-style tick label format of an axis ("%.2g" by default).
    void setLabelFormat(Axis axis, const QString& format);
    // Whether the time axis shows its tick labels and its title; a stack of short strips
    // shows them on the last one only (on each, Qt would elide them to "...").
    void setTimeAxisText(bool labels, bool title);
    void setMinimumSpan(Axis axis, double span);

    void add(int series, double t_s, double value);
    void addMarker(double t_s, const QString& label);
    void refresh();
    void clear();

    // For tests and diagnostics: what is drawn now.
    int drawnPointCount(int series) const;
    int markerCount() const { return static_cast<int>(markers_.size()); }
    double timeAxisMax() const { return time_axis_->max(); }

  private:
    struct Line {
        DecimatedSeries data;
        QtCharts::QLineSeries* series = nullptr;
        Axis axis = Axis::Left;
        int shown = 0;  // points already in `series`
        std::uint64_t shown_revision = 0;
    };
    struct AxisState {
        QtCharts::QValueAxis* axis = nullptr;
        bool fixed = false;
        double min_span = 1e-3;
    };
    struct Marker {
        double t_s = 0.0;
        QtCharts::QLineSeries* line = nullptr;
    };
    AxisState& axisState(Axis axis) { return axis == Axis::Left ? left_ : right_; }
    void updateValueAxis(Axis axis);
    void placeMarker(const Marker& marker);

    QtCharts::QValueAxis* time_axis_ = nullptr;
    AxisState left_;
    AxisState right_;
    std::vector<Line> lines_;
    std::vector<Marker> markers_;
    double last_t_ = 0.0;
};

}  // namespace needlesteer::widgets
