#pragma once

#include <optional>

#include <QWidget>

#include "app/console/telemetry_digest.h"
#include "core/control/telemetry.h"
#include "core/procedure/run_state.h"

class QLabel;
class QGridLayout;

namespace needlesteer::console {

// The procedure at a glance (side panel): run phase in words, the duty-cycle state of
// Fig. 5, insertion depth, DC reference, omega, nu, distance to target, replans and tip
// updates so far, and the control loop's rate and jitter.
class ProcedurePanel : public QWidget {
    Q_OBJECT

  public:
    explicit ProcedurePanel(QWidget* parent = nullptr);

    void setPhase(RunPhase phase, const QString& detail);
    void setTelemetry(const TelemetrySample& sample, double max_depth_mm);
    void setDistanceToTarget(std::optional<double> distance_mm);
    void setCounts(int replans, int tip_updates);
    // The natural curvature the plans use: identified, or scaled by tracking's fitted ratio.
    void setCurvature(double identified_per_mm, double ratio);
    void setLoopStatistics(const TelemetryLoopStats& stats, double nominal_rate_hz);
    void setPlanSummary(const QString& summary);
    void setDiagnostics(double render_ms, double gui_latency_p99_ms);
    // The link to a remote controller: "connected, 0.4 ms", "down: ..."; in-process: said so.
    void setLink(const QString& text);
    void setSlicer(const QString& text);  // the 3D Slicer server's address and clients
    void clearTelemetry();
    // The camera: which source and calibration, its measured rate and the time to rectify
    // and track a frame, and what the tracker is doing.
    void setCamera(const QString& source);
    void setCameraRate(double fps, double processing_ms);
    void setTracking(const QString& state);

    // The text shown for a value (tests read what the operator reads).
    QString valueText(const QString& name) const;

  private:
    QLabel* addRow(QGridLayout* grid, const QString& name, const QString& caption);

    QLabel* phase_ = nullptr;
    QLabel* detail_ = nullptr;
};

}  // namespace needlesteer::console
