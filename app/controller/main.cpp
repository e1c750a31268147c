#include <csignal>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/args/arguments.h"
#include "app/controller/controller_backend.h"
#include "app/controller/controller_options.h"
#include "app/controller/event_log.h"
#include "app/controller/recording_backend.h"
#include "core/common/input_error.h"
#include "core/common/value_range.h"
#include "hw/link/controller_server.h"

// `needlesteer-controller`: the steering control of section V as its own process, on the
// computer wired to the robot (the paper's two-PC setup, section VI-A), serving one console
// over OpenIGTLink. It exits on SIGINT or SIGTERM after holding the motion.
namespace {

volatile std::sig_atomic_t g_signal = 0;
std::atomic<bool> g_stop{false};

extern "C" void onSignal(int signal) {
    g_signal = signal;
    g_stop.store(true);
}

void installSignalHandlers() {
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    std::signal(SIGPIPE, SIG_IGN);  // a vanished console is a closed socket, not a crash
}

// Last resort, for an exception no one caught (one escaping a thread): one line, exit
// status 1, no core dump.
[[noreturn]] void internalError() {
    std::string what = "an unknown exception";
    if (const std::exception_ptr current = std::current_exception()) {
        try {
            std::rethrow_exception(current);
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
    }
    std::cerr << "needlesteer-controller: internal error: " << what << std::endl;
    std::_Exit(1);
}

int run(const std::vector<std::string>& args);

}  // namespace

// The error boundary: bad input (an option, a scenario, a token file) exits 2 with one line,
// anything else 1, never an abort.
int main(int argc, char** argv) {
    std::set_terminate(internalError);
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        return run(args);
    } catch (const needlesteer::InputError& e) {
        std::cerr << "needlesteer-controller: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "needlesteer-controller: internal error: " << e.what() << "\n";
        return 1;
    }
}

namespace {

int run(const std::vector<std::string>& args) {
    using namespace needlesteer;
    controller::ControllerOptions options;
    try {
        options = controller::parseControllerOptions(args);
    } catch (const cli::UsageError& e) {
        std::cerr << "needlesteer-controller: " << e.what() << "\n";
        return 2;
    }
    if (options.help) {
        std::cout << controller::controllerUsage();
        return 0;
    }
    controller::EventLog log(std::cerr);
    std::string error;
    if (options.log_file && !log.openFile(*options.log_file, error)) {
        std::cerr << "needlesteer-controller: " << error << "\n";
        return 2;
    }
    installSignalHandlers();

    std::unique_ptr<controller::ControllerBackend> backend =
        controller::makeBackend(options, log, error);
    if (!backend) {
        log.write("cannot start the robot backend: " + error);
        return 1;
    }
    log.write("robot backend: " + backend->description());
    if (options.bevel_roll_deg != 0.0) {
        log.write("bevel roll correction: " + formatNumber(options.bevel_roll_deg) + " deg");
    }
    controller::RecordingBackend* recording = nullptr;
    if (options.record) {
        controller::RecordingSettings settings;
        settings.folder = options.sessions_dir ? std::filesystem::path(*options.sessions_dir)
                                               : controller::RecordingBackend::defaultFolder();
        settings.scenario = backend->scenario();
        settings.control_rate_hz = options.rate_hz;
        log.write("sessions are recorded in " + settings.folder.string());
        auto wrapped =
            std::make_unique<controller::RecordingBackend>(std::move(backend), settings, log);
        recording = wrapped.get();
        backend = std::move(wrapped);
    } else {
        log.write("sessions are not recorded (--no-record)");
    }

    link::ControllerServerConfig config;
    config.listen = options.listen;
    config.service.token = options.token;
    link::ControllerServer server(*backend, config);
    server.setEventSink([&log, recording](const std::string& line) {
        log.write(line);
        if (recording != nullptr) {
            recording->note(line);
        }
    });
    if (!server.open(error)) {
        log.write(error);
        backend->shutdown();
        return 1;
    }
    server.run(g_stop);  // returns on a signal, after holding motion and closing the link
    backend->shutdown();
    log.write(std::string("motion stopped; exiting on ") +
              (g_signal == SIGTERM ? "SIGTERM" : "SIGINT"));
    return 0;
}

}  // namespace
