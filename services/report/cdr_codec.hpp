// CDR payloads (4-byte encapsulation header + body, as DDS sends them and MCAP recordings store
// them) to and from the fastddsgen-generated types, through their PubSubType.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

namespace curvetrack::report {

// False if the bytes are not a valid encoding of Msg (too short, bad lengths, ...).
template <class PubSubType, class Msg>
bool decode_cdr(const std::vector<std::uint8_t>& bytes, Msg& msg)
{
  if (bytes.size() < 4) return false;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    PubSubType type;
    return type.deserialize(&payload, &msg);
  } catch (...) {  // fastcdr throws more than the NotEnoughMemory the generated code catches
    return false;
  }
}

// The payload as a DataWriter would send it. Throws std::runtime_error if serialisation fails.
template <class PubSubType, class Msg>
std::vector<std::uint8_t> encode_cdr(Msg& msg)
{
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&msg)());
  if (!type.serialize(&msg, &payload)) throw std::runtime_error("CDR serialisation failed");
  return std::vector<std::uint8_t>(payload.data, payload.data + payload.length);
}

}  // namespace curvetrack::report
