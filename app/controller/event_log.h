#pragma once

#include <fstream>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

// The controller's event log: every state change and link event as one time-stamped line,
// on stderr and, with --log, appended to a file (flushed per line, so a crash loses none).
// Written from the main, link and session-closing threads (never the control loop): one
// line at a time under a mutex, so lines neither interleave nor race in the stream buffers.
namespace needlesteer::controller {

class EventLog {
  public:
    explicit EventLog(std::ostream& err) : err_(err) {}
    // Opens the --log file; false with `error` when it cannot be appended to.
    bool openFile(const std::string& path, std::string& error);
    void write(const std::string& line);

  private:
    std::ostream& err_;
    std::mutex mutex_;
    std::ofstream file_;
};

}  // namespace needlesteer::controller
