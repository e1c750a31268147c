#include "app/console/console_bars.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QToolBar>
#include <QToolButton>

#include "widgets/common/console_style.h"

namespace needlesteer::console {

namespace {

void buildMenus(QMainWindow& window, const ActionLookup& action, QActionGroup* tools_group,
                ConsoleBars& bars) {
    QMenu* file = window.menuBar()->addMenu(QMainWindow::tr("&File"));
    file->addAction(action(QStringLiteral("open")));
    bars.recent = file->addMenu(QMainWindow::QMainWindow::tr("Open &recent"));
    file->addAction(action(QStringLiteral("openExample")));
    file->addAction(action(QStringLiteral("openSession")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("save")));
    file->addAction(action(QStringLiteral("saveAs")));
    file->addSeparator();
    file->addAction(action(QStringLiteral("quit")));

    QMenu* edit = window.menuBar()->addMenu(QMainWindow::tr("&Edit"));
    edit->addAction(action(QStringLiteral("undo")));
    edit->addAction(action(QStringLiteral("redo")));

    QMenu* tools = window.menuBar()->addMenu(QMainWindow::tr("&Tools"));
    tools->addActions(tools_group->actions());
    tools->addSeparator();
    tools->addAction(action(QStringLiteral("snap")));
    tools->addSeparator();
    tools->addAction(action(QStringLiteral("calibrate")));

    QMenu* view = window.menuBar()->addMenu(QMainWindow::tr("&View"));
    view->addAction(action(QStringLiteral("fit")));
    view->addAction(action(QStringLiteral("showTree")));
    view->addSeparator();
    QMenu* panels = view->addMenu(QMainWindow::tr("Panels"));
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        panels->addAction(dock->toggleViewAction());
    }

    QMenu* run = window.menuBar()->addMenu(QMainWindow::tr("&Run"));
    for (const char* name : {"plan", "start", "pause", "resume", "stop", "reset"}) {
        run->addAction(action(QString::fromLatin1(name)));
    }
    run->addSeparator();
    run->addAction(action(QStringLiteral("tracking")));
    QMenu* settings = window.menuBar()->addMenu(QMainWindow::tr("&Settings"));
    settings->addAction(action(QStringLiteral("settings")));
    QMenu* help = window.menuBar()->addMenu(QMainWindow::tr("&Help"));
    help->addAction(action(QStringLiteral("about")));
}

void buildToolBars(QMainWindow& window, const ActionLookup& action, QActionGroup* tools_group,
                   ConsoleBars& bars) {
    QToolBar* run = window.addToolBar(QMainWindow::tr("Run"));
    run->setObjectName(QStringLiteral("runToolBar"));
    run->setMovable(false);
    run->setToolButtonStyle(Qt::ToolButtonTextOnly);
    for (const char* name : {"plan", "start", "pause", "resume", "reset"}) {
        run->addAction(action(QString::fromLatin1(name)));
        if (auto* b = qobject_cast<QToolButton*>(
                run->widgetForAction(action(QString::fromLatin1(name))))) {
            b->setObjectName(QStringLiteral("runButton"));
        }
    }
    run->addSeparator();
    run->addAction(action(QStringLiteral("stop")));
    run->addSeparator();
    run->addAction(action(QStringLiteral("tracking")));
    bars.stop_button =
        qobject_cast<QToolButton*>(run->widgetForAction(action(QStringLiteral("stop"))));
    bars.stop_button->setObjectName(QString::fromLatin1(widgets::kStopButtonName));
    bars.stop_button->setFocusPolicy(Qt::NoFocus);

    QToolBar* tools = window.addToolBar(QMainWindow::tr("Tools"));
    tools->setObjectName(QStringLiteral("toolsToolBar"));
    tools->setToolButtonStyle(Qt::ToolButtonIconOnly);
    tools->setIconSize(QSize(22, 22));
    tools->addActions(tools_group->actions());
    tools->addSeparator();
    tools->addAction(action(QStringLiteral("undo")));
    tools->addAction(action(QStringLiteral("redo")));
    tools->addSeparator();
    tools->addAction(action(QStringLiteral("snap")));
    tools->addAction(action(QStringLiteral("showTree")));
    tools->addAction(action(QStringLiteral("fit")));
}

}  // namespace

ConsoleBars buildConsoleBars(QMainWindow& window, const ActionLookup& action,
                             QActionGroup* plane_tools) {
    ConsoleBars bars;
    buildMenus(window, action, plane_tools, bars);
    buildToolBars(window, action, plane_tools, bars);
    return bars;
}

}  // namespace needlesteer::console
