#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

// Reads an MCAP file back record by record and checks its structure against the
// specification: the magic at both ends, every record inside the file, the Header first and
// the Footer last, a Data End closing the data section, the chunks' contents, and that the
// Chunk Index, Message Index and Summary Offset records point at what they claim. It is how
// the tests (and `needlesteer export --mcap`) verify what the writer wrote; a malformed file
// is a SessionError naming the offset.
namespace needlesteer {

struct McapSchema {
    std::uint16_t id = 0;
    std::string name, encoding, data;
};

struct McapChannel {
    std::uint16_t id = 0, schema_id = 0;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
};

struct McapMessage {
    std::uint16_t channel_id = 0;
    std::uint32_t sequence = 0;
    std::uint64_t log_time = 0, publish_time = 0;
    std::string data;
};

struct McapStatistics {
    std::uint64_t message_count = 0;
    std::uint16_t schema_count = 0;
    std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
    std::uint64_t message_start_time = 0, message_end_time = 0;
    std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct McapContents {
    std::string profile, library;
    std::vector<std::uint8_t> opcodes;  // top-level records in file order
    std::map<std::uint16_t, McapSchema> schemas;
    std::map<std::uint16_t, McapChannel> channels;
    std::vector<McapMessage> messages;  // in file order, from chunks and the data section
    std::map<std::string, std::map<std::string, std::string>> metadata;
    bool has_statistics = false;
    McapStatistics statistics;
    std::size_t chunk_count = 0;
    std::size_t chunk_index_count = 0;
    std::size_t message_index_entries = 0;  // verified against the chunks' messages
};

// Throws SessionError when the file is not a well-formed MCAP file.
McapContents readMcap(const std::filesystem::path& file);

}  // namespace needlesteer
