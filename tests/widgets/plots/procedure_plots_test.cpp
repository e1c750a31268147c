#include <cmath>

#include <gtest/gtest.h>

#include "core/common/angles.h"
#include "widgets/plots/procedure_plots.h"

namespace needlesteer::widgets {
namespace {

TelemetrySample sampleAt(double t) {
    TelemetrySample s;
    s.t_s = t;
    s.dc_reference = t < 5.0 ? 0.2 : 0.6;
    s.omega_rad_s = std::fmod(t, 1.0) < 0.5 ? degToRad(360.0) : 0.0;
    s.task_error = {degToRad(0.3), 0.0004, -0.0002, 0.0001};  // 0.3 deg, 0.4 mm, -0.2 mm, 0.1 mm/s
    return s;
}

TEST(DutyCyclePlot, RefreshAppendsOnlyNewPointsAndMarksCorrections) {
    DutyCyclePlot plot;
    for (int i = 0; i < 2000; ++i) {
        plot.addTelemetry(sampleAt(i * 0.001));
    }
    EXPECT_EQ(plot.drawnPointCount(DutyCyclePlot::kDutyCycle), 0);  // nothing drawn before refresh
    plot.refresh();
    const int first = plot.drawnPointCount(DutyCyclePlot::kOmega);
    EXPECT_GT(first, 0);
    EXPECT_LE(first, 2 * 100);  // 2 s in 20 ms buckets, two points each at most
    plot.refresh();
    EXPECT_EQ(plot.drawnPointCount(DutyCyclePlot::kOmega), first);  // no new data, no change
    for (int i = 2000; i < 8000; ++i) {
        plot.addTelemetry(sampleAt(i * 0.001));
    }
    plot.addCorrection(3.2);
    plot.addCorrection(6.5);
    plot.refresh();
    EXPECT_GT(plot.drawnPointCount(DutyCyclePlot::kOmega), first);
    EXPECT_EQ(plot.markerCount(), 2);
    EXPECT_GE(plot.timeAxisMax(), 8.0);
    plot.clear();
    EXPECT_EQ(plot.markerCount(), 0);
    EXPECT_EQ(plot.drawnPointCount(DutyCyclePlot::kDutyCycle), 0);
}

TEST(InsertionErrorPlots, ShowEachErrorInItsDisplayUnit) {
    InsertionErrorPlots plots;
    for (int i = 0; i < 500; ++i) {
        plots.addTelemetry(sampleAt(i * 0.001));
    }
    plots.refresh();
    for (int k = 0; k < 4; ++k) {
        EXPECT_GT(plots.strip(k)->drawnPointCount(0), 0) << "strip " << k;
    }
    // Axes follow the data in display units (deg, mm, mm, mm/s) and always show zero.
    const auto* beta_axis =
        qobject_cast<QtCharts::QValueAxis*>(plots.strip(0)->chart()->axes(Qt::Vertical).front());
    ASSERT_NE(beta_axis, nullptr);
    EXPECT_LE(beta_axis->min(), 0.0);
    EXPECT_GE(beta_axis->max(), 0.3);
    EXPECT_LT(beta_axis->max(), 0.5);
    const auto* y_axis =
        qobject_cast<QtCharts::QValueAxis*>(plots.strip(2)->chart()->axes(Qt::Vertical).front());
    EXPECT_LE(y_axis->min(), -0.2);
    EXPECT_GE(y_axis->max(), 0.0);
}

}  // namespace
}  // namespace needlesteer::widgets
