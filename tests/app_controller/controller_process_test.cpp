// The `needlesteer-controller` process itself: its command line, its link on 127.0.0.1
// (ephemeral ports), what it does when the console dies and when it is told to stop.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "core/session/session_files.h"
#include "core/session/session_reader.h"
#include "hw/link/remote_rig.h"
#include "tests/app_controller/controller_process.h"

namespace needlesteer::controller {
namespace {

using testing::ControllerProcess;
using testing::startedPort;
using testing::straight;
using Clock = std::chrono::steady_clock;

std::string tempPath(const std::string& name) {
    return std::string(::testing::TempDir()) + "/needlesteer_controller_" +
           std::to_string(::getpid()) + "_" + name;
}

TEST(ControllerProcess, BadOptionsExitTwoWithOneLineNamingTheOption) {
    struct Case {
        std::vector<std::string> args;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {{"--listen", "0.0.0.0:18944"}, "needs --token-file"},
        {{"--listen", "127.0.0.1:99999"}, "not a port number"},
        {{"--rate", "5"}, "--rate 5: expected 100 to 4000 Hz"},
        {{"--bevel-roll-deg", "60"}, "--bevel-roll-deg 60: expected -45 to 45 deg"},
        {{"--bevel-roll-deg", "nan"}, "--bevel-roll-deg"},
        {{"--robot", "kuka"}, "--robot kuka: unknown backend; expected simulated or plugin:PATH"},
        {{"--robot", "plugin:"}, "--robot plugin:PATH: expected the plugin's path after plugin:"},
        {{"--robot", "plugin:/nonexistent/libarm.so"},
         "--robot plugin:/nonexistent/libarm.so: /nonexistent/libarm.so: robot plugin cannot be "
         "read"},
        {{"--robot", "plugin:" NEEDLESTEER_TEST_FUTURE_ABI_PLUGIN},
         "robot plugin built for plugin ABI version 2; this needlesteer has ABI version 1"},
        {{"--robot", "plugin:" NEEDLESTEER_TEST_NOT_A_PLUGIN}, "not a needlesteer robot plugin"},
        {{"--plugin-options", "x=1"}, "--plugin-options: expected it with --robot plugin:PATH"},
        {{"--token-file", "/nonexistent/token"}, "no such file"},
        {{"--frobnicate"}, "unknown option --frobnicate"},
        {{"--no-record", "--sessions", "/tmp/x"}, "expected one of them, not both"},
    };
    for (const Case& c : cases) {
        ControllerProcess process(c.args);
        EXPECT_EQ(process.waitForExit(20.0), 2) << c.args[0];
        ASSERT_EQ(process.lines().size(), 1U) << process.allOutput();
        EXPECT_NE(process.lines()[0].find(c.expected), std::string::npos) << process.lines()[0];
    }
}

TEST(ControllerProcess, ATokenFileMustBePrivateAndLongEnough) {
    const std::string path = tempPath("token");
    {
        std::ofstream out(path);
        out << "0123456789abcdef-secret\n";
    }
    ::chmod(path.c_str(), 0644);
    ControllerProcess shared({"--token-file", path, "--listen", "127.0.0.1:0"});
    EXPECT_EQ(shared.waitForExit(20.0), 2);
    EXPECT_NE(shared.allOutput().find("chmod 600"), std::string::npos) << shared.allOutput();

    ::chmod(path.c_str(), 0600);
    ControllerProcess good({"--token-file", path, "--listen", "127.0.0.1:0"});
    const int port = startedPort(good);
    ASSERT_GT(port, 0);
    link::RemoteRig wrong(link::RemoteRigConfig{{"127.0.0.1", port}, "guess"});
    std::string error;
    EXPECT_FALSE(wrong.connect(error));
    EXPECT_NE(error.find("wrong token"), std::string::npos) << error;
    link::RemoteRig right(link::RemoteRigConfig{{"127.0.0.1", port}, "0123456789abcdef-secret"});
    EXPECT_TRUE(right.connect(error)) << error;
    std::remove(path.c_str());
}

TEST(ControllerProcess, KillingTheConsoleMidInsertionStopsMotionWithinSixTenthsOfASecond) {
    ControllerProcess controller({"--listen", "127.0.0.1:0"});
    const int port = startedPort(controller);
    ASSERT_GT(port, 0);

    // The console is a process of its own, so that it can die as a crashed console does.
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t console = ::fork();
    if (console == 0) {
        ::close(ready[0]);
        link::RemoteRig rig(link::RemoteRigConfig{{"127.0.0.1", port}, ""});
        std::string error;
        const bool ok = rig.connect(error) && rig.start(straight(100.0), error, 5.0);
        const char byte = ok ? 'y' : 'n';
        (void)!::write(ready[1], &byte, 1);
        std::this_thread::sleep_for(std::chrono::seconds(30));  // until killed
        ::_exit(0);
    }
    ::close(ready[1]);
    char byte = 0;
    pollfd p{ready[0], POLLIN, 0};
    ASSERT_GT(::poll(&p, 1, 20000), 0);
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ::close(ready[0]);
    ASSERT_EQ(byte, 'y') << controller.allOutput();
    ASSERT_TRUE(controller.waitForLine("-> RUNNING", 5.0)) << controller.allOutput();

    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // mid-insertion
    const auto killed = Clock::now();
    ::kill(console, SIGKILL);
    int status = 0;
    ::waitpid(console, &status, 0);
    ASSERT_TRUE(controller.waitForLine("RUNNING -> LINK_LOST", 5.0)) << controller.allOutput();
    const double stopped_after_s = std::chrono::duration<double>(Clock::now() - killed).count();
    std::cout << "motion held " << stopped_after_s * 1000.0 << " ms after the console died\n";
    EXPECT_LT(stopped_after_s, 0.6);

    // A new console finds the needle held, not moving, until it resumes explicitly.
    link::RemoteRig again(link::RemoteRigConfig{{"127.0.0.1", port}, ""});
    std::string error;
    ASSERT_TRUE(again.connect(error)) << error;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ASSERT_TRUE(again.status());
    EXPECT_EQ(again.status()->state, link::ControllerState::LinkLost);
    std::vector<TelemetrySample> samples;
    again.drainTelemetry(samples);
    ASSERT_GE(samples.size(), 10U);
    EXPECT_NEAR(samples.back().insertion_depth_mm, samples.front().insertion_depth_mm, 0.01);
    EXPECT_EQ(samples.back().nu_mm_s, 0.0);
    EXPECT_EQ(samples.back().fsm_state, DutyCycleState::Stop);
}

// The bevel alignment's correction reaches the controller's duty cycling from its command line
// (it reads no rig configuration), and the log says which roll is in force.
TEST(ControllerProcess, TheBevelRollCorrectionIsTakenAndLogged) {
    ControllerProcess controller(
        {"--listen", "127.0.0.1:0", "--no-record", "--bevel-roll-deg", "-4.5"});
    ASSERT_TRUE(controller.waitForLine("bevel roll correction: -4\\.5 deg", 20.0))
        << controller.allOutput();
    ::kill(controller.pid(), SIGTERM);
    EXPECT_EQ(controller.waitForExit(20.0), 0) << controller.allOutput();
}

TEST(ControllerProcess, SigtermHoldsTheMotionTellsTheConsoleAndExitsZero) {
    const std::string log = tempPath("events.log");
    ControllerProcess controller({"--listen", "127.0.0.1:0", "--log", log});
    const int port = startedPort(controller);
    ASSERT_GT(port, 0);
    link::RemoteRig rig(link::RemoteRigConfig{{"127.0.0.1", port}, ""});
    std::string error;
    ASSERT_TRUE(rig.connect(error)) << error;
    ASSERT_TRUE(rig.start(straight(100.0), error, 5.0)) << error;
    ::kill(controller.pid(), SIGTERM);
    EXPECT_EQ(controller.waitForExit(20.0), 0) << controller.allOutput();
    const std::string out = controller.allOutput();
    EXPECT_NE(out.find("RUNNING -> STOPPED: controller shutting down"), std::string::npos) << out;
    EXPECT_NE(out.find("motion stopped; exiting on SIGTERM"), std::string::npos) << out;
    ASSERT_TRUE(rig.status());
    EXPECT_TRUE(rig.status()->shutting_down);

    std::ifstream in(log);
    const std::string logged((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
    EXPECT_NE(logged.find("exiting on SIGTERM"), std::string::npos);
    std::remove(log.c_str());
}

// The controller's own recording survives its death: killed with SIGKILL mid-
// insertion, the session is readable up to its last batch and marked interrupted; a
// SIGTERM ends it cleanly, complete, with the link's event lines in it.
TEST(ControllerProcess, ItsSessionSurvivesSigkillAndEndsCompleteOnSigterm) {
    for (const int signal : {SIGKILL, SIGTERM}) {
        ControllerProcess controller({"--listen", "127.0.0.1:0"});
        const int port = startedPort(controller);
        ASSERT_GT(port, 0);
        link::RemoteRig rig(link::RemoteRigConfig{{"127.0.0.1", port}, ""});
        std::string error;
        ASSERT_TRUE(rig.connect(error)) << error;
        ASSERT_TRUE(rig.start(straight(100.0), error, 5.0)) << error;
        ASSERT_TRUE(controller.waitForLine("recording the session to", 5.0))
            << controller.allOutput();
        std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // past the first batches
        ::kill(controller.pid(), signal);
        ASSERT_TRUE(controller.waitForExit(20.0)) << controller.allOutput();

        const auto files = listSessionFiles(controller.sessionsDir());
        ASSERT_EQ(files.size(), 1U) << controller.allOutput();
        SessionReader session(files.front());
        EXPECT_EQ(session.info().source, "controller");
        // At least the first second of 1 kHz telemetry (batches commit every 0.5 s).
        EXPECT_GT(session.telemetryCount(), 900U) << "signal " << signal;
        int logs = 0;
        for (const SessionEvent& e : session.events()) {
            logs += e.kind == EventKind::Log ? 1 : 0;
        }
        if (signal == SIGKILL) {
            EXPECT_EQ(session.info().state, SessionState::Interrupted);
        } else {
            EXPECT_EQ(session.info().state, SessionState::Complete);
            EXPECT_EQ(session.info().end_reason, "controller exit");
            EXPECT_GE(logs, 1) << "the link's state changes are in the session";
        }
    }
}

}  // namespace
}  // namespace needlesteer::controller
