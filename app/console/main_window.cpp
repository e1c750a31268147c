#include "app/console/main_window.h"

#include <QLabel>
#include <QStatusBar>

#include "core/common/version.h"

namespace needlesteer::console {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(QStringLiteral("needlesteer %1 — operator console").arg(kVersion));
    setWindowIcon(QIcon(QStringLiteral(":/icons/needlesteer.svg")));
    auto* placeholder = new QLabel(
        tr("The operator console is being built: this window has no view, tools or run "
           "controls yet.\nUse the command-line commands (needlesteer --help) meanwhile."),
        this);
    placeholder->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder);
    statusBar()->showMessage(tr("Simulated rig (no robot, no camera)"));
    resize(1280, 800);
}

}  // namespace needlesteer::console
