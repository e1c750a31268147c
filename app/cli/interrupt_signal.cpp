#include "app/cli/interrupt_signal.h"

#include <signal.h>

namespace needlesteer::cli {

namespace {

std::atomic<bool> g_raised{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the handler may only touch lock-free atomics");

struct sigaction g_previous_int;
struct sigaction g_previous_term;
bool g_int_caught = false;

extern "C" void onInterrupt(int number) {
    g_signal.store(number, std::memory_order_relaxed);
    g_raised.store(true, std::memory_order_relaxed);
}

}  // namespace

InterruptSignal::InterruptSignal() {
    g_raised.store(false);
    g_signal.store(0);
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGTERM, &action, &g_previous_term);
    struct sigaction current {};
    sigaction(SIGINT, nullptr, &current);
    g_int_caught = current.sa_handler != SIG_IGN;
    if (g_int_caught) {
        sigaction(SIGINT, &action, &g_previous_int);
    }
}

InterruptSignal::~InterruptSignal() {
    sigaction(SIGTERM, &g_previous_term, nullptr);
    if (g_int_caught) {
        sigaction(SIGINT, &g_previous_int, nullptr);
    }
}

const std::atomic<bool>& InterruptSignal::flag() const {
    return g_raised;
}

int InterruptSignal::signalNumber() const {
    return g_signal.load(std::memory_order_relaxed);
}

const char* InterruptSignal::signalName() const {
    switch (signalNumber()) {
        case SIGINT:
            return "SIGINT";
        case SIGTERM:
            return "SIGTERM";
        default:
            return "no signal";
    }
}

}  // namespace needlesteer::cli
