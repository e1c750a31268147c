#include <QApplication>

#include <cstdlib>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/args/arguments.h"
#include "core/session/session_error.h"
#include "core/session/session_replay.h"
#include "widgets/review/replay_clock.h"
#include "widgets/review/review_window.h"

// `needlesteer review SESSION`: the review window on a recorded session. The one command
// that opens a window, so the one that creates a QApplication.
namespace needlesteer::cli {

// Declared in commands.cpp, the table of commands.
int runReview(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

int runReview(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
    Arguments a;
    a.option("at", true, "start at this instant of the session, in seconds")
        .option("speed", true, "replay speed, replay seconds per second (default 1)")
        .option("play", false, "start playing at once")
        .option(
            "screenshot", true,
            "render the window to this PNG file and exit (works with QT_QPA_PLATFORM=offscreen)")
        .option("help", false, "show this help");
    double at = 0.0, speed = 1.0;
    try {
        a.parse(args);
        if (a.has("help")) {
            out << "Usage: needlesteer review SESSION [--at T] [--speed S] [--play] "
                   "[--screenshot FILE]\n"
                   "Replays a recorded session (.nsession.sqlite): video, overlays, plots and "
                   "events in sync.\nKeys: Space play/pause, Left/Right one frame, Home/End.\n\n"
                << a.help();
            return 0;
        }
        if (a.positional().size() != 1) {
            throw UsageError("review: expected one SESSION file, got " +
                             std::to_string(a.positional().size()) + " arguments");
        }
        at = a.number("at", 0.0);
        speed = a.number("speed", 1.0);
        if (!(speed > 0.0)) {
            throw UsageError("review: option --speed: expected a positive number");
        }
    } catch (const UsageError& e) {
        err << "needlesteer " << e.what() << "\n";
        return 2;
    }

    // Read the session before anything graphical: a bad file is reported like any other
    // command's bad input, with or without a display.
    std::unique_ptr<SessionReplay> replay;
    try {
        replay = std::make_unique<SessionReplay>(a.positional()[0]);
    } catch (const SessionError& e) {
        err << "needlesteer review: " << e.what() << "\n";
        return 2;
    }
    for (const std::string& warning : replay->warnings()) {
        err << "needlesteer review: warning: " << warning << "\n";
    }
    const bool has_display =
        std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY") || std::getenv("QT_QPA_PLATFORM");
    if (!has_display) {
        err << "needlesteer review: no display (set DISPLAY, or QT_QPA_PLATFORM=offscreen "
               "with --screenshot)\n";
        return 1;
    }

    static int argc = 1;
    static char name[] = "needlesteer";
    static char* argv[] = {name, nullptr};
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("needlesteer"));
    review::ReplayClock clock;
    review::ReplayTicker ticker(clock);
    review::ReviewWindow window(std::move(replay), clock);
    clock.setSpeed(speed);
    clock.seek(clock.start() + at);
    window.show();
    if (const auto file = a.value("screenshot")) {
        QApplication::processEvents();
        if (!window.grab().save(QString::fromStdString(*file))) {
            err << "needlesteer review: " << *file << ": cannot write the screenshot\n";
            return 1;
        }
        out << "wrote " << *file << "\n";
        return 0;
    }
    if (a.has("play")) {
        clock.play();
    }
    return QApplication::exec();
}

}  // namespace needlesteer::cli
