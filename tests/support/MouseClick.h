#pragma once
// A left click at a widget point (press, then release), as the views' GUI tests send it.

#include <QApplication>
#include <QMouseEvent>
#include <QPointF>
#include <QWidget>

namespace apsida::test {

inline void click(QWidget* w, QPointF at) {
    QMouseEvent press(QEvent::MouseButtonPress, at, w->mapToGlobal(at), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &press);
    QMouseEvent release(QEvent::MouseButtonRelease, at, w->mapToGlobal(at), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(w, &release);
}

}  // namespace apsida::test
