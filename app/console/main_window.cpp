#include "app/console/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "app/console/operator_journal.h"
#include "core/common/version.h"
#include "core/session/event_payloads.h"

namespace needlesteer::console {

MainWindow::MainWindow(QWidget* parent)
    : MainWindow(composeConsole(defaultRigConfig(), QString()), parent) {}

MainWindow::MainWindow(ConsoleParts parts, QWidget* parent)
    : QMainWindow(parent), parts_(std::move(parts)) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(QIcon(QStringLiteral(":/icons/needlesteer.svg")));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    procedure_ =
        new ProcedureController(&document_, std::move(parts_.planner), parts_.rig_factory, this);
    probe_ = new EventLoopProbe(this);
    buildView();
    buildDocks();
    buildActions();
    buildCamera();
    buildMenus();
    buildToolBars();
    connectProcedure();

    rig_label_ = new QLabel(parts_.rig_summary, this);
    tool_label_ = new QLabel(this);
    cursor_label_ = new QLabel(this);
    cursor_label_->setMinimumWidth(150);
    statusBar()->addPermanentWidget(tool_label_);
    statusBar()->addPermanentWidget(cursor_label_);
    statusBar()->addPermanentWidget(rig_label_);

    frame_timer_.setInterval(widgets::PlaneView::kRepaintIntervalMs);
    connect(&frame_timer_, &QTimer::timeout, this, &MainWindow::onFrame);
    frame_timer_.start();

    connect(&document_, &widgets::ScenarioDocument::changed, this, [this] { updateTitle(); });
    connect(document_.undoStack(), &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    log_->log(LogLevel::Info, tr("needlesteer %1 on %2.").arg(kVersion, parts_.rig_summary));
    if (parts_.config_path.isEmpty()) {
        log_->log(LogLevel::Info, tr("Rig configuration: the built-in default (Settings > Rig "
                                     "configuration to change it)."));
    } else {
        log_->log(LogLevel::Info, tr("Rig configuration: %1.").arg(parts_.config_path));
    }
    for (const QString& warning : parts_.warnings) {
        log_->log(LogLevel::Warning, warning);
    }
    procedure_->setCameraStallPolicy(parts_.config->camera.stall_policy);
    connectControllerLink();
    buildSlicer();
    loadDefaultScenario();  // opens the camera on the example's phantom
    restoreLayout();
    updateRunControls();
    onPhaseChanged(procedure_->phase(),
                   tr("Mark the workspace, obstacles, entry and target, then press Plan."));
}

MainWindow::~MainWindow() = default;

void MainWindow::buildView() {
    auto* centre = new QWidget(this);
    auto* layout = new QVBoxLayout(centre);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    banner_ = new NoticeBanner(centre);
    view_ = new widgets::PlaneView(&document_, centre);
    view_->setObjectName(QStringLiteral("planeView"));
    layout->addWidget(banner_);
    layout->addWidget(view_, 1);
    setCentralWidget(centre);

    connect(view_, &widgets::PlaneView::editRefused, this, [this](const QString& why) {
        statusBar()->showMessage(why, 8000);
        log_->log(LogLevel::Warning, why);
    });
    connect(view_, &widgets::PlaneView::hintChanged, this,
            [this](const QString& hint) { statusBar()->showMessage(hint, 6000); });
    connect(view_, &widgets::PlaneView::cursorMoved, this, [this](double x, double y) {
        cursor_label_->setText(tr("x %1  y %2 mm").arg(x, 0, 'f', 1).arg(y, 0, 'f', 1));
    });
    connect(view_, &widgets::PlaneView::tipCorrected, procedure_, &ProcedureController::correctTip);
}

void MainWindow::buildDocks() {
    panel_ = new ProcedurePanel(this);
    auto* procedure_dock = new QDockWidget(tr("Procedure"), this);
    procedure_dock->setObjectName(QStringLiteral("procedureDock"));
    procedure_dock->setWidget(panel_);
    procedure_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::RightDockWidgetArea, procedure_dock);

    error_plots_ = new widgets::InsertionErrorPlots(this);
    auto* errors_dock = new QDockWidget(tr("Insertion control errors"), this);
    errors_dock->setObjectName(QStringLiteral("errorsDock"));
    errors_dock->setWidget(error_plots_);
    addDockWidget(Qt::RightDockWidgetArea, errors_dock);

