#pragma once

#include <filesystem>

// Tells a session being recorded right now from one whose recorder died (kill -9, power
// cut): the writer holds an exclusive flock(2) on a sidecar file `<session>-lock` for its
// whole life; the kernel drops it when the process dies, however it dies. A sidecar rather
// than the database itself, because closing any descriptor of the database file would
// release SQLite's own POSIX locks held by the same process.
namespace needlesteer {

class SessionWriterLock {
  public:
    // Creates the sidecar and locks it; throws SessionError when it is held by another
    // writer or cannot be created.
    explicit SessionWriterLock(const std::filesystem::path& session_file);
    ~SessionWriterLock();  // unlocks and removes the sidecar
    SessionWriterLock(const SessionWriterLock&) = delete;
    SessionWriterLock& operator=(const SessionWriterLock&) = delete;

    static std::filesystem::path sidecarFor(const std::filesystem::path& session_file);
    // True while a live writer (in any process) holds the lock of this session.
    static bool isHeld(const std::filesystem::path& session_file);

  private:
    std::filesystem::path sidecar_;
    int fd_ = -1;
};

}  // namespace needlesteer
