#pragma once

#include <chrono>
#include <cstdint>
#include <deque>

#include <QObject>
#include <QString>

#include "core/session/session_event.h"

class QUndoStack;
class QUndoCommand;

namespace needlesteer {
class InsertionRecording;
}

namespace needlesteer::console {

// The console's clicks, tool edits and log lines between insertions ("every click and tool
// edit"). A session file is one insertion, so what the operator did to set the
// scene up is kept here, stamped with the wall clock, and written first into the next
// insertion's session at session time 0 with how long before the start it happened
// (`before_start_s`). Bounded: beyond kCapacity the oldest are dropped and counted, and the
// session says how many.
class OperatorJournal {
  public:
    static constexpr std::size_t kCapacity = 4000;

    // Keeps `event` (its t_s is ignored: stamped now).
    void keep(SessionEvent event);
    // Writes everything kept into `recording`, oldest first, and forgets it.
    void flushInto(InsertionRecording& recording);

    std::size_t size() const { return kept_.size(); }
    std::uint64_t dropped() const { return dropped_; }

  private:
    struct Kept {
        std::chrono::steady_clock::time_point at;
        SessionEvent event;
    };
    std::deque<Kept> kept_;
    std::uint64_t dropped_ = 0;
};

// Turns the changes of a QUndoStack into what happened: an edit (a command pushed, or merged
// into the last one), an undo or a redo, with the command's text.
class UndoStackWatcher : public QObject {
    Q_OBJECT

  public:
    explicit UndoStackWatcher(QUndoStack* stack, QObject* parent = nullptr);

  signals:
    // `kind` is "edit", "undo" or "redo".
    void changed(const QString& kind, const QString& text);

  private:
    void onIndexChanged(int index);
    void remember(int index);

    QUndoStack* stack_;
    int index_ = 0;
    int count_ = 0;
    // The command a redo would bring back: a push after an undo has the same index and
    // count change as a redo, but a new command.
    const QUndoCommand* next_redo_ = nullptr;
};

}  // namespace needlesteer::console
