#include "dds/topics.hpp"

#include <sstream>

#include "curvetrack_msgs/type_names.hpp"

namespace curvetrack::dds::topics {

std::vector<Service> all_services()
{
  return {Service::kPlanner, Service::kEstimator, Service::kController,
          Service::kSim,     Service::kLearner,   Service::kTools};
}

const char* service_name(Service service)
{
  switch (service) {
    case Service::kPlanner:
      return "planner";
    case Service::kEstimator:
      return "estimator";
    case Service::kController:
      return "controller";
    case Service::kSim:
      return "sim";
    case Service::kLearner:
      return "learner";
    case Service::kTools:
      return "tools";
  }
  return "?";
}

std::optional<Service> service_named(const std::string& name)
{
  for (const Service s : all_services())
    if (name == service_name(s)) return s;
  return std::nullopt;
}

std::string service_list(Services services)
{
  std::string out;
  for (const Service s : all_services()) {
    if ((services & static_cast<Services>(s)) == 0) continue;
    if (!out.empty()) out += ", ";
    out += service_name(s);
  }
  return out;
}

QosPreset TopicSpec::writer_qos(Service writer) const
{
  if (flow != Flow::kLoopStream) return qos;
  const int32_t bound = writer == Service::kSim ? QosPreset::kSimStreamBound : QosPreset::kLoopStreamBound;
  return qos.durability == QosPreset::Durability::kTransientLocal ? QosPreset::durable_stream_writer(bound)
                                                                  : QosPreset::stream_writer(bound);
}

std::string TopicSpec::scoped(const std::string& scope) const
{
  if (absolute() || scope.empty()) return name;
  if (scope == "/") return std::string("/") + name;
  return scope + "/" + name;
}

bool TopicSpec::matches(const std::string& resolved) const
{
  if (absolute()) return resolved == name;
  const std::string suffix = std::string("/") + name;
  return resolved.size() >= suffix.size() &&
         resolved.compare(resolved.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const TopicSpec* find(const std::string& resolved, const std::string& type_name)
{
  const std::string dds_type = curvetrack_msgs::dds_type_name(type_name);
  const TopicSpec* best = nullptr;  // the longest name wins, should two entries ever end alike
  for (const TopicSpec* t : kAll)
    if (dds_type == t->dds_type && t->matches(resolved) &&
        (best == nullptr || std::string(t->name).size() > std::string(best->name).size()))
      best = t;
  return best;
}

namespace {

// The readers' QoS, then what each writer offers where it differs.
std::string preset_text(const TopicSpec& t)
{
  std::string out = t.qos.describe();
  for (const Service s : all_services())
    if (t.written_by(s) && !(t.writer_qos(s) == t.qos))
      out += std::string("; ") + service_name(s) + " offers " + t.writer_qos(s).describe();
  return out;
}

}  // namespace

std::string markdown_table()
{
  std::ostringstream out;
  out << "| topic | type | QoS | writers | readers | note |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const TopicSpec* t : kAll)
    out << "| " << t->name << " | " << t->type << " | " << preset_text(*t) << " | " << service_list(t->writers) << " | "
        << service_list(t->readers) << " | " << t->note << " |\n";
  return out.str();
}

}  // namespace curvetrack::dds::topics
