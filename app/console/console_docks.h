#pragma once

class QMainWindow;

namespace needlesteer {
struct RigConfig;
}
namespace needlesteer::widgets {
class DutyCyclePlot;
class InsertionErrorPlots;
}  // namespace needlesteer::widgets

namespace needlesteer::console {

class LogPanel;
class ProcedurePanel;

// The console's docked panels: the procedure panel and the insertion control errors on the
// right, the duty-cycle plot and the log below. Each sits in a scroll area, so the window
// fits a 1366x768 laptop screen with the plane view keeping most of it; the operator can
// tabify, float or hide them (View > Panels), and the layout persists.
struct ConsoleDocks {
    ProcedurePanel* panel = nullptr;
    widgets::InsertionErrorPlots* error_plots = nullptr;
    widgets::DutyCyclePlot* dc_plot = nullptr;
    LogPanel* log = nullptr;
};

ConsoleDocks buildConsoleDocks(QMainWindow& window, const RigConfig& config);

// The window's first size, when no saved geometry restores one: 1440x900, or 90 % of the
// available area of the screen it opens on when that is smaller.
void resizeToScreen(QMainWindow& window);

}  // namespace needlesteer::console
