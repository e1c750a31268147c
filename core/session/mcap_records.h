#pragma once

#include <cstdint>
#include <map>
#include <string>

// The serialisation of the MCAP specification ("Serialization"): little-endian fixed-width
// integers, uint32-length-prefixed strings and maps. Shared by the writer and the reader.
namespace needlesteer::mcap {

inline constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
    kHeader = 0x01,
    kFooter = 0x02,
    kSchema = 0x03,
    kChannel = 0x04,
    kMessage = 0x05,
    kChunk = 0x06,
    kMessageIndex = 0x07,
    kChunkIndex = 0x08,
    kStatistics = 0x0B,
    kMetadata = 0x0C,
    kMetadataIndex = 0x0D,
    kSummaryOffset = 0x0E,
    kDataEnd = 0x0F,
};

// Appends to a record's content.
class Bytes {
  public:
    Bytes& u8(std::uint8_t v) {
        text_.push_back(static_cast<char>(v));
        return *this;
    }
    Bytes& u16(std::uint16_t v) { return little(v, 2); }
    Bytes& u32(std::uint32_t v) { return little(v, 4); }
    Bytes& u64(std::uint64_t v) { return little(v, 8); }
    Bytes& str(const std::string& s) {
        u32(static_cast<std::uint32_t>(s.size()));
        text_ += s;
        return *this;
    }
    Bytes& raw(const std::string& s) {
        text_ += s;
        return *this;
    }
    Bytes& stringMap(const std::map<std::string, std::string>& m) {
        Bytes body;
        for (const auto& [k, v] : m) {
            body.str(k).str(v);
        }
        return u32(static_cast<std::uint32_t>(body.size())).raw(body.text());
    }
    std::size_t size() const { return text_.size(); }
    const std::string& text() const { return text_; }

    // <opcode><uint64 length><content>
    static std::string record(std::uint8_t opcode, const Bytes& content) {
        Bytes r;
        r.u8(opcode).u64(content.size()).raw(content.text());
        return r.text_;
    }

  private:
    Bytes& little(std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) {
            text_.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
        }
        return *this;
    }
    std::string text_;
};

}  // namespace needlesteer::mcap
