#pragma once

#include <QListWidget>
#include <QPushButton>
#include <QWidget>

#include <vector>

#include "core/session/session_event.h"

// The events of the session in time order; a click seeks the replay to that instant, and
// "previous" / "next" jump between the ones a review looks for: operator updates, plans,
// replans, faults and the run controls. The row of the replay instant is highlighted.
namespace needlesteer::review {

class ReviewEventList : public QWidget {
    Q_OBJECT

  public:
    explicit ReviewEventList(const std::vector<SessionEvent>& events, QWidget* parent = nullptr);

    // Highlights the last event at or before t, without seeking.
    void setTime(double t_s);

    int rowCount() const { return list_->count(); }
    int currentRow() const { return list_->currentRow(); }
    QListWidget* list() const { return list_; }
    QPushButton* nextButton() const { return next_; }
    QPushButton* previousButton() const { return previous_; }

    // Whether a review jumps to events of this kind.
    static bool isLandmark(EventKind kind);

  signals:
    void seekRequested(double t_s);

  private:
    void jump(int direction);

    std::vector<SessionEvent> events_;  // the listed ones
    QListWidget* list_;
    QPushButton* previous_;
    QPushButton* next_;
    double t_s_ = 0.0;
};

// One line describing an event for the list ("replan: tip update, 2 arcs").
QString describeEvent(const SessionEvent& event);

}  // namespace needlesteer::review
