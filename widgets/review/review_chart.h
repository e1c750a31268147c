#pragma once

#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

#include <vector>

#include "core/session/session_replay.h"

// A recorded signal plot of the review (the paper's Figs. 9 and 10): whole decimated series
// drawn once, vertical markers at chosen instants (operator updates), and a cursor line that
// follows the replay clock. Moving the cursor moves two points, never the data.
namespace needlesteer::review {

class ReviewChart : public QtCharts::QChartView {
    Q_OBJECT

  public:
    enum class Axis { Left, Right };

    ReviewChart(const QString& title, const QString& left_label, double start_s, double end_s,
                QWidget* parent = nullptr);

    // `label` names the series in the legend (default: the series' name and unit).
    void addSeries(const PlotSeries& data, const QColor& colour, Axis axis = Axis::Left,
                   const QString& label = {});
    void setRightAxis(const QString& label);
    // A fixed value range instead of one fitted to the data (DC is always in [0, 1]).
    void setFixedRange(Axis axis, double low, double high);
    void addMarkers(const std::vector<double>& times_s);
    void setCursor(double t_s);

    double cursorTime() const { return cursor_t_s_; }
    int seriesCount() const { return static_cast<int>(series_.size()); }
    int markerCount() const { return markers_; }

  private:
    void fitAxis(Axis axis);

    QtCharts::QValueAxis* time_axis_;
    QtCharts::QValueAxis* left_axis_;
    QtCharts::QValueAxis* right_axis_ = nullptr;
    QtCharts::QLineSeries* cursor_;
    std::vector<std::pair<QtCharts::QLineSeries*, Axis>> series_;
    int markers_ = 0;
    bool left_fixed_ = false, right_fixed_ = false;
    double cursor_t_s_ = 0.0;
};

}  // namespace needlesteer::review
