#include "app/console/operator_journal.h"

#include <string>

#include <QUndoStack>

#include "core/session/event_payloads.h"
#include "hw/recording/insertion_recording.h"

namespace needlesteer::console {

void OperatorJournal::keep(SessionEvent event) {
    if (kept_.size() >= kCapacity) {
        kept_.pop_front();
        ++dropped_;
    }
    kept_.push_back({std::chrono::steady_clock::now(), std::move(event)});
}

void OperatorJournal::flushInto(InsertionRecording& recording) {
    const auto now = std::chrono::steady_clock::now();
    if (dropped_ > 0) {
        recording.event(logEvent(0.0, "warning",
                                 std::to_string(dropped_) +
                                     " older clicks, edits and log lines from before this "
                                     "insertion were not kept (the journal holds " +
                                     std::to_string(kCapacity) + ")"));
    }
    for (const Kept& k : kept_) {
        const double before = std::chrono::duration<double>(now - k.at).count();
        recording.event(beforeStart(k.event, before));
    }
    kept_.clear();
    dropped_ = 0;
}

UndoStackWatcher::UndoStackWatcher(QUndoStack* stack, QObject* parent)
    : QObject(parent), stack_(stack) {
    remember(stack->index());
    connect(stack, &QUndoStack::indexChanged, this, &UndoStackWatcher::onIndexChanged);
}

void UndoStackWatcher::remember(int index) {
    index_ = index;
    count_ = stack_->count();
    next_redo_ = index < count_ ? stack_->command(index) : nullptr;
}

void UndoStackWatcher::onIndexChanged(int index) {
    if (stack_->count() == 0) {
        remember(0);  // cleared (a scenario was opened): not an edit
        return;
    }
    if (index < index_) {
        emit changed(QStringLiteral("undo"), stack_->text(index));
    } else if (index > index_ && stack_->count() == count_ &&
               stack_->command(index - 1) == next_redo_) {
        emit changed(QStringLiteral("redo"), stack_->text(index - 1));
    } else if (index >= 1) {
        // A push (which drops the undone commands above it) or a command merged into the
        // last one (index and count unchanged).
        emit changed(QStringLiteral("edit"), stack_->text(index - 1));
    }
    remember(index);
}

}  // namespace needlesteer::console
