#pragma once

#include <QDateTime>
#include <QPlainTextEdit>

namespace needlesteer::console {

enum class LogLevel { Info, Warning, Error };

// The console's log: every operator action, plan, replan, state change and fault with its
// time. Bounded (old lines drop off), so hours of operation cost nothing.
class LogPanel : public QPlainTextEdit {
    Q_OBJECT

  public:
    static constexpr int kMaxLines = 5000;
    explicit LogPanel(QWidget* parent = nullptr);

    void log(LogLevel level, const QString& text);
    int lineCount() const { return blockCount(); }
    QString lastLine() const { return last_line_; }

  signals:
    void logged(needlesteer::console::LogLevel level, const QString& text);

  private:
    QString last_line_;
};

}  // namespace needlesteer::console
