// MainWindow's actions and the run controls' enabled states (the menus and toolbars that show
// them: console_bars.cpp).
#include <QAction>
#include <QLabel>

#include "app/console/main_window.h"
#include "widgets/view/tool_icons.h"

namespace needlesteer::console {

using widgets::PlaneTool;

QAction* MainWindow::makeAction(const QString& name, const QString& text, const QKeySequence& key,
                                const QString& tip) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!key.isEmpty()) {
        a->setShortcut(key);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    } else {
        a->setToolTip(tip);
    }
    a->setStatusTip(tip);
    addAction(a);  // shortcuts work wherever the focus is in the window
    return a;
}

QAction* MainWindow::action(const QString& name) const {
    return findChild<QAction*>(name, Qt::FindDirectChildrenOnly);
}

void MainWindow::buildActions() {
    // Run controls. Stop is on Esc and Space, works in any state and from any window of the
    // console; Start needs a modifier so no stray key starts motion.
    auto* plan = makeAction(QStringLiteral("plan"), tr("Plan"), QKeySequence(tr("Ctrl+P")),
                            tr("Plan a path from the entry to the target (Arc-based RRT)"));
    auto* start = makeAction(QStringLiteral("start"), tr("Start"), QKeySequence(tr("Ctrl+Return")),
                             tr("Start the insertion along the plan"));
    auto* pause = makeAction(QStringLiteral("pause"), tr("Pause"), QKeySequence(tr("P")),
                             tr("Hold the needle where it is; Resume continues"));
    auto* resume = makeAction(QStringLiteral("resume"), tr("Resume"), QKeySequence(tr("Ctrl+R")),
                              tr("Continue the insertion"));
    auto* stop = makeAction(QStringLiteral("stop"), tr("STOP"), QKeySequence(Qt::Key_Escape),
                            tr("Stop all motion now: no insertion, no spin"));
    stop->setShortcuts({QKeySequence(Qt::Key_Escape), QKeySequence(Qt::Key_Space)});
    stop->setShortcutContext(Qt::ApplicationShortcut);
    stop->setToolTip(tr("Stop all motion now: no insertion, no spin (Esc or Space)"));
    auto* reset = makeAction(QStringLiteral("reset"), tr("Reset"), QKeySequence(tr("Ctrl+Shift+R")),
                             tr("End this insertion and start over with the same scenario"));
    connect(plan, &QAction::triggered, procedure_, &ProcedureController::plan);
    connect(start, &QAction::triggered, procedure_, &ProcedureController::start);
    connect(pause, &QAction::triggered, procedure_, &ProcedureController::pause);
    connect(resume, &QAction::triggered, procedure_, &ProcedureController::resume);
    connect(stop, &QAction::triggered, this, [this] {
        procedure_->stop();  // motion first, then the view
        view_->cancelGesture();
    });
    connect(reset, &QAction::triggered, procedure_, &ProcedureController::reset);

    // Files.
    auto* open = makeAction(QStringLiteral("open"), tr("&Open scenario…"), QKeySequence::Open,
                            tr("Open a scenario file (needlesteer.scenario/1)"));
    auto* save = makeAction(QStringLiteral("save"), tr("&Save scenario"), QKeySequence::Save,
                            tr("Save the scenario"));
    auto* save_as = makeAction(QStringLiteral("saveAs"), tr("Save scenario &as…"),
                               QKeySequence::SaveAs, tr("Save the scenario to a new file"));
    auto* example = makeAction(QStringLiteral("openExample"), tr("Open the paper's example"),
                               QKeySequence(), tr("Open the paper-single-arc example scenario"));
    auto* quit =
        makeAction(QStringLiteral("quit"), tr("&Quit"), QKeySequence::Quit, tr("Quit the console"));
    auto* open_session =
        makeAction(QStringLiteral("openSession"), tr("Open s&ession…"), QKeySequence(tr("Ctrl+E")),
                   tr("Review a recorded insertion (video, overlays, plots, events)"));
    connect(open_session, &QAction::triggered, files_, &ConsoleFiles::openSessionDialog);
    connect(open, &QAction::triggered, files_, &ConsoleFiles::openDialog);
    connect(save, &QAction::triggered, files_, [this] { files_->saveDialog(false); });
    connect(save_as, &QAction::triggered, files_, [this] { files_->saveDialog(true); });
    connect(example, &QAction::triggered, files_, &ConsoleFiles::openExample);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    // Editing.
    QAction* undo = document_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setObjectName(QStringLiteral("undo"));
    undo->setShortcut(QKeySequence::Undo);
    addAction(undo);
    QAction* redo = document_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setObjectName(QStringLiteral("redo"));
    redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
    addAction(redo);

    // View.
    auto* fit = makeAction(QStringLiteral("fit"), tr("&Fit to workspace"), QKeySequence(tr("F")),
                           tr("Show the whole workspace"));
    connect(fit, &QAction::triggered, view_, &widgets::PlaneView::fitToScene);
    auto* snap =
        makeAction(QStringLiteral("snap"), tr("Snap to 1 mm grid"), QKeySequence(tr("N")),
                   tr("Snap clicks to a 1 mm grid and angles to 5 degrees (off by default)"));
    snap->setCheckable(true);
    connect(snap, &QAction::toggled, view_, &widgets::PlaneView::setSnapping);
    auto* tree =
        makeAction(QStringLiteral("showTree"), tr("Show RRT tree"), QKeySequence(tr("Shift+T")),
                   tr("Draw the Arc-RRT tree of the last plan"));
    tree->setCheckable(true);
    connect(tree, &QAction::toggled, view_, &widgets::PlaneView::setShowTree);

    auto* settings =
        makeAction(QStringLiteral("settings"), tr("Rig &configuration…"), QKeySequence(),
                   tr("Camera, robot, tool, gains, duty cycling, loop and limits"));
    connect(settings, &QAction::triggered, this, &MainWindow::showSettings);
    auto* about = makeAction(QStringLiteral("about"), tr("&About needlesteer"), QKeySequence(),
                             tr("Version"));
    connect(about, &QAction::triggered, this, &MainWindow::showAbout);
    buildToolActions();
}

