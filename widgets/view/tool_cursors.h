#pragma once

#include <QCursor>

#include "widgets/view/plane_tool.h"

namespace needlesteer::widgets {

// The cursor of each tool: a crosshair in the colour of what the tool places (green entry,
// yellow target, magenta tip, white shapes), so the active tool is visible where the
// operator looks — at the cursor.
QCursor toolCursor(PlaneTool tool);

}  // namespace needlesteer::widgets
