#pragma once

#include <array>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include "core/scenario/scenario.h"
#include "widgets/common/core_metatypes.h"
#include "widgets/common/scenario_document.h"
#include "widgets/view/click_tool.h"
#include "widgets/view/plane_layer_cache.h"
#include "widgets/view/plane_overlays.h"
#include "widgets/view/plane_painter.h"
#include "widgets/view/plane_tool.h"
#include "widgets/view/tool_context.h"
#include "widgets/view/view_transform.h"

namespace needlesteer::widgets {

// The central view of the console: the rectified camera frame in plane millimetres with
// the scenario and the live overlays drawn over it. Its mouse and keyboard go to the active
// click tool (click_tool.h), which edits the scenario through the document's undo stack or
// corrects the tip; the view draws what the tool previews.
//
// Data setters only store and mark the view dirty; a 30 Hz timer repaints, so telemetry
// or frames arriving at any rate never cost more than 30 paints a second. Operator input
// repaints at once.
class PlaneView : public QWidget {
    Q_OBJECT

  public:
    static constexpr int kRepaintIntervalMs = 33;  // at most ~30 Hz from data

    explicit PlaneView(ScenarioDocument* document, QWidget* parent = nullptr);

    // Tools.
    void setTool(PlaneTool tool);
    PlaneTool tool() const { return tool_->kind(); }
    void setSnapping(bool on) { context_.snapping.on = on; }
    bool snapping() const { return context_.snapping.on; }
    void setGridStepMm(double step_mm) {
        context_.snapping.grid_step_mm = step_mm > 0.0 ? step_mm : 1.0;
    }
    // During an insertion the entry cannot move: the Select tool leaves it alone.
    void setEntryLocked(bool locked) { context_.entry_locked = locked; }
    bool entryLocked() const { return context_.entry_locked; }
    // Abandons a drawing or drag in progress (the console's Stop also calls it).
    void cancelGesture();
    bool gestureInProgress() const;

    // Camera: a rectified frame whose pixel (0, 0) is plane (0, 0), at `px_per_mm`.
    void setCameraFrame(const QImage& rectified, double px_per_mm);
    void clearCameraFrame();
    bool hasCameraFrame() const { return !camera_frame_.isNull(); }

    // Overlays (plane mm).
    void setCurrentPlan(const Polyline& path, bool reaches_target);
    void setEarlierPlans(const std::vector<Polyline>& paths);
    void setTree(const std::vector<TreeEdge>& tree);
    void setShowTree(bool show);
    bool showTree() const { return show_tree_; }
    void setPredictedTip(const std::optional<Configuration>& tip);
    void setMeasuredTip(const std::optional<Configuration>& tip, bool tracked);
    void setTrackerRegion(const std::optional<Eigen::AlignedBox2d>& region_mm);
    void setNeedleTrace(const Polyline& trace);
    void clearOverlays();
    const PlaneOverlays& overlays() const { return overlays_; }

    // View.
    void fitToScene();
    void zoomBy(double factor);
    const ViewTransform& viewTransform() const { return transform_; }
    QPoint widgetPoint(const Eigen::Vector2d& mm) const;
    PlaneSelection selection() const { return context_.selection; }
    void clearSelection();

    // Draws the current frame into any painter (screenshots, the render benchmark).
    void render(QPainter& painter, const QSize& size) const;
    // Paints so far and the median duration of the last kPaintWindow paints (diagnostics
    // panel; one paint alone is too noisy to judge by). 0 before the first paint.
    static constexpr int kPaintWindow = 64;
    int paintCount() const { return paint_count_; }
    double medianPaintMs() const;

  signals:
    // The operator gave the tip's position and orientation (tip correction tool).
    void tipCorrected(const needlesteer::Configuration& tip);
    void toolChanged(needlesteer::widgets::PlaneTool tool);
    void hintChanged(const QString& hint);
    void editRefused(const QString& why);
    void cursorMoved(double x_mm, double y_mm);
    // Every left press on the view: the active tool, what the press started ("move
    // obstacle", "add corner", "pan"...) and where (plane mm). The console records it.
    void clicked(needlesteer::widgets::PlaneTool tool, const QString& action, double x_mm,
                 double y_mm);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    std::unique_ptr<ClickTool> makeTool(PlaneTool kind);  // connected to the view's signals
    // The tool that takes the mouse now: the middle-button pan while it lasts.
    ClickTool& mouseTool() const;
    // After an event went to a tool: the new preview (`was_previewing`: the tool had one
    // before), its cursor and a repaint.
    void showToolEvent(bool was_previewing);
    void showToolCursor();
    const Scenario& shownScenario() const;
    void requestRepaint();
    void onFrameTimer();
    QRectF sceneBounds() const;

    ScenarioDocument* document_;
    ViewTransform transform_;
    PlaneOverlays overlays_;
    ToolContext context_;  // what the tools work on: the above, the selection, snapping
    std::array<std::unique_ptr<ClickTool>, kPlaneTools.size()> tools_;  // one per PlaneTool
    ClickTool* tool_ = nullptr;                                         // the active one
    std::unique_ptr<ClickTool> middle_pan_;  // the middle button pans in every tool
    bool fitted_ = false;

    QImage camera_frame_;
    double camera_px_per_mm_ = 1.0;
    bool show_tree_ = false;
    std::optional<Eigen::Vector2d> cursor_mm_;

    // Counted for the layer cache (plane_layer_cache.h).
    std::uint64_t scenario_revision_ = 0;  // bumped on every document change and preview
    std::uint64_t plans_revision_ = 0;     // bumped when a plan, the tree or its display changes
    mutable PlaneLayerCache layers_;

    QTimer frame_timer_;
    bool dirty_ = false;
    int paint_count_ = 0;
    std::array<double, kPaintWindow> paint_ms_{};  // ring, indexed by paint_count_
};

}  // namespace needlesteer::widgets
