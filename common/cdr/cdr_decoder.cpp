#include "cdr/cdr_decoder.hpp"

#include <cstring>

namespace curvetrack::cdr {

const Value& Value::operator[](const std::string& name) const
{
  for (const auto& [n, v] : fields)
    if (n == name) return v;
  throw std::out_of_range("no field '" + name + "'");
}

namespace {

// Encapsulation identifiers (DDS-XTypes 1.3, 7.6.3.1.2).
constexpr std::uint16_t kCdrBe = 0x0000;
constexpr std::uint16_t kCdrLe = 0x0001;

class Reader {
 public:
  Reader(const IdlSchema& schema, const std::uint8_t* data, std::size_t size) : schema_(schema), data_(data), size_(size) {}

  Value decode_top(const std::string& type_name)
  {
    const StructDef* def = schema_.find(type_name);
    if (!def) throw std::invalid_argument("the schema does not define '" + type_name + "'");
    if (size_ < 4) throw DecodeError(0, "", "shorter than the 4-byte encapsulation header");
    const std::uint16_t id = static_cast<std::uint16_t>((data_[0] << 8) | data_[1]);
    if (id == kCdrLe) little_endian_ = true;
    else if (id == kCdrBe) little_endian_ = false;
    else
      throw DecodeError(0, "", "encapsulation 0x" + hex(id) + " is not plain XCDR1 (CDR_LE 0x0001 or CDR_BE 0x0000)");
    // Alignment counts from the end of the encapsulation header.
    origin_ = 4;
    pos_ = 4;
    Value v = read_struct(*def, "");
    // Up to 3 bytes of padding may follow (payload sizes are multiples of 4 on the wire).
    if (size_ - pos_ > 3) throw DecodeError(pos_, "", std::to_string(size_ - pos_) + " bytes left over after the message");
    return v;
  }

 private:
  static std::string hex(std::uint16_t v)
  {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (int shift = 12; shift >= 0; shift -= 4) out += digits[(v >> shift) & 0xf];
    return out;
  }

  void align(std::size_t n)
  {
    const std::size_t rel = pos_ - origin_;
    pos_ += (n - rel % n) % n;
  }

  const std::uint8_t* need(std::size_t n, const std::string& field)
  {
    if (pos_ > size_ || size_ - pos_ < n)
      throw DecodeError(pos_, field, "the payload ends (needs " + std::to_string(n) + " more bytes, has " +
                                         std::to_string(pos_ > size_ ? 0 : size_ - pos_) + ")");
    const std::uint8_t* p = data_ + pos_;
    pos_ += n;
    return p;
  }

  std::uint64_t read_unsigned(std::size_t n, const std::string& field)
  {
    align(n);
    const std::uint8_t* p = need(n, field);
    std::uint64_t v = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t byte = little_endian_ ? k : n - 1 - k;
      v |= static_cast<std::uint64_t>(p[byte]) << (8 * k);
    }
    return v;
  }

  Value read_primitive(Primitive p, const std::string& field)
  {
    Value v;
    const std::size_t n = primitive_size(p);
    const std::uint64_t raw = read_unsigned(n, field);
    switch (p) {
      case Primitive::kBool:
        if (raw > 1) throw DecodeError(pos_ - 1, field, "boolean byte is " + std::to_string(raw) + ", not 0 or 1");
        v.kind = Value::Kind::kBool;
        v.boolean = raw != 0;
        break;
      case Primitive::kChar:
      case Primitive::kInt8:
      case Primitive::kInt16:
      case Primitive::kInt32:
      case Primitive::kInt64: {
        v.kind = Value::Kind::kInt;
        const unsigned bits = static_cast<unsigned>(8 * n);
        std::uint64_t extended = raw;
        if (bits < 64 && (raw >> (bits - 1)) & 1u) extended |= ~0ull << bits;  // sign extension
        std::memcpy(&v.integer, &extended, sizeof extended);
        break;
      }
      case Primitive::kUint8:
      case Primitive::kUint16:
      case Primitive::kUint32:
      case Primitive::kUint64:
        v.kind = Value::Kind::kUint;
        v.unsigned_integer = raw;
        break;
      case Primitive::kFloat32: {
        v.kind = Value::Kind::kFloat;
        const std::uint32_t bits32 = static_cast<std::uint32_t>(raw);
        float f;
        std::memcpy(&f, &bits32, sizeof f);
        v.real = f;
        break;
      }
      case Primitive::kFloat64: {
        v.kind = Value::Kind::kFloat;
        std::memcpy(&v.real, &raw, sizeof v.real);
        break;
      }
    }
    return v;
  }

