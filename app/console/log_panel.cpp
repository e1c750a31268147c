#include "app/console/log_panel.h"

namespace needlesteer::console {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
    setObjectName(QStringLiteral("logPanel"));
    setReadOnly(true);
    setMaximumBlockCount(kMaxLines);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setCenterOnScroll(false);
}

void LogPanel::log(LogLevel level, const QString& text) {
    const QString time = QTime::currentTime().toString(QStringLiteral("HH:mm:ss.zzz"));
    const char* colour = level == LogLevel::Error     ? "#ff6e6e"
                         : level == LogLevel::Warning ? "#ffc46b"
                                                      : "#b0bec5";
    const char* tag = level == LogLevel::Error     ? "ERROR"
                      : level == LogLevel::Warning ? "WARN "
                                                   : "     ";
    last_line_ = time + QStringLiteral("  ") + text;
    appendHtml(QStringLiteral("<span style='color:#6c7a84'>%1</span> "
                              "<span style='color:%2'><b>%3</b> %4</span>")
                   .arg(time, QString::fromLatin1(colour), QString::fromLatin1(tag).toHtmlEscaped(),
                        text.toHtmlEscaped()));
    emit logged(level, text);
}

}  // namespace needlesteer::console