void MainWindow::buildToolActions() {
    tool_group_ = new QActionGroup(this);
    tool_group_->setExclusive(true);
    const struct {
        PlaneTool tool;
        const char* name;
        const char* key;
    } tools[] = {
        {PlaneTool::Select, "toolSelect", "V"},
        {PlaneTool::Pan, "toolPan", "H"},
        {PlaneTool::WorkspaceRect, "toolWorkspaceRect", "R"},
        {PlaneTool::WorkspacePolygon, "toolWorkspacePolygon", "G"},
        {PlaneTool::CircleObstacle, "toolCircleObstacle", "C"},
        {PlaneTool::PolygonObstacle, "toolPolygonObstacle", "O"},
        {PlaneTool::Entry, "toolEntry", "E"},
        {PlaneTool::Target, "toolTarget", "T"},
        {PlaneTool::TipCorrection, "toolTip", "K"},
    };
    for (const auto& t : tools) {
        QAction* a =
            makeAction(QString::fromLatin1(t.name), widgets::toolName(t.tool),
                       QKeySequence(QString::fromLatin1(t.key)), widgets::toolHint(t.tool));
        a->setIcon(widgets::toolIcon(t.tool));
        a->setCheckable(true);
        a->setData(static_cast<int>(t.tool));
        tool_group_->addAction(a);
        const PlaneTool tool = t.tool;
        connect(a, &QAction::triggered, this, [this, tool] { view_->setTool(tool); });
    }
    action(QStringLiteral("toolSelect"))->setChecked(true);
    connect(view_, &widgets::PlaneView::toolChanged, this, [this](PlaneTool tool) {
        for (QAction* a : tool_group_->actions()) {
            if (a->data().toInt() == static_cast<int>(tool)) {
                a->setChecked(true);
            }
        }
        tool_label_->setText(widgets::toolName(tool));
    });
}

void MainWindow::updateRunControls() {
    const struct {
        const char* name;
        RunAction what;
    } controls[] = {{"plan", RunAction::Plan},   {"start", RunAction::Start},
                    {"pause", RunAction::Pause}, {"resume", RunAction::Resume},
                    {"stop", RunAction::Stop},   {"reset", RunAction::Reset}};
    for (const auto& c : controls) {
        action(QString::fromLatin1(c.name))->setEnabled(procedure_->can(c.what));
    }
    const bool underway = procedure_->insertionUnderway();
    action(QStringLiteral("toolEntry"))->setEnabled(!underway);
    action(QStringLiteral("toolTip"))->setEnabled(underway);
    view_->setEntryLocked(underway);
    for (const char* name : {"open", "openExample", "settings", "calibrate"}) {
        action(QString::fromLatin1(name))->setEnabled(!underway);
    }
}

}  // namespace needlesteer::console
