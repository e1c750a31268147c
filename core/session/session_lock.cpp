#include "core/session/session_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/session/session_error.h"

namespace needlesteer {

SessionWriterLock::SessionWriterLock(const std::filesystem::path& session_file)
    : sidecar_(sidecarFor(session_file)) {
    fd_ = ::open(sidecar_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) {
        throw SessionError(sidecar_.string() + ": cannot create the writer lock (" +
                           std::strerror(errno) + ")");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd_);
        fd_ = -1;
        throw SessionError(session_file.string() + ": another recorder is writing this session");
    }
}

SessionWriterLock::~SessionWriterLock() {
    if (fd_ >= 0) {
        std::error_code ec;
        std::filesystem::remove(sidecar_, ec);
        ::close(fd_);  // closing releases the flock
    }
}

std::filesystem::path SessionWriterLock::sidecarFor(const std::filesystem::path& session_file) {
    return session_file.string() + "-lock";
}

bool SessionWriterLock::isHeld(const std::filesystem::path& session_file) {
    const auto sidecar = sidecarFor(session_file);
    const int fd = ::open(sidecar.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return false;  // no sidecar: closed cleanly, or never locked
    }
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return held;
}

}  // namespace needlesteer
