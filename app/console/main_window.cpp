#include "app/console/main_window.h"

#include <QCloseEvent>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QVBoxLayout>

#include "app/console/console_bars.h"
#include "app/console/console_docks.h"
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
    const ConsoleDocks docks = buildConsoleDocks(*this, *parts_.config);
    panel_ = docks.panel;
    error_plots_ = docks.error_plots;
    dc_plot_ = docks.dc_plot;
    log_ = docks.log;
    logStartup();
    files_ = new ConsoleFiles(this, document_, *log_, *procedure_);
    buildActions();
    buildCamera();
    slicer_ = new SlicerPublisher(parts_.config->slicer.listen, document_, *panel_, *log_, this);
    display_ = new InsertionDisplay({procedure_, &document_, parts_.config.get(), view_, panel_,
                                     dc_plot_, error_plots_, camera_, slicer_, probe_},
                                    this);
    const ConsoleBars bars = buildConsoleBars(
        *this, [this](const QString& name) { return action(name); }, tool_group_);
    files_->setRecentMenu(bars.recent);
    stop_button_ = bars.stop_button;
    connectProcedure();

    rig_label_ = new QLabel(parts_.rig_summary, this);
    tool_label_ = new QLabel(this);
    cursor_label_ = new QLabel(this);
    cursor_label_->setMinimumWidth(150);
    statusBar()->addPermanentWidget(tool_label_);
    statusBar()->addPermanentWidget(cursor_label_);
    statusBar()->addPermanentWidget(rig_label_);

    connect(&document_, &widgets::ScenarioDocument::changed, this, [this] { updateTitle(); });
    connect(document_.undoStack(), &QUndoStack::cleanChanged, this, [this] { updateTitle(); });
    connect(files_, &ConsoleFiles::documentFileChanged, this, &MainWindow::updateTitle);
    connect(files_, &ConsoleFiles::statusMessage, statusBar(), &QStatusBar::showMessage);
    connect(files_, &ConsoleFiles::notice, this, &MainWindow::onNotice);
    procedure_->setCameraStallPolicy(parts_.config->camera.stall_policy);
    connectControllerLink();
    loadDefaultScenario();  // opens the camera on the example's phantom
    restoreLayout();
    updateRunControls();
    onPhaseChanged(procedure_->phase(),
                   tr("Mark the workspace, obstacles, entry and target, then press Plan."));
}

void MainWindow::logStartup() {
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
    connect(procedure_, &ProcedureController::planChanged, display_,
            &InsertionDisplay::onPlanChanged);
    connect(procedure_, &ProcedureController::telemetryBatch, display_,
            &InsertionDisplay::onTelemetry);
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
        display_->clearPlots();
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
    if (!files_->maybeDiscardChanges()) {
        event->ignore();
        return;
    }
    saveLayout();
    event->accept();
}

}  // namespace needlesteer::console
