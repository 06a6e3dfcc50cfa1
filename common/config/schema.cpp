#include "config/schema.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace curvetrack::config {
namespace {

std::string key_error(const std::string& key)
{
  if (key.empty()) return "empty key";
  std::size_t start = 0;
  while (true) {
    const std::size_t end = key.find('.', start);
    const std::string token = key.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (token.empty()) return "empty token in '" + key + "'";
    for (char c : token)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_')
        return "character '" + std::string(1, c) + "' in '" + key + "' (allowed: letters, digits, '_', '.')";
    if (end == std::string::npos) return "";
    start = end + 1;
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b)
{
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

bool is_prefix_key(const std::string& prefix, const std::string& key)
{
  return key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 && key[prefix.size()] == '.';
}

}  // namespace

ParamSpec::ParamSpec(std::string key, Value default_value, std::string unit, std::string doc)
    : key_(std::move(key)), default_(std::move(default_value)), unit_(std::move(unit)), doc_(std::move(doc))
{
}

void ParamSpec::require_numeric(const char* what) const
{
  if (type() != ParamType::Int && type() != ParamType::Double && type() != ParamType::DoubleList)
    throw std::logic_error("parameter '" + key_ + "': " + what + " needs an int, double or double[] parameter, not " +
                           type_name(type()));
}

void ParamSpec::check_default() const
{
  if (auto why = violation(default_); !why.empty())
    throw std::logic_error("parameter '" + key_ + "': default " + format_value(default_) + " violates its own constraint: " + why);
}

ParamSpec& ParamSpec::set_lower(Bound b)
{
  require_numeric("a lower bound");
  if (std::isnan(b.value)) throw std::logic_error("parameter '" + key_ + "': NaN bound");
  lower_ = b;
  check_default();
  return *this;
}

ParamSpec& ParamSpec::set_upper(Bound b)
{
  require_numeric("an upper bound");
  if (std::isnan(b.value)) throw std::logic_error("parameter '" + key_ + "': NaN bound");
  upper_ = b;
  check_default();
  return *this;
}

ParamSpec& ParamSpec::range(double min, double max)
{
  if (!(min <= max)) throw std::logic_error("parameter '" + key_ + "': range min > max");
  require_numeric("a range");
  lower_ = Bound{min, true};
  upper_ = Bound{max, true};
  check_default();
  return *this;
}

ParamSpec& ParamSpec::min(double min) { return set_lower({min, true}); }
ParamSpec& ParamSpec::max(double max) { return set_upper({max, true}); }
ParamSpec& ParamSpec::greater_than(double bound) { return set_lower({bound, false}); }
ParamSpec& ParamSpec::less_than(double bound) { return set_upper({bound, false}); }

ParamSpec& ParamSpec::one_of(std::vector<std::string> allowed)
{
  if (type() != ParamType::String && type() != ParamType::StringList)
    throw std::logic_error("parameter '" + key_ + "': one_of needs a string or string[] parameter, not " + type_name(type()));
  if (allowed.empty()) throw std::logic_error("parameter '" + key_ + "': one_of needs at least one value");
  allowed_ = std::move(allowed);
  check_default();
  return *this;
}

ParamSpec& ParamSpec::size(std::size_t n)
{
  if (type() != ParamType::DoubleList && type() != ParamType::StringList)
    throw std::logic_error("parameter '" + key_ + "': size needs a list parameter, not " + std::string(type_name(type())));
  exact_size_ = n;
  check_default();
  return *this;
}

ParamSpec& ParamSpec::min_size(std::size_t n)
{
  if (type() != ParamType::DoubleList && type() != ParamType::StringList)
    throw std::logic_error("parameter '" + key_ + "': min_size needs a list parameter, not " + std::string(type_name(type())));
  min_size_ = n;
  check_default();
  return *this;
}

std::string ParamSpec::constraint_text() const
{
  std::vector<std::string> parts;
  if (lower_ && upper_) {
    parts.push_back((lower_->inclusive ? "[" : "(") + format_double(lower_->value) + ", " +
                    format_double(upper_->value) + (upper_->inclusive ? "]" : ")"));
  } else if (lower_) {
    parts.push_back((lower_->inclusive ? ">= " : "> ") + format_double(lower_->value));
  } else if (upper_) {
    parts.push_back((upper_->inclusive ? "<= " : "< ") + format_double(upper_->value));
  }
  if (!allowed_.empty()) {
    std::string set = "{";
    for (std::size_t i = 0; i < allowed_.size(); ++i) set += (i ? ", " : "") + allowed_[i];
    parts.push_back(set + "}");
  }
  if (exact_size_) parts.push_back("size " + std::to_string(*exact_size_));
  if (min_size_) parts.push_back("size >= " + std::to_string(*min_size_));
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out;
}

std::string ParamSpec::number_violation(double v) const
{
  if (std::isnan(v)) return "NaN is not allowed";
  const bool below = lower_ && (lower_->inclusive ? v < lower_->value : v <= lower_->value);
  const bool above = upper_ && (upper_->inclusive ? v > upper_->value : v >= upper_->value);
  if (below || above) {
    std::string bounds = constraint_text();
    bounds = bounds.substr(0, bounds.find(", size"));  // just the numeric part
    if (lower_ && upper_) return format_double(v) + " is out of range " + bounds;
    return format_double(v) + " is out of range (must be " + bounds + ")";
  }
  return "";
}

std::string ParamSpec::string_violation(const std::string& v) const
{
  if (allowed_.empty() || std::find(allowed_.begin(), allowed_.end(), v) != allowed_.end()) return "";
  std::string set;
  for (std::size_t i = 0; i < allowed_.size(); ++i) set += (i ? ", " : "") + allowed_[i];
  return "'" + v + "' is not one of {" + set + "}";
}

std::string ParamSpec::violation(const Value& v) const
{
  if (type_of(v) != type()) return std::string("expected ") + type_name(type()) + ", got " + type_name(type_of(v));
  std::size_t list_size = 0;
  switch (type()) {
    case ParamType::Bool: return "";
    case ParamType::Int: {
      const auto i = std::get<std::int64_t>(v);
      auto why = number_violation(static_cast<double>(i));
      return why.empty() ? why : std::to_string(i) + why.substr(why.find(' '));
    }
    case ParamType::Double: return number_violation(std::get<double>(v));
    case ParamType::String: return string_violation(std::get<std::string>(v));
    case ParamType::DoubleList: {
      const auto& list = std::get<std::vector<double>>(v);
      for (std::size_t i = 0; i < list.size(); ++i)
        if (auto why = number_violation(list[i]); !why.empty()) return "element " + std::to_string(i) + ": " + why;
      list_size = list.size();
      break;
    }
    case ParamType::StringList: {
      const auto& list = std::get<std::vector<std::string>>(v);
      for (std::size_t i = 0; i < list.size(); ++i)
        if (auto why = string_violation(list[i]); !why.empty()) return "element " + std::to_string(i) + ": " + why;
      list_size = list.size();
      break;
    }
  }
  if (exact_size_ && list_size != *exact_size_)
    return "expected " + std::to_string(*exact_size_) + " elements, got " + std::to_string(list_size);
  if (min_size_ && list_size < *min_size_)
    return "expected at least " + std::to_string(*min_size_) + " elements, got " + std::to_string(list_size);
  return "";
}

Schema::Schema(std::string service, std::string summary) : service_(std::move(service)), summary_(std::move(summary))
{
  add_bool("use_sim_time", false, "take time from /clock instead of the wall clock");
}

ParamSpec& Schema::add(const std::string& key, Value default_value, const std::string& unit, const std::string& doc)
{
  if (auto why = key_error(key); !why.empty()) throw std::logic_error("schema '" + service_ + "': bad key: " + why);
  for (const auto& spec : specs_) {
    if (spec.key() == key) throw std::logic_error("schema '" + service_ + "': key '" + key + "' declared twice");
    if (is_prefix_key(spec.key(), key) || is_prefix_key(key, spec.key()))
      throw std::logic_error("schema '" + service_ + "': key '" + key + "' clashes with '" + spec.key() +
                             "' (one would be a YAML map, the other a value)");
  }
  specs_.emplace_back(key, std::move(default_value), unit, doc);
  return specs_.back();
}

ParamSpec& Schema::add_bool(const std::string& key, bool default_value, const std::string& doc)
{
  return add(key, default_value, "", doc);
}
ParamSpec& Schema::add_int(const std::string& key, std::int64_t default_value, const std::string& unit, const std::string& doc)
{
  return add(key, default_value, unit, doc);
}
ParamSpec& Schema::add_double(const std::string& key, double default_value, const std::string& unit, const std::string& doc)
{
  return add(key, default_value, unit, doc);
}
ParamSpec& Schema::add_string(const std::string& key, const std::string& default_value, const std::string& doc)
{
  return add(key, default_value, "", doc);
}
ParamSpec& Schema::add_double_list(const std::string& key, std::vector<double> default_value, const std::string& unit,
                                   const std::string& doc)
{
  return add(key, std::move(default_value), unit, doc);
}
ParamSpec& Schema::add_string_list(const std::string& key, std::vector<std::string> default_value, const std::string& doc)
{
  return add(key, std::move(default_value), "", doc);
}

const ParamSpec* Schema::find(const std::string& key) const
{
  for (const auto& spec : specs_)
    if (spec.key() == key) return &spec;
  return nullptr;
}

std::string Schema::closest_key(const std::string& key) const
{
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
  for (const auto& spec : specs_) {
    const std::size_t d = edit_distance(key, spec.key());
    if (d < best_distance) {
      best_distance = d;
      best = spec.key();
    }
  }
  return best;
}

std::string Schema::help_table() const
{
  std::vector<std::vector<std::string>> rows{{"key", "type", "default", "range/enum", "unit", "doc"}};
  for (const auto& spec : specs_)
    rows.push_back({spec.key(), type_name(spec.type()), format_value(spec.default_value()), spec.constraint_text(),
                    spec.unit(), spec.doc()});
  std::vector<std::size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::ostringstream out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << "  " << line << "\n";
  }
  return out.str();
}

}  // namespace curvetrack::config