    dc_plot_ = new widgets::DutyCyclePlot(this);
    dc_plot_->setOmegaRef(parts_.config->duty_cycle.omega_ref_deg_s);
    auto* dc_dock = new QDockWidget(tr("Duty cycle and spin"), this);
    dc_dock->setObjectName(QStringLiteral("dutyCycleDock"));
    dc_dock->setWidget(dc_plot_);
    addDockWidget(Qt::BottomDockWidgetArea, dc_dock);

    log_ = new LogPanel(this);
    auto* log_dock = new QDockWidget(tr("Log"), this);
    log_dock->setObjectName(QStringLiteral("logDock"));
    log_dock->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, log_dock);
    splitDockWidget(dc_dock, log_dock, Qt::Horizontal);
    resizeDocks({procedure_dock, errors_dock}, {300, 420}, Qt::Vertical);
    resizeDocks({dc_dock}, {210}, Qt::Vertical);
    resizeDocks({dc_dock, log_dock}, {700, 500}, Qt::Horizontal);
}

// The link to a remote controller: its state and latency in the panel, and each
// change of state in the log.
void MainWindow::connectControllerLink() {
    if (!parts_.link) {
        panel_->setLink(tr("none (in-process rig)"));
        return;
    }
    panel_->setLink(parts_.link->describe());
    connect(
        parts_.link.get(), &ControllerLink::stateChanged, this,
        [this](link::LinkState state, const QString& description) {
            panel_->setLink(description);
            if (state == link_state_) {
                return;
            }
            link_state_ = state;
            log_->log(
                state == link::LinkState::Connected ? LogLevel::Info : LogLevel::Warning,
                tr("Link to the controller at %1: %2.").arg(parts_.link->address(), description));
        });
}

// Every click, tool edit and log line goes into the session record: into the
// session of the insertion being recorded, or kept for the next one.
void MainWindow::connectSessionRecord() {
    connect(log_, &LogPanel::logged, procedure_, [this](LogLevel level, const QString& text) {
        const char* name = level == LogLevel::Error     ? "error"
                           : level == LogLevel::Warning ? "warning"
                                                        : "info";
        procedure_->noteOperatorEvent(logEvent(0.0, name, text.toStdString()));
    });
    connect(view_, &widgets::PlaneView::clicked, procedure_,
            [this](widgets::PlaneTool tool, const QString& action, double x_mm, double y_mm) {
                procedure_->noteOperatorEvent(
                    toolEvent(0.0, EventKind::Click, widgets::toolName(tool).toStdString(),
                              action.toStdString(), Eigen::Vector2d(x_mm, y_mm)));
            });
    auto* undo = new UndoStackWatcher(document_.undoStack(), this);
    connect(undo, &UndoStackWatcher::changed, procedure_,
            [this](const QString& kind, const QString& text) {
                // An edit is credited to the view's active tool; undo and redo to themselves.
                const QString tool =
                    kind == QLatin1String("edit") ? widgets::toolName(view_->tool()) : kind;
                procedure_->noteOperatorEvent(
                    toolEvent(0.0, EventKind::ToolEdit, tool.toStdString(),
                              (kind + QStringLiteral(": ") + text).toStdString()));
            });
}

void MainWindow::connectProcedure() {
    connect(procedure_, &ProcedureController::phaseChanged, this, &MainWindow::onPhaseChanged);
    connect(procedure_, &ProcedureController::planChanged, this, &MainWindow::onPlanChanged);
    connect(procedure_, &ProcedureController::telemetryBatch, this, &MainWindow::onTelemetry);
    connect(procedure_, &ProcedureController::notice, this, &MainWindow::onNotice);
    connect(procedure_, &ProcedureController::noticeCleared, this, [this](const QString& key) {
        if (banner_->currentKey() == key) {
            banner_->dismiss();
        }
    });
    connect(procedure_, &ProcedureController::logMessage, log_, &LogPanel::log);
    connectSessionRecord();
    connect(procedure_, &ProcedureController::tipCorrectionApplied, this,
            [this](double t_s, const Configuration& tip) {
                dc_plot_->addCorrection(t_s);
                view_->setMeasuredTip(tip, false);
            });
}

void MainWindow::onPhaseChanged(RunPhase phase, const QString& detail) {
    updateCameraForPhase(phase);
    if (phase == RunPhase::Inserting && last_phase_ == RunPhase::Planned) {
        // A new insertion: fresh plots, and the tool the operator needs now.
        dc_plot_->clear();
        error_plots_->clear();
        dc_plot_->setOmegaRef(parts_.config->duty_cycle.omega_ref_deg_s);
        view_->setTool(widgets::PlaneTool::TipCorrection);
    }
    if (!procedure_->insertionUnderway() && view_->tool() == widgets::PlaneTool::TipCorrection) {
        view_->setTool(widgets::PlaneTool::Select);
    }
    if (!procedure_->insertionUnderway()) {
        panel_->clearTelemetry();
    }
    last_phase_ = phase;
    panel_->setPhase(phase, detail);
    updateRunControls();
    statusBar()->showMessage(detail, 10000);
}

