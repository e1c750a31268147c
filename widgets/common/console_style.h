#pragma once

class QApplication;

namespace needlesteer::widgets {

// The console's look: Qt's Fusion style on a dark, low-contrast palette (an operator
// watches the image for hours, often in a dimmed lab), one accent colour, and a red Stop.
void applyConsoleStyle(QApplication& app);

// Object name of the Stop button: the style sheet paints it red whatever its state.
inline constexpr const char* kStopButtonName = "stopButton";

}  // namespace needlesteer::widgets
