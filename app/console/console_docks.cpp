// The console's docked panels (see console_docks.h).
#include "app/console/console_docks.h"

#include <algorithm>

#include <QDockWidget>
#include <QEvent>
#include <QGuiApplication>
#include <QMainWindow>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>

#include "app/console/log_panel.h"
#include "app/console/procedure_panel.h"
#include "hw/config/rig_config.h"
#include "widgets/plots/procedure_plots.h"

namespace needlesteer::console {

namespace {

// Keeps a scroll area at least as wide as its content needs: the content's minimum width grows
// after the console's style sheet is applied (the values' monospace font) and when a value's
// text gets longer, and a narrower dock would cut the values off on the right.
class FitDockToContent : public QObject {
  public:
    FitDockToContent(QScrollArea* scroll, QWidget* content)
        : QObject(scroll), scroll_(scroll), content_(content) {
        content->installEventFilter(this);
        fit();
    }
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == content_ &&
            (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Polish ||
             event->type() == QEvent::StyleChange || event->type() == QEvent::FontChange)) {
            fit();
        }
        return false;
    }

  private:
    void fit() {
        const int width = content_->minimumSizeHint().width() +
                          scroll_->verticalScrollBar()->sizeHint().width() +
                          2 * scroll_->frameWidth();
        if (width != scroll_->minimumWidth()) {
            scroll_->setMinimumWidth(width);
        }
    }
    QScrollArea* scroll_;
    QWidget* content_;
};

// A dock whose content scrolls up and down when the dock is lower than the content's own
// minimum height: the docks' minimum heights no longer add up to more than a laptop screen.
// Its width stays the content's (a panel squeezed sideways is unreadable).
QDockWidget* scrollingDock(QMainWindow& window, const QString& title, const char* name,
                           QWidget* content) {
    auto* scroll = new QScrollArea(&window);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    new FitDockToContent(scroll, content);
    auto* dock = new QDockWidget(title, &window);
    dock->setObjectName(QString::fromLatin1(name));
    dock->setWidget(scroll);
    return dock;
}

}  // namespace

ConsoleDocks buildConsoleDocks(QMainWindow& window, const RigConfig& config) {
    ConsoleDocks d;
    d.panel = new ProcedurePanel(&window);
    QDockWidget* procedure_dock =
        scrollingDock(window, QMainWindow::tr("Procedure"), "procedureDock", d.panel);
    procedure_dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    window.addDockWidget(Qt::RightDockWidgetArea, procedure_dock);

    d.error_plots = new widgets::InsertionErrorPlots(&window);
    QDockWidget* errors_dock = scrollingDock(window, QMainWindow::tr("Insertion control errors"),
                                             "errorsDock", d.error_plots);
    window.addDockWidget(Qt::RightDockWidgetArea, errors_dock);

    d.dc_plot = new widgets::DutyCyclePlot(&window);
    d.dc_plot->setOmegaRef(config.duty_cycle.omega_ref_deg_s);
    QDockWidget* dc_dock =
        scrollingDock(window, QMainWindow::tr("Duty cycle and spin"), "dutyCycleDock", d.dc_plot);
    window.addDockWidget(Qt::BottomDockWidgetArea, dc_dock);

    d.log = new LogPanel(&window);
    auto* log_dock = new QDockWidget(QMainWindow::tr("Log"), &window);
    log_dock->setObjectName(QStringLiteral("logDock"));
    log_dock->setWidget(d.log);
    window.addDockWidget(Qt::BottomDockWidgetArea, log_dock);
    window.splitDockWidget(dc_dock, log_dock, Qt::Horizontal);
    window.resizeDocks({procedure_dock, errors_dock}, {300, 420}, Qt::Vertical);
    window.resizeDocks({dc_dock}, {210}, Qt::Vertical);
    window.resizeDocks({dc_dock, log_dock}, {700, 500}, Qt::Horizontal);
    return d;
}

void resizeToScreen(QMainWindow& window) {
    QSize size(1440, 900);
    const QScreen* screen =
        window.screen() != nullptr ? window.screen() : QGuiApplication::primaryScreen();
    if (screen != nullptr) {
        const QSize available = screen->availableGeometry().size();
        size = size.boundedTo(QSize(available.width() * 9 / 10, available.height() * 9 / 10));
    }
    window.resize(size.expandedTo(window.minimumSizeHint()));
}

}  // namespace needlesteer::console
