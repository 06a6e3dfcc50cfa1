#include "recorder/topic_filter.hpp"

#include <cctype>
#include <stdexcept>

#include "names/names.hpp"

namespace curvetrack::recorder {

bool wildcard_match(const std::string& pattern, const std::string& name)
{
  // Iterative glob with backtracking to the last '*': linear in practice, no recursion.
  std::size_t p = 0, n = 0, star = std::string::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = n;
    } else if (star != std::string::npos) {
      p = star + 1;
      n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

namespace {

void check_pattern(const std::string& pattern, const char* list)
{
  if (pattern.empty()) throw TopicFilterError(list, "empty pattern");
  for (const char c : pattern) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '/' || c == '*' || c == '?'))
      throw TopicFilterError(list, "pattern '" + pattern + "' has the character '" + std::string(1, c) +
                                       "' (allowed: A-Z a-z 0-9 _ / * ?)");
  }
}

}  // namespace

TopicFilter::TopicFilter(std::vector<std::string> namespaces, std::vector<std::string> allow, std::vector<std::string> deny)
    : allow_(std::move(allow)), deny_(std::move(deny))
{
  for (const std::string& ns : namespaces) {
    try {
      namespaces_.push_back(names::normalize_namespace(ns));
    } catch (const names::NameError& e) {
      throw TopicFilterError("namespaces", "'" + ns + "': " + e.what());
    }
  }
  for (const auto& p : allow_) check_pattern(p, "allow");
  for (const auto& p : deny_) check_pattern(p, "deny");
}

bool TopicFilter::accepts(const std::string& name) const
{
  if (!namespaces_.empty()) {
    bool inside = false;
    for (const std::string& ns : namespaces_) {
      if (ns == "/") inside = inside || name.find('/', 1) == std::string::npos;
      else inside = inside || (name.size() > ns.size() && name.compare(0, ns.size(), ns) == 0 && name[ns.size()] == '/');
    }
    if (!inside) return false;
  }
  for (const auto& p : deny_)
    if (wildcard_match(p, name)) return false;
  if (allow_.empty()) return true;
  for (const auto& p : allow_)
    if (wildcard_match(p, name)) return true;
  return false;
}

std::vector<std::string> split_list(const std::string& text)
{
  std::vector<std::string> out;
  std::string item;
  auto push = [&] {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
    item.clear();
  };
  for (const char c : text) {
    if (c == ',') push();
    else item += c;
  }
  push();
  return out;
}

}  // namespace curvetrack::recorder
