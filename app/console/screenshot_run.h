#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

namespace needlesteer::console {

class MainWindow;

// `needlesteer --screenshot FILE [--screenshot-depth MM]`: the console performs a simulated
// insertion as an operator would start it (Plan, then Start once the plan is in) and, once the
// needle is MM deep, saves a picture of the whole window to FILE and quits. For the README
// and the operator guide (scripts/screenshots.sh), so that their pictures are always of the
// console as it is. Gives up with a message after `timeout_s`.
class ScreenshotRun : public QObject {
    Q_OBJECT
  public:
    ScreenshotRun(MainWindow& window, QString file, double depth_mm, double timeout_s = 300.0);

    // The process exit code once the application has quit: 0 when the picture was saved.
    int exitCode() const { return exit_code_; }

  private:
    void poll();
    void finish(int code, const QString& message);

    MainWindow& window_;
    QString file_;
    double depth_mm_;
    QTimer timer_;
    double elapsed_s_ = 0.0;
    double timeout_s_;
    bool started_ = false;
    int exit_code_ = 1;
};

}  // namespace needlesteer::console
