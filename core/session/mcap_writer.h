#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

// A writer of MCAP files (https://mcap.dev/spec, major version 0), written from the public
// specification: magic, Header, Schema and Channel records, Messages grouped in
// uncompressed Chunks with their Message Index records, Metadata, Data End, then a summary
// section (Schemas, Channels, Chunk Indexes, Metadata Indexes, Statistics) with Summary
// Offsets, the Footer and the closing magic. Little-endian throughout. CRC fields are 0
// ("not available", as the specification allows).
namespace needlesteer {

class McapWriter {
  public:
    // Throws SessionError when the file cannot be created.
    McapWriter(const std::filesystem::path& file, const std::string& profile,
               const std::string& library, std::size_t chunk_size = 1 << 20);
    ~McapWriter();  // closes if close() was not called (errors then go unreported)
    McapWriter(const McapWriter&) = delete;
    McapWriter& operator=(const McapWriter&) = delete;

    std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                            const std::string& data);
    std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                             const std::string& message_encoding,
                             const std::map<std::string, std::string>& metadata = {});
    void addMetadata(const std::string& name, const std::map<std::string, std::string>& values);

    // log_time and publish_time in nanoseconds.
    void write(std::uint16_t channel_id, std::uint64_t log_time_ns, const std::string& data);

    // Writes the rest of the file; throws SessionError when writing failed.
    void close();

    std::uint64_t messageCount() const { return message_count_; }

  private:
    struct Chunk {
        std::string records;
        std::uint64_t start_ns = 0, end_ns = 0;
        std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;
    };
    struct ChunkIndex {
        std::uint64_t start_ns, end_ns, offset, length, index_length, size;
        std::map<std::uint16_t, std::uint64_t> index_offsets;
    };

    void emit(const std::string& record);
    void flushChunk();

    std::filesystem::path path_;
    std::ofstream out_;
    std::uint64_t offset_ = 0;
    std::size_t chunk_size_;
    bool closed_ = false;

    std::vector<std::string> schema_records_, channel_records_;
    std::vector<std::pair<std::uint64_t, std::string>> metadata_index_;  // offset, name
    std::vector<std::uint64_t> metadata_lengths_;
    std::map<std::uint16_t, std::uint32_t> sequence_;
    std::map<std::uint16_t, std::uint64_t> channel_counts_;
    Chunk chunk_;
    std::vector<ChunkIndex> chunk_indexes_;
    std::uint64_t message_count_ = 0;
    std::uint64_t first_ns_ = 0, last_ns_ = 0;
};

}  // namespace needlesteer
