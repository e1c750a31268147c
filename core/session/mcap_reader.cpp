#include "core/session/mcap_reader.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "core/session/mcap_records.h"
#include "core/session/session_error.h"

namespace needlesteer {

namespace {

// A bounds-checked little-endian reader over part of the file.
class Cursor {
  public:
    Cursor(const std::string& bytes, std::size_t begin, std::size_t end, std::string where)
        : bytes_(bytes), at_(begin), end_(end), where_(std::move(where)) {}

    std::uint64_t little(int n) {
        need(static_cast<std::size_t>(n));
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i) {
            v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
        }
        at_ += static_cast<std::size_t>(n);
        return v;
    }
    std::uint8_t u8() { return static_cast<std::uint8_t>(little(1)); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(little(2)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(little(4)); }
    std::uint64_t u64() { return little(8); }
    std::string raw(std::size_t n) {
        need(n);
        std::string s = bytes_.substr(at_, n);
        at_ += n;
        return s;
    }
    std::string str() { return raw(u32()); }
    std::map<std::string, std::string> stringMap() {
        const std::size_t length = u32();
        need(length);
        Cursor inner(bytes_, at_, at_ + length, where_);
        std::map<std::string, std::string> m;
        while (!inner.done()) {
            std::string k = inner.str();
            m[k] = inner.str();
        }
        at_ += length;
        return m;
    }
    bool done() const { return at_ >= end_; }
    std::size_t at() const { return at_; }
    std::size_t end() const { return end_; }
    void skipTo(std::size_t position) { at_ = position; }
    [[noreturn]] void malformed(const std::string& what) const {
        throw SessionError(where_ + ": malformed MCAP at byte " + std::to_string(at_) + ": " +
                           what);
    }

  private:
    void need(std::size_t n) const {
        if (at_ + n > end_) {
            malformed("a field runs past the end of its record");
        }
    }
    const std::string& bytes_;
    std::size_t at_, end_;
    std::string where_;
};

McapMessage readMessage(Cursor& c) {
    McapMessage m;
    m.channel_id = c.u16();
    m.sequence = c.u32();
    m.log_time = c.u64();
    m.publish_time = c.u64();
    m.data = c.raw(c.end() - c.at());
    return m;
}

}  // namespace

McapContents readMcap(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw SessionError(file.string() + ": cannot be read");
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string where = file.string();
    const std::size_t magic = sizeof mcap::kMagic;
    if (bytes.size() < 2 * magic || std::memcmp(bytes.data(), mcap::kMagic, magic) != 0 ||
        std::memcmp(bytes.data() + bytes.size() - magic, mcap::kMagic, magic) != 0) {
        throw SessionError(where + ": not an MCAP file (magic bytes missing at the start or end)");
    }
    McapContents out;
    Cursor file_cursor(bytes, magic, bytes.size() - magic, where);
    bool data_end = false;
    std::set<std::size_t> chunk_offsets, message_index_offsets, record_offsets;
    std::map<std::size_t, std::uint8_t> opcode_at;
    std::map<std::size_t, std::uint64_t> record_length_at;  // including opcode and length
    std::uint64_t footer_summary_start = 0, footer_summary_offset_start = 0;
    std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> summary_offsets;
    std::vector<std::tuple<std::uint64_t, std::uint64_t, std::map<std::uint16_t, std::uint64_t>>>
        chunk_indexes;
    // Offsets (from the chunk's records start) of the messages of each chunk, per channel.
    std::map<std::size_t, std::set<std::pair<std::uint16_t, std::uint64_t>>> chunk_messages;
    std::map<std::size_t, std::size_t> chunk_records_start;
    std::size_t previous_chunk = 0;

    while (!file_cursor.done()) {
        const std::size_t record_start = file_cursor.at();
        const std::uint8_t opcode = file_cursor.u8();
        const std::uint64_t length = file_cursor.u64();
        if (length > file_cursor.end() - file_cursor.at()) {
            file_cursor.malformed("record of " + std::to_string(length) +
                                  " bytes runs past the end");
        }
        const std::size_t content = file_cursor.at();
        Cursor c(bytes, content, content + length, where);
        record_offsets.insert(record_start);
        opcode_at[record_start] = opcode;
        record_length_at[record_start] = content + length - record_start;
        if (out.opcodes.empty() && opcode != mcap::kHeader) {
            c.malformed("the first record is not a Header");
        }
        out.opcodes.push_back(opcode);
        switch (opcode) {
            case mcap::kHeader:
                out.profile = c.str();
                out.library = c.str();
                break;
            case mcap::kSchema: {
                McapSchema s;
                s.id = c.u16();
                s.name = c.str();
                s.encoding = c.str();
                s.data = c.str();
                if (s.id == 0) {
                    c.malformed("schema id 0");
                }
                out.schemas[s.id] = s;
                break;
            }
            case mcap::kChannel: {
                McapChannel ch;
                ch.id = c.u16();
                ch.schema_id = c.u16();
                ch.topic = c.str();
                ch.message_encoding = c.str();
                ch.metadata = c.stringMap();
                if (ch.schema_id != 0 && out.schemas.count(ch.schema_id) == 0) {
                    c.malformed("channel " + ch.topic + " refers to an unknown schema");
                }
                out.channels[ch.id] = ch;
                break;
            }
            case mcap::kMessage: {
                McapMessage m = readMessage(c);
                if (!data_end && out.channels.count(m.channel_id) == 0) {
                    c.malformed("message on an unknown channel");
                }
                out.messages.push_back(std::move(m));
                break;
            }
            case mcap::kChunk: {
                c.u64();  // message_start_time
                c.u64();  // message_end_time
                const std::uint64_t uncompressed = c.u64();
                c.u32();  // crc
                if (!c.str().empty()) {
                    c.malformed("compressed chunk (this reader checks uncompressed files)");
                }
                const std::uint64_t records_length = c.u64();
                if (records_length != uncompressed || records_length != c.end() - c.at()) {
                    c.malformed("chunk sizes disagree");
                }
                ++out.chunk_count;
                chunk_offsets.insert(record_start);
                chunk_records_start[record_start] = c.at();
                previous_chunk = record_start;
                const std::size_t records_start = c.at();
                while (!c.done()) {
                    const std::size_t inner_start = c.at();
                    const std::uint8_t inner = c.u8();
                    const std::uint64_t inner_length = c.u64();
                    if (inner_length > c.end() - c.at()) {
                        c.malformed("a record inside a chunk runs past the chunk");
                    }
                    Cursor r(bytes, c.at(), c.at() + inner_length, where);
                    if (inner != mcap::kMessage) {
                        c.malformed("only messages are expected inside these chunks");
                    }
                    McapMessage m = readMessage(r);
                    if (out.channels.count(m.channel_id) == 0) {
                        c.malformed("message on an unknown channel");
                    }
                    chunk_messages[record_start].insert(
                        {m.channel_id, inner_start - records_start});
                    out.messages.push_back(std::move(m));
                    c.skipTo(c.at() + inner_length);
                }
                break;
            }
            case mcap::kMessageIndex: {
                message_index_offsets.insert(record_start);
                const std::uint16_t channel = c.u16();
                const std::uint32_t array_length = c.u32();
                if (array_length % 16 != 0 || array_length != c.end() - c.at()) {
                    c.malformed("message index array length");
                }
                while (!c.done()) {
                    c.u64();  // log time
                    const std::uint64_t at = c.u64();
                    if (chunk_messages[previous_chunk].count({channel, at}) == 0) {
                        c.malformed(
                            "message index entry does not point at a message of its channel");
                    }
                    ++out.message_index_entries;
                }
                break;
            }
            case mcap::kChunkIndex: {
                c.u64();  // message_start_time
                c.u64();  // message_end_time
                const std::uint64_t start = c.u64();
                const std::uint64_t chunk_length = c.u64();
                const std::uint32_t map_length = c.u32();
                Cursor m(bytes, c.at(), c.at() + map_length, where);
                std::map<std::uint16_t, std::uint64_t> offsets;
                while (!m.done()) {
                    const std::uint16_t channel = m.u16();
                    offsets[channel] = m.u64();
                }
                c.skipTo(c.at() + map_length);
                c.u64();  // message_index_length
                c.str();  // compression
                c.u64();
                c.u64();
                chunk_indexes.emplace_back(start, chunk_length, offsets);
                ++out.chunk_index_count;
                break;
            }
            case mcap::kMetadata: {
                std::string name = c.str();
                out.metadata[name] = c.stringMap();
                break;
            }
            case mcap::kMetadataIndex:
                break;
            case mcap::kStatistics: {
                McapStatistics& s = out.statistics;
                s.message_count = c.u64();
                s.schema_count = c.u16();
                s.channel_count = c.u32();
                s.attachment_count = c.u32();
                s.metadata_count = c.u32();
                s.chunk_count = c.u32();
                s.message_start_time = c.u64();
                s.message_end_time = c.u64();
                const std::uint32_t map_length = c.u32();
                Cursor m(bytes, c.at(), c.at() + map_length, where);
                while (!m.done()) {
                    const std::uint16_t channel = m.u16();
                    s.channel_message_counts[channel] = m.u64();
                }
                out.has_statistics = true;
                break;
            }
            case mcap::kSummaryOffset: {
                const std::uint8_t group = c.u8();
                const std::uint64_t start = c.u64();
                summary_offsets.emplace_back(group, start, c.u64());
                break;
            }
            case mcap::kDataEnd:
                c.u32();
                data_end = true;
                break;
            case mcap::kFooter:
                footer_summary_start = c.u64();
                footer_summary_offset_start = c.u64();
                c.u32();
                if (content + length != bytes.size() - magic) {
                    c.malformed("the Footer is not the last record");
                }
                break;
            default:
                break;  // records this reader does not know are skipped, as the spec says
        }
        file_cursor.skipTo(content + length);
    }
    if (out.opcodes.empty() || out.opcodes.back() != mcap::kFooter) {
        throw SessionError(where + ": malformed MCAP: the last record is not a Footer");
    }
    if (!data_end) {
        throw SessionError(where + ": malformed MCAP: no Data End record");
    }
    for (const auto& [start, chunk_length, offsets] : chunk_indexes) {
        if (chunk_offsets.count(start) == 0 || record_length_at[start] != chunk_length) {
            throw SessionError(where +
                               ": malformed MCAP: a Chunk Index points at no chunk or "
                               "gives it the wrong length");
        }
        for (const auto& [channel, at] : offsets) {
            if (message_index_offsets.count(at) == 0) {
                throw SessionError(where +
                                   ": malformed MCAP: a Chunk Index points at no "
                                   "Message Index for channel " +
                                   std::to_string(channel));
            }
        }
    }
    if (footer_summary_start != 0 && record_offsets.count(footer_summary_start) == 0) {
        throw SessionError(where + ": malformed MCAP: the Footer's summary_start is not a record");
    }
    if (footer_summary_offset_start != 0 &&
        opcode_at[footer_summary_offset_start] != mcap::kSummaryOffset) {
        throw SessionError(where +
                           ": malformed MCAP: summary_offset_start is not a Summary Offset");
    }
    for (const auto& [group, start, length] : summary_offsets) {
        // The group is a run of records of one opcode covering exactly `length` bytes.
        std::uint64_t covered = 0;
        for (auto it = opcode_at.find(start); it != opcode_at.end() && covered < length; ++it) {
            if (it->second != group) {
                break;
            }
            covered += record_length_at[it->first];
        }
        if (covered != length) {
            throw SessionError(where +
                               ": malformed MCAP: a Summary Offset does not cover its group");
        }
    }
    return out;
}

}  // namespace needlesteer
