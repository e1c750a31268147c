// libFuzzer target: the OpenIGTLink message reader (hw/link/message_reader.h) on an
// arbitrary TCP byte stream. The reader's documented way of refusing bad input is a
// ReadResult of kind Rejected or Fatal, never an exception: so nothing is caught here, and
// any exception, crash, or AddressSanitizer / UBSan report is a finding. Also checks two
// properties of the framing:
//  - the stream decodes to the same results however TCP splits it (the bytes are fed once
//    whole, and once in 7-byte pieces draining after each piece);
//  - the reader never holds more than one partial message beyond what it was fed.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hw/link/message_reader.h"

namespace {

using needlesteer::link::MessageKind;
using needlesteer::link::MessageReader;
using needlesteer::link::ReaderPolicy;
using needlesteer::link::ReadResult;

ReaderPolicy everything() {
    ReaderPolicy p;
    p.accepted = {MessageKind::String,   MessageKind::Status, MessageKind::Transform,
                  MessageKind::Sensor,   MessageKind::Point,  MessageKind::Image,
                  MessageKind::GetStatus};
    return p;
}

struct Outcome {
    ReadResult::Kind kind;
    std::string reason;
    bool operator==(const Outcome& o) const { return kind == o.kind && reason == o.reason; }
};

// Takes every result out of the reader until it needs more bytes (or has failed).
void drain(MessageReader& reader, std::vector<Outcome>& out) {
    for (;;) {
        const ReadResult r = reader.next();
        if (r.kind == ReadResult::Kind::None) {
            return;
        }
        out.push_back({r.kind, r.reason});
        if (r.kind == ReadResult::Kind::Fatal) {
            return;  // the reader stays failed; it says Fatal again forever
        }
    }
}

[[noreturn]] void finding(const char* what) {
    std::fprintf(stderr, "link_message_fuzz: %s\n", what);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<Outcome> whole;
    {
        MessageReader reader(everything());
        reader.feed(data, size);
        drain(reader, whole);
    }

    std::vector<Outcome> pieces;
    {
        MessageReader reader(everything());
        constexpr std::size_t kPiece = 7;
        for (std::size_t off = 0; off < size; off += kPiece) {
            const std::size_t n = std::min(kPiece, size - off);
            const std::size_t before = reader.buffered();
            reader.feed(data + off, n);
            if (reader.held() > before + n) {
                finding("the reader holds more bytes than it was left with plus those fed");
            }
            drain(reader, pieces);
            if (!pieces.empty() && pieces.back().kind == ReadResult::Kind::Fatal) {
                break;
            }
        }
    }

    if (!(whole == pieces)) {
        finding("the stream decodes differently when fed in 7-byte pieces");
    }
    return 0;
}
