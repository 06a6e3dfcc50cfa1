#include "cdr/idl_schema.hpp"

#include <cctype>
#include <set>

namespace curvetrack::cdr {

std::size_t primitive_size(Primitive p)
{
  switch (p) {
    case Primitive::kBool:
    case Primitive::kChar:
    case Primitive::kInt8:
    case Primitive::kUint8: return 1;
    case Primitive::kInt16:
    case Primitive::kUint16: return 2;
    case Primitive::kInt32:
    case Primitive::kUint32:
    case Primitive::kFloat32: return 4;
    case Primitive::kInt64:
    case Primitive::kUint64:
    case Primitive::kFloat64: return 8;
  }
  return 1;
}

const char* primitive_name(Primitive p)
{
  switch (p) {
    case Primitive::kBool: return "boolean";
    case Primitive::kChar: return "char";
    case Primitive::kInt8: return "int8";
    case Primitive::kUint8: return "uint8";
    case Primitive::kInt16: return "int16";
    case Primitive::kUint16: return "uint16";
    case Primitive::kInt32: return "int32";
    case Primitive::kUint32: return "uint32";
    case Primitive::kInt64: return "int64";
    case Primitive::kUint64: return "uint64";
    case Primitive::kFloat32: return "float";
    case Primitive::kFloat64: return "double";
  }
  return "?";
}

namespace {

struct Token {
  enum class Kind { kIdent, kNumber, kString, kPunct, kEnd };
  Kind kind = Kind::kEnd;
  std::string text;
  int line = 0;
};

std::vector<Token> tokenize(const std::string& text, const std::string& source)
{
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  bool line_start = true;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = true;
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (line_start && c == '#') {  // preprocessor line (include guards, pragmas): not IDL
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    line_start = false;
    if (c == '/' && i + 1 < n && text[i + 1] == '/') {
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && i + 1 < n && text[i + 1] == '*') {
      const int start = line;
      i += 2;
      while (i + 1 < n && !(text[i] == '*' && text[i + 1] == '/')) {
        if (text[i] == '\n') ++line;
        ++i;
      }
      if (i + 1 >= n) throw IdlError(source, start, "unterminated /* comment");
      i += 2;
      continue;
    }
    Token t;
    t.line = line;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || (c == ':' && i + 1 < n && text[i + 1] == ':')) {
      // Identifiers with their scope: "a::b::C" and "::C" are one token.
      std::size_t j = i;
      while (j < n) {
        if (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_') ++j;
        else if (text[j] == ':' && j + 1 < n && text[j + 1] == ':') j += 2;
        else break;
      }
      t.kind = Token::Kind::kIdent;
      t.text = text.substr(i, j - i);
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      std::size_t j = i;
      while (j < n && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '.')) ++j;
      t.kind = Token::Kind::kNumber;
      t.text = text.substr(i, j - i);
      i = j;
    } else if (c == '"') {
      std::size_t j = i + 1;
      while (j < n && text[j] != '"') {
        if (text[j] == '\\') ++j;
        if (text[j] == '\n') ++line;
        ++j;
      }
      if (j >= n) throw IdlError(source, t.line, "unterminated string literal");
      t.kind = Token::Kind::kString;
      t.text = text.substr(i + 1, j - i - 1);
      i = j + 1;
    } else {
      t.kind = Token::Kind::kPunct;
      t.text = std::string(1, c);
      ++i;
    }
    out.push_back(std::move(t));
  }
  Token end;
  end.line = line;
  out.push_back(end);
  return out;
}

}  // namespace

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : source_(source), tokens_(tokenize(text, source)) {}

  IdlSchema run()
  {
    definitions(/*in_module=*/false);
    return std::move(schema_);
  }

 private:
  const Token& peek() const { return tokens_[pos_]; }
  const Token& take() { return tokens_[pos_ < tokens_.size() - 1 ? pos_++ : pos_]; }
  [[noreturn]] void fail(const std::string& what) const { throw IdlError(source_, peek().line, what); }
  bool at(const char* text) const { return peek().kind != Token::Kind::kString && peek().text == text; }
  void expect(const char* text)
  {
    if (!at(text))
      fail(std::string("expected '") + text + "', found " + (peek().kind == Token::Kind::kEnd ? "the end" : "'" + peek().text + "'"));
    take();
  }
  std::string identifier(const char* what)
  {
    if (peek().kind != Token::Kind::kIdent || peek().text.find("::") != std::string::npos)
      fail(std::string("expected ") + what);
    return take().text;
  }
  std::uint32_t number(const char* what)
  {
    if (peek().kind != Token::Kind::kNumber) fail(std::string("expected ") + what);
    const std::string text = take().text;
    try {
      std::size_t used = 0;
      const unsigned long long v = std::stoull(text, &used, 0);
      if (used != text.size() || v == 0 || v > 0xffffffffull) throw std::out_of_range(text);
      return static_cast<std::uint32_t>(v);
    } catch (const std::exception&) {
      throw IdlError(source_, tokens_[pos_ - 1].line, std::string("expected ") + what + ", got '" + text + "'");
    }
  }

  void annotations()
  {
    while (at("@")) {
      take();
      if (peek().kind != Token::Kind::kIdent) fail("expected an annotation name after '@'");
      take();
      if (at("(")) {
        int depth = 0;
        do {
          if (peek().kind == Token::Kind::kEnd) fail("unterminated annotation parameters");
          if (at("(")) ++depth;
          if (at(")")) --depth;
          take();
        } while (depth > 0);
      }
    }
  }

  void definitions(bool in_module)
  {
    static const std::set<std::string> unsupported = {"enum",      "union",     "typedef",   "bitmask", "bitset",
                                                      "interface", "exception", "valuetype", "native"};
    for (;;) {
      annotations();
      if (peek().kind == Token::Kind::kEnd) {
        if (in_module) fail("missing '}' at the end of module " + scope_text());
        return;
      }
      if (at("}")) {
        if (!in_module) fail("unexpected '}'");
        return;
      }
      if (at(";")) {
        take();
        continue;
      }
      if (at("module")) {
        take();
        scope_.push_back(identifier("a module name"));
        expect("{");
        definitions(true);
        expect("}");
        if (at(";")) take();
        scope_.pop_back();
        continue;
      }
      if (at("struct")) {
        structure();
        continue;
      }
      if (at("const")) {
        constant();
        continue;
      }
      if (peek().kind == Token::Kind::kIdent && unsupported.count(peek().text))
        fail("IDL '" + peek().text + "' is not supported by this decoder (only modules, structs and constants)");
      fail("unexpected '" + peek().text + "'");
    }
  }

  std::string scope_text() const
  {
    std::string out;
    for (const auto& s : scope_) out += (out.empty() ? "" : "::") + s;
    return out;
  }

  // const <primitive or string type> NAME = <literal>; (rosidl puts a message's constants into a
  // module <Message>_Constants). The value is kept as written: a literal, optionally negative.
  void constant()
  {
    expect("const");
    const int line = peek().line;
    const TypeRef t = type();
    if (t.kind != TypeRef::Kind::kPrimitive && t.kind != TypeRef::Kind::kString)
      throw IdlError(source_, line, "a constant must have a primitive or string type");
    const std::string name = identifier("a constant name");
    expect("=");
    std::string value;
    if (at("-")) value = take().text;
    if (peek().kind != Token::Kind::kNumber && peek().kind != Token::Kind::kString &&
        !(peek().kind == Token::Kind::kIdent && (peek().text == "TRUE" || peek().text == "FALSE")))
      fail("expected a literal value for constant " + name);
    const Token v = take();
    value += v.kind == Token::Kind::kString ? "\"" + v.text + "\"" : v.text;
    expect(";");
    const std::string qualified = scope_.empty() ? name : scope_text() + "::" + name;
    if (!schema_.constants_.emplace(qualified, value).second)
      throw IdlError(source_, line, "constant " + qualified + " is defined twice");
  }

  void structure()
  {
    expect("struct");
    const std::string name = identifier("a struct name");
    const std::string qualified = scope_.empty() ? name : scope_text() + "::" + name;
    if (at(";")) {  // forward declaration
      take();
      return;
    }
    if (at(":")) fail("struct inheritance is not supported by this decoder");
    const int line = peek().line;
    expect("{");
    StructDef def;
    def.name = qualified;
    std::set<std::string> names;
    while (!at("}")) {
      annotations();
      if (at("}")) break;
      if (peek().kind == Token::Kind::kEnd) fail("missing '}' at the end of struct " + qualified);
      const TypeRef base = type();
      for (;;) {
        const int member_line = peek().line;
        Field f;
        f.name = identifier("a member name");
        std::vector<std::uint32_t> dims;
        while (at("[")) {
          take();
          dims.push_back(number("an array length"));
          expect("]");
        }
        f.type = base;
        for (auto d = dims.rbegin(); d != dims.rend(); ++d) {
          TypeRef array;
          array.kind = TypeRef::Kind::kArray;
          array.bound = *d;
          array.element = std::make_shared<TypeRef>(f.type);
          f.type = array;
        }
        if (!names.insert(f.name).second)
          throw IdlError(source_, member_line, "struct " + qualified + " has two members named '" + f.name + "'");
        def.fields.push_back(std::move(f));
        if (at(",")) {
          take();
          continue;
        }
        break;
      }
      expect(";");
    }
    expect("}");
    expect(";");
    if (!schema_.structs_.emplace(qualified, std::move(def)).second)
      throw IdlError(source_, line, "struct " + qualified + " is defined twice");
  }

  TypeRef type()
  {
    if (peek().kind != Token::Kind::kIdent) fail("expected a type");
    const std::string word = take().text;
    TypeRef t;
    static const std::map<std::string, Primitive> primitives = {
        {"boolean", Primitive::kBool},  {"char", Primitive::kChar},      {"octet", Primitive::kUint8},
        {"int8", Primitive::kInt8},     {"uint8", Primitive::kUint8},    {"int16", Primitive::kInt16},
        {"uint16", Primitive::kUint16}, {"int32", Primitive::kInt32},    {"uint32", Primitive::kUint32},
        {"int64", Primitive::kInt64},   {"uint64", Primitive::kUint64},  {"float", Primitive::kFloat32},
        {"double", Primitive::kFloat64}, {"short", Primitive::kInt16}};
    if (const auto p = primitives.find(word); p != primitives.end()) {
      t.primitive = p->second;
      return t;
    }
    if (word == "long") {
      if (at("double")) fail("long double is not supported by this decoder");
      t.primitive = at("long") ? (take(), Primitive::kInt64) : Primitive::kInt32;
      return t;
    }
    if (word == "unsigned") {
      if (at("short")) {
        take();
        t.primitive = Primitive::kUint16;
      } else if (at("long")) {
        take();
        t.primitive = at("long") ? (take(), Primitive::kUint64) : Primitive::kUint32;
      } else {
        fail("expected short or long after unsigned");
      }
      return t;
    }
    if (word == "string") {
      t.kind = TypeRef::Kind::kString;
      if (at("<")) {
        take();
        t.bound = number("a string bound");
        expect(">");
      }
      return t;
    }
    if (word == "sequence") {
      t.kind = TypeRef::Kind::kSequence;
      expect("<");
      t.element = std::make_shared<TypeRef>(type());
      if (at(",")) {
        take();
        t.bound = number("a sequence bound");
      }
      expect(">");
      return t;
    }
    if (word == "wchar" || word == "wstring" || word == "any" || word == "fixed" || word == "map")
      throw IdlError(source_, tokens_[pos_ - 1].line, "IDL type '" + word + "' is not supported by this decoder");
    t.kind = TypeRef::Kind::kStruct;
    t.struct_name = resolve(word, tokens_[pos_ - 1].line);
    return t;
  }

  // A scoped name is looked up from the innermost enclosing module outwards (IDL scoping rules).
  std::string resolve(const std::string& name, int line) const
  {
    if (name.rfind("::", 0) == 0) {
      const std::string absolute = name.substr(2);
      if (schema_.structs_.count(absolute)) return absolute;
    } else {
      for (std::size_t depth = scope_.size() + 1; depth-- > 0;) {
        std::string candidate;
        for (std::size_t k = 0; k < depth; ++k) candidate += scope_[k] + "::";
        candidate += name;
        if (schema_.structs_.count(candidate)) return candidate;
      }
    }
    throw IdlError(source_, line, "unknown type '" + name + "' (not a struct defined before this point)");
  }

  std::string source_;
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::vector<std::string> scope_;
  IdlSchema schema_;
};

IdlSchema IdlSchema::parse(const std::string& text, const std::string& source)
{
  return Parser(text, source).run();
}

const StructDef* IdlSchema::find(const std::string& name) const
{
  const std::string key = name.rfind("::", 0) == 0 ? name.substr(2) : name;
  const auto it = structs_.find(key);
  return it == structs_.end() ? nullptr : &it->second;
}

}  // namespace curvetrack::cdr
