#pragma once

#include <atomic>

// Ctrl+C (SIGINT) and SIGTERM during a long command (`simulate --realtime`, `soak`): instead of
// dying mid-write, the command is told, ends its runs as the operator's Stop would (the needle
// held, each session closed with its reason) and exits 128 + the signal. While a guard lives,
// both signals only set flag(); the destructor restores the handlers it replaced. A SIGINT that
// was ignored on entry (a job started in the background, nohup) stays ignored.
namespace needlesteer::cli {

class InterruptSignal {
  public:
    InterruptSignal();
    ~InterruptSignal();
    InterruptSignal(const InterruptSignal&) = delete;
    InterruptSignal& operator=(const InterruptSignal&) = delete;

    // Set from the signal handler (a lock-free atomic store is async-signal-safe).
    const std::atomic<bool>& flag() const;
    bool raised() const { return flag().load(std::memory_order_relaxed); }
    int signalNumber() const;  // 0 until one arrived
    const char* signalName() const;
    int exitCode() const { return 128 + signalNumber(); }
};

}  // namespace needlesteer::cli
