#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/arguments.h"
#include "app/controller/controller_backend.h"
#include "app/controller/controller_options.h"
#include "app/controller/event_log.h"
#include "hw/link/controller_server.h"

// `needlesteer-controller`: the steering control of section V as its own process, on the
// computer wired to the robot (the seed's two-PC setup, section VI-A), serving one console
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

}  // namespace

int main(int argc, char** argv) {
    using namespace needlesteer;
    const std::vector<std::string> args(argv + 1, argv + argc);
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

    auto backend = controller::makeBackend(options, log, error);
    if (!backend) {
        log.write("cannot start the robot backend: " + error);
        return 1;
    }
    log.write("robot backend: " + backend->description());

    link::ControllerServerConfig config;
    config.listen = options.listen;
    config.service.token = options.token;
    link::ControllerServer server(*backend, config);
    server.setEventSink([&log](const std::string& line) { log.write(line); });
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
