#pragma once

#include <cstddef>
#include <set>
#include <string>

#include "hw/link/message_types.h"

// Turns the bytes of one TCP stream into OpenIGTLink messages. Every header is checked
// before any body is buffered (header version, type name, device name, body size against
// a per-type bound) and every body is checked for its structure before the library's
// igtl::*Message::Unpack(crccheck = 1) verifies its CRC-64 and decodes it: a peer can
// make the reader refuse a message, never read past a buffer or allocate without bound.
namespace needlesteer::link {

struct ReaderPolicy {
    std::set<MessageKind> accepted;  // kinds decoded; the others are skipped
    std::size_t max_string_bytes = 64 * 1024;
    std::size_t max_image_bytes = 16 * 1024 * 1024;
    std::size_t max_skipped_body = 64 * 1024;  // larger bodies of other types are fatal
    bool allow_header_version_2 = false;       // OpenIGTLink 3 peers (Slicer): skipped, not decoded
};

struct ReadResult {
    enum class Kind {
        None,      // no complete message yet: feed more bytes
        Message,   // `message` holds one decoded message
        Rejected,  // one framed message was refused (`reason`); the stream goes on
        Fatal,     // the stream cannot be framed any more (`reason`): close the connection
    };
    Kind kind = Kind::None;
    DecodedMessage message;
    std::string reason;
    std::string type;                  // the header's type name, when it could be read
    std::string device;                // the header's device name, when it could be read
    StatusCode code = StatusCode::Ok;  // the STATUS code that says why, for a refusal
};

class MessageReader {
  public:
    explicit MessageReader(ReaderPolicy policy);

    // Appends received bytes.
    void feed(const std::uint8_t* data, std::size_t size);
    // Takes the next message, refusal or fatal error out of the buffered bytes. After a
    // Fatal result the reader stays failed and returns Fatal again.
    ReadResult next();

    std::size_t buffered() const { return buffer_.size() - consumed_; }  // not yet decoded
    std::size_t held() const { return buffer_.size(); }  // bytes in memory, decoded or not

  private:
    ReadResult decode(const std::uint8_t* header, const std::uint8_t* body, std::size_t body_size,
                      MessageKind kind, const std::string& type, const std::string& device);

    ReaderPolicy policy_;
    Bytes buffer_;
    std::size_t consumed_ = 0;
    bool failed_ = false;
    std::string failure_;
};

// Whether `name` is a valid device name for this link: 1 to 20 printable ASCII characters.
bool isValidDeviceName(const std::string& name);

}  // namespace needlesteer::link
