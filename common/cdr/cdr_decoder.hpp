// Decodes a CDR payload (as DDS sends it and MCAP recordings store it: a 4-byte encapsulation
// header, then the body) into a tree of named values, driven by an IdlSchema. Plain XCDR1
// (CDR_LE / CDR_BE) is what the contract's @final types use; other encapsulations are refused.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cdr/idl_schema.hpp"

namespace curvetrack::cdr {

// Why a payload could not be decoded: the byte offset (from the payload start, header included)
// and the field being read.
class DecodeError : public std::runtime_error {
 public:
  DecodeError(std::size_t offset, const std::string& field, const std::string& what)
      : std::runtime_error("CDR decode error at byte " + std::to_string(offset) + (field.empty() ? "" : " (" + field + ")") +
                           ": " + what),
        offset_(offset)
  {
  }
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

struct Value {
  enum class Kind { kBool, kInt, kUint, kFloat, kString, kStruct, kList };
  Kind kind = Kind::kStruct;
  bool boolean = false;
  std::int64_t integer = 0;    // kInt (and char)
  std::uint64_t unsigned_integer = 0;  // kUint
  double real = 0.0;           // kFloat
  std::string text;            // kString
  std::vector<std::pair<std::string, Value>> fields;  // kStruct, in declaration order
  std::vector<Value> items;    // kList (sequence or array)

  // The member of a struct by name; throws std::out_of_range.
  const Value& operator[](const std::string& name) const;
};

// Decodes payload (size bytes) as the struct type_name of schema. Throws DecodeError for a short
// or malformed payload, an unknown encapsulation, or bytes left over; std::invalid_argument if the
// schema does not define type_name.
Value decode(const IdlSchema& schema, const std::string& type_name, const std::uint8_t* payload, std::size_t size);

}  // namespace curvetrack::cdr
