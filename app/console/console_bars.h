#pragma once

#include <functional>

#include <QString>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;
class QToolButton;

// The console's menu bar and toolbars, laid out from the window's named actions (built by
// MainWindow::buildActions): which action sits in which menu and toolbar, and the STOP button's
// look. The actions' behaviour is MainWindow's; this file is their arrangement only.
namespace needlesteer::console {

using ActionLookup = std::function<QAction*(const QString& name)>;

struct ConsoleBars {
    QMenu* recent = nullptr;             // File > Open recent, filled by ConsoleFiles
    QToolButton* stop_button = nullptr;  // the Run toolbar's STOP
};

ConsoleBars buildConsoleBars(QMainWindow& window, const ActionLookup& action,
                             QActionGroup* plane_tools);

}  // namespace needlesteer::console
