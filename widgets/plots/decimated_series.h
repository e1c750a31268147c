#pragma once

#include <cstdint>
#include <vector>

#include <QPointF>

namespace needlesteer::widgets {

// A time series decimated for drawing: samples arriving at the control rate (1 kHz) are
// gathered into time buckets and each bucket keeps only its minimum and maximum, so spikes
// and the square wave of omega (Fig. 9) survive while the drawn point count stays bounded.
// When the history outgrows `max_points`, the bucket width doubles and the buckets are
// merged pairwise: the whole history is rewritten only then (log2 times over a run), and
// between rewrites a plot appends the new points only.
class DecimatedSeries {
  public:
    // 800 points (400 min/max buckets) is about two per pixel of a docked plot: Qt Charts
    // strokes every point of a series on each repaint, so more only costs time (at 3000,
    // six series stalled the GUI for seconds at 10x simulated time).
    explicit DecimatedSeries(double bucket_s = 0.02, int max_points = 800);

    // Samples must come in non-decreasing time; an older one is ignored.
    void add(double t_s, double value);
    void clear();

    // Completed buckets as points (two per bucket, in time order).
    const std::vector<QPointF>& points() const { return points_; }
    // Changes whenever points() was rewritten rather than appended to.
    std::uint64_t revision() const { return revision_; }
    double bucketSeconds() const { return bucket_s_; }
    // Range of every value ever added (for the axes); false when empty.
    bool valueRange(double& low, double& high) const;
    double lastTime() const { return last_t_; }

  private:
    struct Bucket {
        double t_min = 0.0, v_min = 0.0;
        double t_max = 0.0, v_max = 0.0;
    };
    void closeBucket();
    void appendPoints(const Bucket& b);
    void coarsen();

    double bucket_s_;
    double initial_bucket_s_;
    int max_points_;
    std::vector<Bucket> buckets_;
    std::vector<QPointF> points_;
    std::uint64_t revision_ = 0;
    bool open_ = false;
    double open_start_ = 0.0;
    Bucket current_;
    double last_t_ = 0.0;
    bool has_range_ = false;
    double low_ = 0.0, high_ = 0.0;
};

}  // namespace needlesteer::widgets
