// A minimal XML well-formedness check for generated SVG (tags nest and close, attributes are
// quoted, entities are known), and helpers to pick elements out of it. Not a full XML parser:
// enough to catch a writer that forgets to close or escape something.
#pragma once

#include <cctype>
#include <string>
#include <vector>

namespace curvetrack::test {

// "" if well-formed, else what is wrong and where.
inline std::string xml_problem(const std::string& text)
{
  std::vector<std::string> open;
  std::size_t i = 0;
  bool seen_root = false;
  auto at = [&](std::size_t pos) { return " at byte " + std::to_string(pos); };
  while (i < text.size()) {
    if (text[i] == '&') {
      static const char* const kEntities[] = {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"};
      bool known = false;
      for (const char* e : kEntities)
        if (text.compare(i, std::char_traits<char>::length(e), e) == 0) known = true;
      if (!known) return "unknown entity" + at(i);
      ++i;
      continue;
    }
    if (text[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(text[i]))) return "text outside the root" + at(i);
      ++i;
      continue;
    }
    const std::size_t start = i;
    const bool closing = i + 1 < text.size() && text[i + 1] == '/';
    i += closing ? 2 : 1;
    std::string name;
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '-' || text[i] == ':' || text[i] == '_'))
      name += text[i++];
    if (name.empty()) return "tag without a name" + at(start);
    if (closing) {
      if (i >= text.size() || text[i] != '>') return "bad closing tag" + at(start);
      ++i;
      if (open.empty() || open.back() != name) return "closing </" + name + "> does not match" + at(start);
      open.pop_back();
      continue;
    }
    if (open.empty() && seen_root) return "second root element" + at(start);
    // Attributes: name="value" (no '<' or bare '&' inside values).
    while (true) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size()) return "unterminated tag" + at(start);
      if (text[i] == '>') {
        ++i;
        open.push_back(name);
        seen_root = true;
        break;
      }
      if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '>') {
        i += 2;
        seen_root = true;
        break;
      }
      std::string attr;
      while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '-' || text[i] == ':' || text[i] == '_'))
        attr += text[i++];
      if (attr.empty() || i + 1 >= text.size() || text[i] != '=' || text[i + 1] != '"') return "bad attribute in <" + name + ">" + at(i);
      i += 2;
      const std::size_t end = text.find('"', i);
      if (end == std::string::npos) return "unterminated attribute" + at(i);
      const std::string value = text.substr(i, end - i);
      if (value.find('<') != std::string::npos) return "'<' in an attribute" + at(i);
      i = end + 1;
    }
  }
  if (!open.empty()) return "<" + open.back() + "> never closed";
  if (!seen_root) return "no element";
  return "";
}

// The value of every `points` attribute of the <polyline> elements, in order.
inline std::vector<std::string> polyline_points(const std::string& svg)
{
  std::vector<std::string> out;
  std::size_t pos = 0;
  while ((pos = svg.find("<polyline", pos)) != std::string::npos) {
    const std::size_t end = svg.find('>', pos);
    const std::size_t p = svg.find(" points=\"", pos);
    if (p != std::string::npos && p < end) {
      const std::size_t begin = p + 9;
      out.push_back(svg.substr(begin, svg.find('"', begin) - begin));
    }
    pos = end;
  }
  return out;
}

// Number of "x,y" pairs in a points attribute.
inline std::size_t point_count(const std::string& points)
{
  std::size_t n = 0;
  bool in_token = false;
  for (char c : points) {
    if (c == ' ') in_token = false;
    else if (!in_token) {
      in_token = true;
      ++n;
    }
  }
  return n;
}

}  // namespace curvetrack::test
