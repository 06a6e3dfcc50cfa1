// A type description parsed from OMG IDL text: the subset the topic contract uses (modules,
// @final structs, primitive types, strings, sequences, fixed arrays, scoped names, constants of
// a primitive or string type), enough to decode a CDR payload field by field. Other constructs
// (enum, union, typedef, ...) are refused with a message naming the line, never silently misread.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace curvetrack::cdr {

class IdlError : public std::invalid_argument {
 public:
  IdlError(const std::string& source, int line, const std::string& what)
      : std::invalid_argument(source + ":" + std::to_string(line) + ": " + what), line_(line)
  {
  }
  int line() const { return line_; }

 private:
  int line_;
};

enum class Primitive { kBool, kChar, kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kInt64, kUint64, kFloat32, kFloat64 };

// Bytes of a primitive in CDR (also its natural alignment).
std::size_t primitive_size(Primitive p);
const char* primitive_name(Primitive p);

struct TypeRef {
  enum class Kind { kPrimitive, kString, kStruct, kSequence, kArray };
  Kind kind = Kind::kPrimitive;
  Primitive primitive = Primitive::kInt32;  // kPrimitive
  std::string struct_name;                  // kStruct: fully qualified, e.g. "curvetrack_msgs::msg::Header"
  std::shared_ptr<const TypeRef> element;   // kSequence, kArray
  std::uint32_t bound = 0;                  // kArray: length; kSequence/kString: bound (0 = unbounded)
};

struct Field {
  std::string name;
  TypeRef type;
};

struct StructDef {
  std::string name;  // fully qualified
  std::vector<Field> fields;
};

class IdlSchema {
 public:
  // Parses IDL text. source names it in errors. Throws IdlError (with the line) for a syntax
  // error, an unsupported construct or a type name that does not resolve.
  static IdlSchema parse(const std::string& text, const std::string& source = "<idl>");

  // A struct by fully qualified name ("curvetrack_msgs::msg::Path", a leading "::" allowed);
  // nullptr if the text does not define it.
  const StructDef* find(const std::string& name) const;
  const std::map<std::string, StructDef>& structs() const { return structs_; }
  // Constants by fully qualified name ("curvetrack_msgs::msg::VehicleState_Constants::STATUS_OK"),
  // their value as written ("0", "-1.5", "\"text\""). Not needed to decode; kept for tools.
  const std::map<std::string, std::string>& constants() const { return constants_; }

 private:
  friend class Parser;
  std::map<std::string, StructDef> structs_;
  std::map<std::string, std::string> constants_;
};

}  // namespace curvetrack::cdr
