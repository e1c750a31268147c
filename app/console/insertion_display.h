#pragma once

#include <cstdint>
#include <vector>

#include <QObject>
#include <QTimer>

#include "core/control/telemetry.h"

namespace needlesteer {
struct RigConfig;
}
namespace needlesteer::widgets {
class DutyCyclePlot;
class InsertionErrorPlots;
class PlaneView;
class ScenarioDocument;
}  // namespace needlesteer::widgets

namespace needlesteer::console {

class CameraPipeline;
class EventLoopProbe;
class ProcedureController;
class ProcedurePanel;
class SlicerPublisher;

// What the console shows of the procedure: the plan in force, the earlier plans and the RRT
// tree on the view; the model tip and its trace while the needle moves; the plots and the
// panel's numbers. The view repaints at up to 30 Hz on this class's own timer; plots and
// numbers at 10 Hz, as fast as an operator reads them and a third of the drawing cost.
class InsertionDisplay : public QObject {
    Q_OBJECT

  public:
    struct Parts {
        const ProcedureController* procedure;
        const widgets::ScenarioDocument* document;
        const RigConfig* config;
        widgets::PlaneView* view;
        ProcedurePanel* panel;
        widgets::DutyCyclePlot* dc_plot;
        widgets::InsertionErrorPlots* error_plots;
        CameraPipeline* camera;
        SlicerPublisher* slicer;
        const EventLoopProbe* probe;
    };
    InsertionDisplay(Parts parts, QObject* parent);

    void onPlanChanged();
    void onTelemetry(const std::vector<TelemetrySample>& batch);
    // A new insertion: fresh plots.
    void clearPlots();

  private:
    void onFrame();

    Parts p_;
    QTimer frame_timer_;
    bool plots_dirty_ = false;
    std::uint64_t frame_count_ = 0;
};

}  // namespace needlesteer::console