void MainWindow::onPlanChanged() {
    const auto& plan = procedure_->currentPlan();
    if (plan) {
        view_->setCurrentPlan(samplePath(plan->path), plan->reaches_target);
        std::vector<widgets::TreeEdge> tree;
        tree.reserve(plan->tree.size());
        for (const TreeSegment& s : plan->tree) {
            tree.push_back({s.from, s.to});
        }
        if (!tree.empty() || plan->kind == PlanRequest::Kind::Initial) {
            view_->setTree(tree);
        }
        panel_->setPlanSummary(
            tr("%1 arc(s), %2 mm").arg(plan->path.size()).arg(plan->path_length_mm, 0, 'f', 1));
    } else {
        view_->setCurrentPlan({}, true);
        view_->setTree({});
        panel_->setPlanSummary(tr("none"));
    }
    std::vector<widgets::Polyline> earlier;
    for (const PlanOutcome& p : procedure_->earlierPlans()) {
        earlier.push_back(samplePath(p.path, 1.0));
    }
    view_->setEarlierPlans(earlier);
    panel_->setCounts(procedure_->replans(), procedure_->tipUpdates());
    if (!procedure_->insertionUnderway()) {
        view_->setPredictedTip(std::nullopt);
        view_->setMeasuredTip(std::nullopt, false);
        view_->setNeedleTrace({});
    }
}

void MainWindow::onTelemetry(const std::vector<TelemetrySample>& batch) {
    for (const TelemetrySample& s : batch) {
        dc_plot_->addTelemetry(s);
        error_plots_->addTelemetry(s);
    }
    plots_dirty_ = true;
}

void MainWindow::onFrame() {
    camera_->publishPrior(procedure_->trackingPrior());
    const auto& latest = procedure_->digest().latest();
    const bool live = latest && procedure_->insertionUnderway();
    if (live) {
        view_->setPredictedTip(Configuration{{latest->model_tip_x_mm, latest->model_tip_y_mm},
                                             latest->model_tip_angle_rad});
        view_->setNeedleTrace(procedure_->digest().modelTrace());
        if (slicer_) {
            slicer_->publishTip(Configuration{{latest->model_tip_x_mm, latest->model_tip_y_mm},
                                              latest->model_tip_angle_rad});
        }
    }
    // The view repaints at up to 30 Hz; plots and numbers at 10 Hz, which is as fast as an
    // operator reads them and a third of the drawing cost.
    if (++frame_count_ % 3 != 0) {
        return;
    }
    if (plots_dirty_) {
        dc_plot_->refresh();
        error_plots_->refresh();
        plots_dirty_ = false;
    }
    if (live) {
        panel_->setTelemetry(*latest, document_.scenario().needle.max_depth_mm);
        panel_->setDistanceToTarget(procedure_->distanceToTarget());
        panel_->setLoopStatistics(procedure_->digest().loopStatistics(),
                                  parts_.config->control_loop.rate_hz);
    }
    panel_->setCounts(procedure_->replans(), procedure_->tipUpdates());
    panel_->setCurvature(document_.scenario().needle.kappa_max_per_mm,
                         procedure_->curvatureRatio());
    panel_->setDiagnostics(view_->medianPaintMs(), probe_->latencyP99Ms());
    updateSlicerPanel();
    if (camera_->isOpen()) {
        panel_->setCameraRate(camera_->measuredFps(), camera_->lastProcessingMs());
    }
}

void MainWindow::onNotice(NoticeBanner::Severity severity, const QString& key, const QString& what,
                          const QString& todo) {
    banner_->show(severity, key, what, todo);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (procedure_->phase() == RunPhase::Inserting || procedure_->phase() == RunPhase::Paused) {
        const auto answer =
            QMessageBox::question(this, tr("Insertion underway"),
                                  tr("An insertion is underway. Stop the motion and quit?"),
                                  QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        procedure_->stop();
    }
    if (!maybeDiscardChanges()) {
        event->ignore();
        return;
    }
    saveLayout();
    event->accept();
}

}  // namespace needlesteer::console
