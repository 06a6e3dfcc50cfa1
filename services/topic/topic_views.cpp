#include "topic/topic_views.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cdr/cdr_decoder.hpp"
#include "cdr/value_format.hpp"
#include "curvetrack_msgs/idl_text.hpp"
#include "curvetrack_msgs/type_names.hpp"

namespace curvetrack::topic {

using dds::DiscoveredEndpoint;

std::vector<TopicSummary> summarize(const std::vector<DiscoveredEndpoint>& endpoints, const std::string& exclude)
{
  std::map<std::string, TopicSummary> by_topic;
  for (const auto& e : endpoints) {
    if (e.topic.empty() || (!exclude.empty() && e.participant == exclude)) continue;
    TopicSummary& s = by_topic[e.topic];
    s.topic = e.topic;
    s.types.insert(curvetrack_msgs::ros_type_name(e.type_name));
    if (e.kind == DiscoveredEndpoint::Kind::kWriter) ++s.publishers;
    else ++s.subscribers;
  }
  std::vector<TopicSummary> out;
  for (auto& [name, s] : by_topic) out.push_back(std::move(s));
  return out;
}

namespace {
std::string plural(std::size_t n, const char* word)
{
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}
const char* reliability_text(dds::QosPreset::Reliability r)
{
  return r == dds::QosPreset::Reliability::kReliable ? "RELIABLE" : "BEST_EFFORT";
}
const char* durability_text(dds::QosPreset::Durability d)
{
  return d == dds::QosPreset::Durability::kTransientLocal ? "TRANSIENT_LOCAL" : "VOLATILE";
}
}  // namespace

std::string format_list(const std::vector<TopicSummary>& topics)
{
  std::string out;
  for (const auto& t : topics) {
    std::string types;
    for (const auto& type : t.types) types += (types.empty() ? "" : ", ") + type;
    out += t.topic + " [" + types + "] " + plural(t.publishers, "publisher") + ", " +
           plural(t.subscribers, "subscriber") + "\n";
  }
  return out;
}

std::string format_info(const std::string& topic, const std::vector<DiscoveredEndpoint>& endpoints,
                        const std::string& exclude)
{
  std::vector<const DiscoveredEndpoint*> mine;
  for (const auto& e : endpoints)
    if (e.topic == topic && (exclude.empty() || e.participant != exclude)) mine.push_back(&e);
  if (mine.empty()) return "";
  std::set<std::string> types;
  std::size_t pubs = 0, subs = 0;
  for (const auto* e : mine) {
    types.insert(curvetrack_msgs::ros_type_name(e->type_name));
    (e->kind == DiscoveredEndpoint::Kind::kWriter ? pubs : subs)++;
  }
  std::string type_text;
  for (const auto& t : types) type_text += (type_text.empty() ? "" : ", ") + t;
  std::string out = "Type: " + type_text + "\nPublisher count: " + std::to_string(pubs) +
                    "\nSubscription count: " + std::to_string(subs) + "\n";
  for (const auto* e : mine) {
    out += "\nNode name: " + (e->node.empty() ? std::string("_unknown") : e->node) + "\n";
    out += std::string("Endpoint type: ") + (e->kind == DiscoveredEndpoint::Kind::kWriter ? "PUBLISHER" : "SUBSCRIPTION") + "\n";
    out += "GID: " + e->guid + "\n";
    out += "Topic type: " + e->type_name + "\n";
    out += "DDS topic: " + e->dds_topic + "\n";
    out += "QoS profile:\n";
    out += std::string("  Reliability: ") + reliability_text(e->reliability) + "\n";
    out += std::string("  Durability: ") + durability_text(e->durability) + "\n";
    out += "  History (Depth): UNKNOWN (not announced by DDS discovery)\n";
  }
  return out;
}

RateMeter::RateMeter(std::size_t window) : window_(window)
{
  if (window == 0) throw std::invalid_argument("the hz window must hold at least one period");
}

void RateMeter::add(double arrival_s)
{
  if (has_last_) {
    periods_.push_back(arrival_s - last_);
    if (periods_.size() > window_) periods_.pop_front();
  }
  has_last_ = true;
  last_ = arrival_s;
}

RateMeter::Stats RateMeter::stats() const
{
  Stats s;
  s.periods = periods_.size();
  if (periods_.empty()) return s;
  double sum = 0.0;
  s.min = periods_.front();
  s.max = periods_.front();
  for (const double p : periods_) {
    sum += p;
    s.min = std::min(s.min, p);
    s.max = std::max(s.max, p);
  }
  const double mean = sum / static_cast<double>(periods_.size());
  double var = 0.0;
  for (const double p : periods_) var += (p - mean) * (p - mean);
  s.std_dev = std::sqrt(var / static_cast<double>(periods_.size()));
  s.rate = mean > 0.0 ? 1.0 / mean : 0.0;
  return s;
}

std::string format_rate(const RateMeter::Stats& s)
{
  char buf[256];
  std::snprintf(buf, sizeof buf, "average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu\n", s.rate,
                s.min, s.max, s.std_dev, s.periods + 1);
  return buf;
}

EchoPrinter::EchoPrinter(const std::string& type_name, Format format)
    : type_name_(curvetrack_msgs::idl_type_name(type_name)), format_(format)
{
  const std::string idl = curvetrack_msgs::self_contained_idl(type_name);
  if (idl.empty()) throw std::invalid_argument("type '" + type_name + "' is not a type of the topic contract (no IDL)");
  schema_ = cdr::IdlSchema::parse(idl, type_name_);
  if (!schema_.find(type_name_)) throw std::invalid_argument("the IDL of '" + type_name + "' does not define it");
}

std::string EchoPrinter::print(const std::uint8_t* payload, std::size_t size)
{
  const cdr::Value v = cdr::decode(schema_, type_name_, payload, size);
  if (format_ == Format::kYaml) return cdr::to_yaml(v) + "---\n";
  std::string out;
  if (!header_done_) {
    out += cdr::csv_header(v) + "\n";
    header_done_ = true;
  }
  return out + cdr::csv_row(v) + "\n";
}

}  // namespace curvetrack::topic
