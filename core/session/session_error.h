#pragma once

#include <stdexcept>
#include <string>

namespace needlesteer {

// Anything wrong with a session file: it cannot be created, it is not a session, it is
// corrupt or truncated, or its schema is newer than this build understands. The message
// names the file and says what was expected, so a command can print it as it is.
class SessionError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace needlesteer
