#include "widgets/view/tool_cursors.h"

#include <QPainter>
#include <QPixmap>

#include "widgets/view/overlay_style.h"

namespace needlesteer::widgets {

namespace {

// A 31x31 crosshair with a gap at the hot spot (so the clicked pixel stays visible), dark
// outline for contrast, and a small badge telling the tool's kind.
QCursor crosshair(const QColor& colour, char badge) {
    QPixmap pixmap(31, 31);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing, true);
    const auto arms = [&p]() {
        p.drawLine(QPointF(15.5, 1), QPointF(15.5, 11));
        p.drawLine(QPointF(15.5, 20), QPointF(15.5, 30));
        p.drawLine(QPointF(1, 15.5), QPointF(11, 15.5));
        p.drawLine(QPointF(20, 15.5), QPointF(30, 15.5));
    };
    p.setPen(QPen(QColor(0, 0, 0, 200), 3.0));
    arms();
    p.setPen(QPen(colour, 1.4));
    arms();
    if (badge != 0) {
        QFont font = p.font();
        font.setPixelSize(9);
        font.setBold(true);
        p.setFont(font);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 190));
        p.drawRoundedRect(QRectF(20, 20, 11, 11), 2, 2);
        p.setPen(colour);
        p.drawText(QRectF(20, 20, 11, 11), Qt::AlignCenter, QString(QChar(badge)));
    }
    p.end();
    return QCursor(pixmap, 15, 15);
}

}  // namespace

QCursor toolCursor(PlaneTool tool) {
    namespace style = overlay_style;
    switch (tool) {
        case PlaneTool::Select:
            return QCursor(Qt::ArrowCursor);
        case PlaneTool::Pan:
            return QCursor(Qt::OpenHandCursor);
        case PlaneTool::WorkspaceRect:
        case PlaneTool::WorkspacePolygon:
            return crosshair(style::workspace(), 'W');
        case PlaneTool::CircleObstacle:
        case PlaneTool::PolygonObstacle:
            return crosshair(style::obstacleEdge(), 'O');
        case PlaneTool::Entry:
            return crosshair(style::entry(), 'E');
        case PlaneTool::Target:
            return crosshair(style::target(), 'T');
        case PlaneTool::TipCorrection:
            return crosshair(style::measuredTip(), 0);
    }
    return QCursor(Qt::ArrowCursor);
}

}  // namespace needlesteer::widgets
