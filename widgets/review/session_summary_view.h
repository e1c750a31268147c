#pragma once

#include <QLabel>
#include <QWidget>

#include "core/session/session_reader.h"

// The session at a glance: state, scenario, when and by what it was recorded, duration,
// final error, operator updates, replans, faults, what was recorded and dropped, and any
// warning the reader raised (interrupted recording, no video).
namespace needlesteer::review {

class SessionSummaryView : public QWidget {
    Q_OBJECT

  public:
    SessionSummaryView(const SessionInfo& info, const SessionSummary& summary,
                       const std::vector<std::string>& warnings, QWidget* parent = nullptr);

    // The summary as plain text ("duration: 12.3 s", one line per figure), for tests.
    QString text() const { return text_; }

  private:
    QString text_;
};

}  // namespace needlesteer::review
