#pragma once

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QWidget>

// Mouse gestures for the offscreen GUI tests. QTest::mouseMove on a QWidget moves the
// system cursor instead of sending an event (Qt 5), so moves are sent as real QMouseEvents
// to the widget; presses and releases go through QTest.
namespace needlesteer::test {

inline void sendMouseMove(QWidget* widget, const QPoint& pos, Qt::MouseButtons buttons) {
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), QPointF(widget->mapToGlobal(pos)),
                     Qt::NoButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}

// Press at `from`, move in `steps` steps to `to`, release there.
inline void drag(QWidget* widget, const QPoint& from, const QPoint& to, int steps = 6,
                 Qt::MouseButton button = Qt::LeftButton) {
    QTest::mousePress(widget, button, Qt::NoModifier, from);
    for (int i = 1; i <= steps; ++i) {
        const QPoint p = from + (to - from) * i / steps;
        sendMouseMove(widget, p, button);
    }
    QTest::mouseRelease(widget, button, Qt::NoModifier, to);
}

inline void click(QWidget* widget, const QPoint& at) {
    QTest::mouseClick(widget, Qt::LeftButton, Qt::NoModifier, at);
}

}  // namespace needlesteer::test
