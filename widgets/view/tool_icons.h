#pragma once

#include <QIcon>

#include "widgets/view/plane_tool.h"

namespace needlesteer::widgets {

// Toolbar icons of the click tools, drawn in the colour of what each tool places (the
// same colours as the overlays and the cursors).
QIcon toolIcon(PlaneTool tool);

}  // namespace needlesteer::widgets
