#include "app/controller/event_log.h"

#include <chrono>
#include <cstdio>
#include <ctime>

namespace needlesteer::controller {

namespace {

// ISO 8601 UTC with milliseconds: the log lines sort and compare across machines.
std::string timestamp() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const auto ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() %
        1000;
    std::tm utc{};
    gmtime_r(&seconds, &utc);
    char text[96];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                  utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec,
                  static_cast<int>(ms));
    return text;
}

}  // namespace

bool EventLog::openFile(const std::string& path, std::string& error) {
    file_.open(path, std::ios::app);
    if (!file_) {
        error = "--log " + path + ": cannot be opened for appending";
        return false;
    }
    return true;
}

void EventLog::write(const std::string& line) {
    const std::string stamped = timestamp() + " needlesteer-controller: " + line + "\n";
    const std::lock_guard<std::mutex> lock(mutex_);
    err_ << stamped << std::flush;
    if (file_.is_open()) {
        file_ << stamped << std::flush;
    }
}

}  // namespace needlesteer::controller
