#include "core/session/mcap_writer.h"

#include <algorithm>

#include "core/session/mcap_records.h"
#include "core/session/session_error.h"

namespace needlesteer {

using mcap::Bytes;

McapWriter::McapWriter(const std::filesystem::path& file, const std::string& profile,
                       const std::string& library, std::size_t chunk_size)
    : path_(file), out_(file, std::ios::binary | std::ios::trunc), chunk_size_(chunk_size) {
    if (!out_) {
        throw SessionError(file.string() + ": cannot be written");
    }
    out_.write(mcap::kMagic, sizeof mcap::kMagic);
    offset_ = sizeof mcap::kMagic;
    emit(Bytes::record(mcap::kHeader, Bytes().str(profile).str(library)));
}

McapWriter::~McapWriter() {
    if (!closed_) {
        try {
            close();
        } catch (const SessionError&) {
            // Reported only through close(); a destructor cannot.
        }
    }
}

void McapWriter::emit(const std::string& record) {
    out_.write(record.data(), static_cast<std::streamsize>(record.size()));
    offset_ += record.size();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
    const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);  // 0 is "none"
    schema_records_.push_back(
        Bytes::record(mcap::kSchema, Bytes().u16(id).str(name).str(encoding).str(data)));
    emit(schema_records_.back());
    return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
    const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
    channel_records_.push_back(Bytes::record(
        mcap::kChannel,
        Bytes().u16(id).u16(schema_id).str(topic).str(message_encoding).stringMap(metadata)));
    emit(channel_records_.back());
    channel_counts_[id] = 0;
    return id;
}

void McapWriter::addMetadata(const std::string& name,
                             const std::map<std::string, std::string>& values) {
    flushChunk();  // Metadata records live outside chunks
    const std::uint64_t start = offset_;
    emit(Bytes::record(mcap::kMetadata, Bytes().str(name).stringMap(values)));
    metadata_index_.emplace_back(start, name);
    metadata_lengths_.push_back(offset_ - start);
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       const std::string& data) {
    const std::uint32_t sequence = sequence_[channel_id]++;
    const std::uint64_t offset_in_chunk = chunk_.records.size();
    chunk_.records += Bytes::record(
        mcap::kMessage,
        Bytes().u16(channel_id).u32(sequence).u64(log_time_ns).u64(log_time_ns).raw(data));
    if (chunk_.index.empty()) {
        chunk_.start_ns = chunk_.end_ns = log_time_ns;
    }
    chunk_.start_ns = std::min(chunk_.start_ns, log_time_ns);
    chunk_.end_ns = std::max(chunk_.end_ns, log_time_ns);
    chunk_.index[channel_id].emplace_back(log_time_ns, offset_in_chunk);
    first_ns_ = message_count_ == 0 ? log_time_ns : std::min(first_ns_, log_time_ns);
    last_ns_ = message_count_ == 0 ? log_time_ns : std::max(last_ns_, log_time_ns);
    ++message_count_;
    ++channel_counts_[channel_id];
    if (chunk_.records.size() >= chunk_size_) {
        flushChunk();
    }
}

void McapWriter::flushChunk() {
    if (chunk_.records.empty()) {
        return;
    }
    ChunkIndex index{};
    index.start_ns = chunk_.start_ns;
    index.end_ns = chunk_.end_ns;
    index.offset = offset_;
    index.size = chunk_.records.size();
    emit(Bytes::record(mcap::kChunk, Bytes()
                                         .u64(chunk_.start_ns)
                                         .u64(chunk_.end_ns)
                                         .u64(chunk_.records.size())
                                         .u32(0)   // uncompressed_crc: not computed
                                         .str("")  // no compression
                                         .u64(chunk_.records.size())
                                         .raw(chunk_.records)));
    index.length = offset_ - index.offset;
    const std::uint64_t indexes_start = offset_;
    for (const auto& [channel, entries] : chunk_.index) {
        Bytes array;
        for (const auto& [time, position] : entries) {
            array.u64(time).u64(position);
        }
        index.index_offsets[channel] = offset_;
        emit(Bytes::record(
            mcap::kMessageIndex,
            Bytes().u16(channel).u32(static_cast<std::uint32_t>(array.size())).raw(array.text())));
    }
    index.index_length = offset_ - indexes_start;
    chunk_indexes_.push_back(index);
    chunk_ = Chunk{};
}

void McapWriter::close() {
    if (closed_) {
        return;
    }
    closed_ = true;
    flushChunk();
    emit(Bytes::record(mcap::kDataEnd, Bytes().u32(0)));

    const std::uint64_t summary_start = offset_;
    std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
    const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& records) {
        if (records.empty()) {
            return;
        }
        const std::uint64_t start = offset_;
        for (const auto& r : records) {
            emit(r);
        }
        groups.emplace_back(opcode, start, offset_ - start);
    };
    group(mcap::kSchema, schema_records_);
    group(mcap::kChannel, channel_records_);
    std::vector<std::string> chunk_index_records;
    for (const ChunkIndex& c : chunk_indexes_) {
        Bytes offsets;
        for (const auto& [channel, at] : c.index_offsets) {
            offsets.u16(channel).u64(at);
        }
        chunk_index_records.push_back(
            Bytes::record(mcap::kChunkIndex, Bytes()
                                                 .u64(c.start_ns)
                                                 .u64(c.end_ns)
                                                 .u64(c.offset)
                                                 .u64(c.length)
                                                 .u32(static_cast<std::uint32_t>(offsets.size()))
                                                 .raw(offsets.text())
                                                 .u64(c.index_length)
                                                 .str("")
                                                 .u64(c.size)
                                                 .u64(c.size)));
    }
    group(mcap::kChunkIndex, chunk_index_records);
    std::vector<std::string> metadata_index_records;
    for (std::size_t i = 0; i < metadata_index_.size(); ++i) {
        metadata_index_records.push_back(
            Bytes::record(mcap::kMetadataIndex, Bytes()
                                                    .u64(metadata_index_[i].first)
                                                    .u64(metadata_lengths_[i])
                                                    .str(metadata_index_[i].second)));
    }
    group(mcap::kMetadataIndex, metadata_index_records);
    Bytes counts;
    for (const auto& [channel, n] : channel_counts_) {
        counts.u16(channel).u64(n);
    }
    group(mcap::kStatistics,
          {Bytes::record(mcap::kStatistics,
                         Bytes()
                             .u64(message_count_)
                             .u16(static_cast<std::uint16_t>(schema_records_.size()))
                             .u32(static_cast<std::uint32_t>(channel_records_.size()))
                             .u32(0)  // attachments
                             .u32(static_cast<std::uint32_t>(metadata_index_.size()))
                             .u32(static_cast<std::uint32_t>(chunk_indexes_.size()))
                             .u64(first_ns_)
                             .u64(last_ns_)
                             .u32(static_cast<std::uint32_t>(counts.size()))
                             .raw(counts.text()))});

    const std::uint64_t summary_offset_start = offset_;
    for (const auto& [opcode, start, length] : groups) {
        emit(Bytes::record(mcap::kSummaryOffset, Bytes().u8(opcode).u64(start).u64(length)));
    }
    emit(Bytes::record(mcap::kFooter, Bytes().u64(summary_start).u64(summary_offset_start).u32(0)));
    out_.write(mcap::kMagic, sizeof mcap::kMagic);
    out_.flush();
    if (!out_) {
        throw SessionError(path_.string() + ": writing failed (disk full?)");
    }
    out_.close();
}

}  // namespace needlesteer