  std::uint32_t read_length(const std::string& field, std::uint32_t bound, std::size_t min_element_size)
  {
    const std::size_t at = pos_;
    const std::uint32_t n = static_cast<std::uint32_t>(read_unsigned(4, field));
    if (bound != 0 && n > bound)
      throw DecodeError(at, field, "length " + std::to_string(n) + " exceeds the bound " + std::to_string(bound));
    // Each element takes at least min_element_size bytes: refuse a length the payload cannot hold
    // before allocating for it (a corrupt length must not exhaust memory).
    if (min_element_size > 0 && static_cast<std::uint64_t>(n) * min_element_size > size_ - pos_)
      throw DecodeError(at, field, "length " + std::to_string(n) + " does not fit in the " +
                                       std::to_string(size_ - pos_) + " bytes left");
    return n;
  }

  Value read(const TypeRef& t, const std::string& field)
  {
    switch (t.kind) {
      case TypeRef::Kind::kPrimitive: return read_primitive(t.primitive, field);
      case TypeRef::Kind::kString: {
        const std::size_t at = pos_;
        const std::uint32_t n = read_length(field, t.bound ? t.bound + 1 : 0, 1);
        Value v;
        v.kind = Value::Kind::kString;
        if (n == 0) return v;  // some writers send an empty string as length 0
        const std::uint8_t* p = need(n, field);
        if (p[n - 1] != 0) throw DecodeError(at, field, "string is not NUL-terminated");
        v.text.assign(reinterpret_cast<const char*>(p), n - 1);
        return v;
      }
      case TypeRef::Kind::kStruct: {
        const StructDef* def = schema_.find(t.struct_name);
        if (!def) throw std::invalid_argument("the schema does not define '" + t.struct_name + "'");
        return read_struct(*def, field);
      }
      case TypeRef::Kind::kSequence:
      case TypeRef::Kind::kArray: {
        std::uint32_t n = t.bound;
        if (t.kind == TypeRef::Kind::kSequence) n = read_length(field, t.bound, min_size(*t.element));
        Value v;
        v.kind = Value::Kind::kList;
        v.items.reserve(n);
        for (std::uint32_t k = 0; k < n; ++k) v.items.push_back(read(*t.element, field + "[" + std::to_string(k) + "]"));
        return v;
      }
    }
    return Value{};
  }

  std::size_t min_size(const TypeRef& t) const
  {
    switch (t.kind) {
      case TypeRef::Kind::kPrimitive: return primitive_size(t.primitive);
      case TypeRef::Kind::kString: return 4;
      case TypeRef::Kind::kSequence: return 4;
      case TypeRef::Kind::kArray: return t.bound * min_size(*t.element);
      case TypeRef::Kind::kStruct: {
        const StructDef* def = schema_.find(t.struct_name);
        std::size_t sum = 0;
        if (def)
          for (const auto& f : def->fields) sum += min_size(f.type);
        return sum == 0 ? 1 : sum;
      }
    }
    return 1;
  }

  Value read_struct(const StructDef& def, const std::string& path)
  {
    if (++depth_ > 64) throw DecodeError(pos_, path, "types nested more than 64 deep");
    Value v;
    v.kind = Value::Kind::kStruct;
    v.fields.reserve(def.fields.size());
    for (const auto& f : def.fields) {
      const std::string field = path.empty() ? f.name : path + "." + f.name;
      v.fields.emplace_back(f.name, read(f.type, field));
    }
    --depth_;
    return v;
  }

  const IdlSchema& schema_;
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::size_t origin_ = 0;
  bool little_endian_ = true;
  int depth_ = 0;
};

}  // namespace

Value decode(const IdlSchema& schema, const std::string& type_name, const std::uint8_t* payload, std::size_t size)
{
  return Reader(schema, payload, size).decode_top(type_name);
}

}  // namespace curvetrack::cdr
