#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "core/control/duty_cycle_schedule.h"

// Runs the real `needlesteer-controller` executable as a child process with its stderr on
// a pipe, for the process-level tests. Every wait is bounded; the destructor kills and
// reaps a child still running.
namespace needlesteer::controller::testing {

class ControllerProcess {
  public:
    // Without --sessions or --no-record in `args`, the child records into a scratch folder
    // of its own (sessionsDir()), removed with the helper, never into the user's.
    explicit ControllerProcess(const std::vector<std::string>& args) {
        std::vector<std::string> all = args;
        if (std::find(args.begin(), args.end(), "--sessions") == args.end() &&
            std::find(args.begin(), args.end(), "--no-record") == args.end()) {
            static int count = 0;
            scratch_ = std::filesystem::temp_directory_path() /
                       ("needlesteer-controller-sessions-" + std::to_string(::getpid()) + "-" +
                        std::to_string(++count));
            all.push_back("--sessions");
            all.push_back(scratch_.string());
        }
        int pipe_fds[2];
        if (::pipe(pipe_fds) != 0) {
            return;
        }
        pid_ = ::fork();
        if (pid_ == 0) {
            ::dup2(pipe_fds[1], STDERR_FILENO);
            ::close(pipe_fds[0]);
            ::close(pipe_fds[1]);
            std::vector<char*> argv;
            std::string exe = NEEDLESTEER_CONTROLLER_EXE;
            argv.push_back(exe.data());
            std::vector<std::string> copy = all;
            for (auto& a : copy) {
                argv.push_back(a.data());
            }
            argv.push_back(nullptr);
            ::execv(exe.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(pipe_fds[1]);
        err_fd_ = pipe_fds[0];
        ::fcntl(err_fd_, F_SETFL, O_NONBLOCK);
    }
    ~ControllerProcess() {
        if (pid_ > 0 && !exit_code_) {
            ::kill(pid_, SIGKILL);
            int status = 0;
            ::waitpid(pid_, &status, 0);
        }
        if (err_fd_ >= 0) {
            ::close(err_fd_);
        }
        if (!scratch_.empty()) {
            std::error_code ec;
            std::filesystem::remove_all(scratch_, ec);
        }
    }

    // The scratch sessions folder (empty when the test chose its own).
    const std::filesystem::path& sessionsDir() const { return scratch_; }
    ControllerProcess(const ControllerProcess&) = delete;
    ControllerProcess& operator=(const ControllerProcess&) = delete;

    pid_t pid() const { return pid_; }

    // Which lines a wait may match: those after the last match (for lines whose order is
    // fixed), or any the process has written (for a line written by another thread, whose order
    // against the previous match is not).
    enum class Since { last_match, start };

    // Reads stderr until a line matches `pattern` (returns the match) or `timeout_s` passes.
    std::optional<std::smatch> waitForLine(const std::string& pattern, double timeout_s,
                                           Since since = Since::last_match) {
        const std::regex re(pattern);
        std::size_t next = since == Since::start ? 0 : scanned_;
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
        for (;;) {
            std::size_t newline;
            while ((newline = pending_.find('\n')) != std::string::npos) {
                lines_.push_back(pending_.substr(0, newline));
                pending_.erase(0, newline + 1);
            }
            for (; next < lines_.size(); ++next) {
                std::smatch match;
                if (std::regex_search(lines_[next], match, re)) {
                    scanned_ = std::max(scanned_, next + 1);
                    return match;
                }
            }
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0 || !readSome(static_cast<int>(left.count()))) {
                return std::nullopt;
            }
        }
    }

    // Waits for the child to exit; its exit code, or nullopt on time-out.
    std::optional<int> waitForExit(double timeout_s) {
        const auto deadline =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
        while (!exit_code_ && std::chrono::steady_clock::now() < deadline) {
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_) {
                exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                break;
            }
            readSome(10);
        }
        while (readSome(0)) {
        }
        std::size_t newline;
        while ((newline = pending_.find('\n')) != std::string::npos) {
            lines_.push_back(pending_.substr(0, newline));
            pending_.erase(0, newline + 1);
        }
        return exit_code_;
    }

    const std::deque<std::string>& lines() const { return lines_; }
    std::string allOutput() const {
        std::string all;
        for (const auto& l : lines_) {
            all += l + "\n";
        }
        return all + pending_;
    }

  private:
    bool readSome(int timeout_ms) {
        pollfd p{err_fd_, POLLIN, 0};
        if (::poll(&p, 1, timeout_ms) <= 0) {
            return timeout_ms > 0;  // a quiet interval is not the end of the stream
        }
        char buffer[4096];
        const ssize_t n = ::read(err_fd_, buffer, sizeof buffer);
        if (n <= 0) {
            return false;
        }
        pending_.append(buffer, static_cast<std::size_t>(n));
        return true;
    }

    std::filesystem::path scratch_;
    pid_t pid_ = -1;
    int err_fd_ = -1;
    std::optional<int> exit_code_;
    std::string pending_;
    std::deque<std::string> lines_;  // a deque: a returned match keeps pointing into its line
    std::size_t scanned_ = 0;
};

// Waits for a controller started on an ephemeral loopback port to report it; -1 (and a test
// failure) when it does not.
inline int startedPort(ControllerProcess& process) {
    const auto line = process.waitForLine(R"(listening on 127\.0\.0\.1:(\d+))", 20.0);
    if (!line) {
        ADD_FAILURE() << "the controller did not report its port:\n" << process.allOutput();
        return -1;
    }
    return std::stoi((*line)[1].str());
}

// One straight segment (DC = 1) from 0 to `to_mm`.
inline DutyCycleSchedule straight(double to_mm) {
    DutyCycleSchedule s;
    s.plan_id = 1;
    s.count = 1;
    s.segments[0] = {0.0, to_mm, 1.0, 1};
    return s;
}

}  // namespace needlesteer::controller::testing
