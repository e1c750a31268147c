#include "widgets/view/tool_icons.h"

#include <cmath>

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

#include "widgets/view/overlay_style.h"

namespace needlesteer::widgets {

namespace {

namespace style = overlay_style;

void drawGlyph(QPainter& p, PlaneTool tool) {
    const QColor ink(0xdc, 0xe1, 0xe5);
    switch (tool) {
        case PlaneTool::Select: {
            QPainterPath arrow;
            arrow.moveTo(7, 4);
            arrow.lineTo(7, 20);
            arrow.lineTo(11, 16);
            arrow.lineTo(14, 22);
            arrow.lineTo(16.5, 21);
            arrow.lineTo(13.5, 15);
            arrow.lineTo(19, 15);
            arrow.closeSubpath();
            p.setPen(QPen(QColor(0, 0, 0, 160), 1.2));
            p.setBrush(ink);
            p.drawPath(arrow);
            break;
        }
        case PlaneTool::Pan:
            p.setPen(QPen(ink, 2.0, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(12, 4), QPointF(12, 20));
            p.drawLine(QPointF(4, 12), QPointF(20, 12));
            for (const QPointF& d :
                 {QPointF(0, -1), QPointF(0, 1), QPointF(-1, 0), QPointF(1, 0)}) {
                const QPointF tip = QPointF(12, 12) + d * 8.5;
                const QPointF n(-d.y(), d.x());
                p.drawLine(tip, tip - d * 3 + n * 3);
                p.drawLine(tip, tip - d * 3 - n * 3);
            }
            break;
        case PlaneTool::WorkspaceRect:
            p.setPen(QPen(style::workspace(), 2.0, Qt::DashLine));
            p.drawRect(QRectF(4, 5, 16, 14));
            break;
        case PlaneTool::WorkspacePolygon: {
            p.setPen(QPen(style::workspace(), 2.0, Qt::DashLine));
            QPolygonF poly;
            poly << QPointF(4, 8) << QPointF(13, 4) << QPointF(20, 10) << QPointF(17, 20)
                 << QPointF(6, 18);
            p.drawPolygon(poly);
            break;
        }
        case PlaneTool::CircleObstacle:
            p.setPen(QPen(style::obstacleEdge(), 1.6));
            p.setBrush(style::obstacleFill());
            p.drawEllipse(QPointF(12, 12), 8, 8);
            break;
        case PlaneTool::PolygonObstacle: {
            p.setPen(QPen(style::obstacleEdge(), 1.6));
            p.setBrush(style::obstacleFill());
            QPolygonF poly;
            poly << QPointF(4, 18) << QPointF(7, 5) << QPointF(18, 7) << QPointF(20, 19);
            p.drawPolygon(poly);
            break;
        }
        case PlaneTool::Entry: {
            p.setPen(QPen(style::entry(), 2.2));
            p.drawLine(QPointF(12, 3), QPointF(12, 18));
            QPolygonF head;
            head << QPointF(12, 22) << QPointF(8, 16) << QPointF(16, 16);
            p.setBrush(style::entry());
            p.drawPolygon(head);
            p.drawEllipse(QPointF(12, 4), 2.5, 2.5);
            break;
        }
        case PlaneTool::Target:
            p.setPen(QPen(style::target(), 1.8));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(QPointF(12, 12), 6, 6);
            p.drawLine(QPointF(12, 2), QPointF(12, 7));
            p.drawLine(QPointF(12, 17), QPointF(12, 22));
            p.drawLine(QPointF(2, 12), QPointF(7, 12));
            p.drawLine(QPointF(17, 12), QPointF(22, 12));
            break;
        case PlaneTool::TipCorrection: {
            p.setPen(QPen(style::needle().lighter(250), 1.6));
            QPainterPath needle;
            needle.moveTo(4, 3);
            needle.quadTo(6, 14, 14, 17);
            p.drawPath(needle);
            p.setPen(QPen(style::measuredTip(), 2.0));
            p.setBrush(style::measuredTip());
            p.drawEllipse(QPointF(14, 17), 3, 3);
            p.drawLine(QPointF(14, 17), QPointF(21, 19.5));
            break;
        }
    }
}

}  // namespace

QIcon toolIcon(PlaneTool tool) {
    QIcon icon;
    for (const int scale : {1, 2}) {
        QPixmap pixmap(24 * scale, 24 * scale);
        pixmap.setDevicePixelRatio(scale);
        pixmap.fill(Qt::transparent);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing, true);
        drawGlyph(p, tool);
        p.end();
        icon.addPixmap(pixmap);
    }
    return icon;
}

}  // namespace needlesteer::widgets
