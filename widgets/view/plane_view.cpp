#include "widgets/view/plane_view.h"

#include <algorithm>

#include <QPainter>

namespace needlesteer::widgets {

PlaneView::PlaneView(ScenarioDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
    registerCoreMetaTypes();
    qRegisterMetaType<PlaneTool>("needlesteer::widgets::PlaneTool");
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(320, 240);
    context_.document = document_;
    context_.transform = &transform_;
    context_.overlays = &overlays_;
    for (const PlaneTool kind : kPlaneTools) {
        tools_[static_cast<std::size_t>(kind)] = makeTool(kind);
    }
    middle_pan_ = makeTool(PlaneTool::Pan);
    tool_ = tools_[static_cast<std::size_t>(PlaneTool::Select)].get();
    frame_timer_.setInterval(kRepaintIntervalMs);
    connect(&frame_timer_, &QTimer::timeout, this, &PlaneView::onFrameTimer);
    connect(document_, &ScenarioDocument::changed, this, [this](ScenarioPart part) {
        ++scenario_revision_;
        if (part == ScenarioPart::Whole) {
            cancelGesture();
            clearSelection();
            fitted_ = false;
            if (isVisible()) {
                fitToScene();
            }
        } else {
            tool_->documentChanged();
        }
        const int n = static_cast<int>(document_->scenario().obstacles.size());
        if (context_.selection.kind == PlaneSelection::Kind::Obstacle &&
            context_.selection.index >= n) {
            clearSelection();
        }
        update();
    });
    setTool(PlaneTool::Select);
}

std::unique_ptr<ClickTool> PlaneView::makeTool(PlaneTool kind) {
    std::unique_ptr<ClickTool> tool = makeClickTool(kind, context_);
    connect(tool.get(), &ClickTool::refused, this, &PlaneView::editRefused);
    connect(tool.get(), &ClickTool::tipCorrected, this, &PlaneView::tipCorrected);
    return tool;
}

void PlaneView::setTool(PlaneTool tool) {
    const bool changed = tool != tool_->kind();
    cancelGesture();
    tool_ = tools_[static_cast<std::size_t>(tool)].get();
    if (tool != PlaneTool::Select) {
        clearSelection();
    }
    showToolCursor();
    emit hintChanged(tool_->hint());
    if (changed) {
        emit toolChanged(tool);
    }
    update();
}

void PlaneView::cancelGesture() {
    middle_pan_->cancel();
    tool_->cancel();
    ++scenario_revision_;
    showToolCursor();
    update();
}

bool PlaneView::gestureInProgress() const {
    return middle_pan_->dragging() || tool_->inProgress();
}

void PlaneView::clearSelection() {
    context_.selection = PlaneSelection{};
    update();
}

void PlaneView::setCameraFrame(const QImage& rectified, double px_per_mm) {
    camera_frame_ = rectified;
    camera_px_per_mm_ = px_per_mm > 0.0 ? px_per_mm : 1.0;
    requestRepaint();
}

void PlaneView::clearCameraFrame() {
    camera_frame_ = QImage();
    requestRepaint();
}

void PlaneView::setCurrentPlan(const Polyline& path, bool reaches_target) {
    overlays_.current_path = path;
    overlays_.current_path_reaches_target = reaches_target;
    ++plans_revision_;
    requestRepaint();
}

void PlaneView::setEarlierPlans(const std::vector<Polyline>& paths) {
    overlays_.earlier_paths = paths;
    ++plans_revision_;
    requestRepaint();
}

void PlaneView::setTree(const std::vector<TreeEdge>& tree) {
    overlays_.tree = tree;
    ++plans_revision_;
    requestRepaint();
}

void PlaneView::setShowTree(bool show) {
    show_tree_ = show;
    requestRepaint();
}

void PlaneView::setPredictedTip(const std::optional<Configuration>& tip) {
    overlays_.predicted_tip = tip;
    requestRepaint();
}

void PlaneView::setMeasuredTip(const std::optional<Configuration>& tip, bool tracked) {
    overlays_.measured_tip = tip;
    overlays_.measured_tip_tracked = tracked;
    requestRepaint();
}

void PlaneView::setTrackerRegion(const std::optional<Eigen::AlignedBox2d>& region_mm) {
    const auto& shown = overlays_.tracker_region;
    if (shown.has_value() == region_mm.has_value() &&
        (!region_mm || (shown->min() == region_mm->min() && shown->max() == region_mm->max()))) {
        return;  // the same box: no repaint
    }
    overlays_.tracker_region = region_mm;
    requestRepaint();
}

void PlaneView::setNeedleTrace(const Polyline& trace) {
    overlays_.needle_trace = trace;
    requestRepaint();
}

void PlaneView::clearOverlays() {
    overlays_ = PlaneOverlays{};
    ++plans_revision_;
    requestRepaint();
}

void PlaneView::requestRepaint() {
    dirty_ = true;
    if (!frame_timer_.isActive()) {
        frame_timer_.start();
    }
}

void PlaneView::onFrameTimer() {
    if (!dirty_) {
        frame_timer_.stop();  // idle: no timer wake-ups until new data arrives
        return;
    }
    dirty_ = false;
    update();
}

const Scenario& PlaneView::shownScenario() const {
    const Scenario* preview = tool_->preview();
    return preview != nullptr ? *preview : document_->scenario();
}

QRectF PlaneView::sceneBounds() const {
    const Scenario& s = document_->scenario();
    QRectF bounds;
    for (const auto& v : s.workspace.polygon.vertices) {
        bounds = bounds.united(QRectF(QPointF(v.x(), v.y()), QSizeF(1e-6, 1e-6)));
    }
    const auto add = [&bounds](const Eigen::Vector2d& p) {
        bounds = bounds.united(QRectF(QPointF(p.x(), p.y()), QSizeF(1e-6, 1e-6)));
    };
    add(s.entry.position);
    add(s.target.position);
    if (bounds.width() < 10.0 || bounds.height() < 10.0) {
        bounds = bounds.adjusted(-20, -20, 20, 20);
    }
    return bounds.adjusted(-8, -8, 8, 8);  // the phantom slab around the workspace
}

void PlaneView::fitToScene() {
    transform_.fit(sceneBounds(), QSizeF(size()), 24.0);
    fitted_ = true;
    update();
}

void PlaneView::zoomBy(double factor) {
    transform_.zoomAround(QPointF(width() / 2.0, height() / 2.0), factor);
    update();
}

QPoint PlaneView::widgetPoint(const Eigen::Vector2d& mm) const {
    return transform_.toWidget(mm).toPoint();
}

void PlaneView::render(QPainter& painter, const QSize& size) const {
    PlaneScene scene;
    scene.scenario = &shownScenario();
    scene.geometry = &layers_.geometry(transform_, size, *scene.scenario, scenario_revision_);
    scene.overlays = &overlays_;
    scene.camera_frame = camera_frame_.isNull() ? nullptr : &camera_frame_;
    scene.camera_px_per_mm = camera_px_per_mm_;
    scene.show_tree = show_tree_;
    scene.selection = context_.selection;
    scene.gesture = tool_->gesture();
    scene.hint = tool_->hint();
    scene.cursor_mm = cursor_mm_;
    paintPlaneBackground(painter, transform_, size, scene);
    const qreal dpr = painter.device() != nullptr ? painter.device()->devicePixelRatioF() : 1.0;
    painter.drawImage(QPointF(0.0, 0.0),
                      layers_.sceneLayer(transform_, size, scene, scenario_revision_,
                                         plans_revision_, dpr, painter.font()));
    paintPlaneLiveLayer(painter, transform_, size, scene);
}

void PlaneView::paintEvent(QPaintEvent*) {
    QElapsedTimer timer;
    timer.start();
    QPainter painter(this);
    render(painter, size());
    paint_ms_[static_cast<std::size_t>(paint_count_ % kPaintWindow)] =
        static_cast<double>(timer.nsecsElapsed()) * 1e-6;
    ++paint_count_;
}

double PlaneView::medianPaintMs() const {
    const auto n = static_cast<std::size_t>(std::min(paint_count_, kPaintWindow));
    if (n == 0) {
        return 0.0;
    }
    std::array<double, kPaintWindow> sorted = paint_ms_;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2),
                     sorted.begin() + static_cast<std::ptrdiff_t>(n));
    return sorted[n / 2];
}

void PlaneView::resizeEvent(QResizeEvent*) {
    if (!fitted_) {
        fitToScene();
    }
}

void PlaneView::showEvent(QShowEvent*) {
    if (!fitted_) {
        fitToScene();
    }
}

}  // namespace needlesteer::widgets
