#pragma once

#include <QMainWindow>

namespace needlesteer::console {

// The operator console's main window. It only wires: the views, panels and the rig are
// built by app/ and passed in; it holds no algorithm, clock or data store of its own.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace needlesteer::console
