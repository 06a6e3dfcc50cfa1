#include "mcap/recover.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>

#include "mcap/stream_reader.hpp"

namespace curvetrack::mcap {

std::string RecoveryReport::describe() const
{
  std::string out = "recovered " + std::to_string(messages_recovered) + " messages on " + std::to_string(channels) +
                    " channels (" + std::to_string(chunks_recovered) + " complete chunks";
  if (messages_from_cut_chunk > 0) out += ", " + std::to_string(messages_from_cut_chunk) + " messages from the cut chunk";
  out += "); ";
  if (input_complete) return out + "the input was complete (" + std::to_string(input_size) + " bytes)";
  return out + "input readable up to byte " + std::to_string(cut_offset) + " of " + std::to_string(input_size) + ": " +
         problem;
}

RecoveryReport recover(const std::string& input, const std::string& output, const WriterOptions& options)
{
  std::error_code ec;
  if (std::filesystem::equivalent(input, output, ec))
    throw std::invalid_argument("mcap recover: output " + output + " is the input file; write to another file");

  ReaderOptions reader_options;
  reader_options.salvage_truncated_chunk = true;
  StreamReader reader(input, reader_options);
  RecoveryReport report;
  report.input_size = reader.file_size();

  std::unique_ptr<Writer> writer;
  std::map<std::uint16_t, std::uint16_t> schema_ids;   // input id -> output id
  std::map<std::uint16_t, std::uint16_t> channel_ids;  // input id -> output id
  // Copies schemas and channels seen so far, in id order, keeping channels without messages too.
  auto sync_definitions = [&] {
    for (const auto& [id, schema] : reader.schemas())
      if (!schema_ids.count(id)) schema_ids[id] = writer->add_schema(schema.name, schema.encoding, schema.data);
    for (const auto& [id, channel] : reader.channels()) {
      if (channel_ids.count(id)) continue;
      const std::uint16_t schema = channel.schema_id == 0 ? 0 : schema_ids.at(channel.schema_id);
      channel_ids[id] = writer->add_channel(schema, channel.topic, channel.message_encoding, channel.metadata);
    }
  };

  Message message;
  try {
    for (;;) {
      const bool more = reader.next(message);
      if (!writer) {
        // The Header is read by now; keep its profile in the rewritten file.
        WriterOptions out_options = options;
        out_options.profile = reader.header().profile;
        writer = std::make_unique<Writer>(output, out_options);
      }
      if (!more) break;
      if (!channel_ids.count(message.channel_id)) sync_definitions();
      message.channel_id = channel_ids.at(message.channel_id);
      writer->write(message);
      ++report.messages_recovered;
    }
    report.input_complete = true;
    report.cut_offset = report.input_size;
  } catch (const FormatError& e) {
    if (!reader.has_header() || e.kind() == FormatError::Kind::Unsupported) throw;
    if (!writer) {
      WriterOptions out_options = options;
      out_options.profile = reader.header().profile;
      writer = std::make_unique<Writer>(output, out_options);
    }
    report.cut_offset = e.offset();
    report.problem = e.detail();
  }
  sync_definitions();
  writer->close();
  report.messages_from_cut_chunk = reader.salvaged_message_count();
  report.chunks_recovered = reader.chunk_count();
  report.schemas = schema_ids.size();
  report.channels = channel_ids.size();
  return report;
}

}  // namespace curvetrack::mcap
