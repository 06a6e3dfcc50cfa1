#include "control/controller_factory.hpp"

#include <stdexcept>

namespace curvetrack::control {

namespace {
struct KindName {
  ControllerKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {{ControllerKind::kIrl, "irl"},
                               {ControllerKind::kPlos, "plos"},
                               {ControllerKind::kNlgl, "nlgl"},
                               {ControllerKind::kBs, "bs"},
                               {ControllerKind::kNpfg, "npfg"}};
}  // namespace

ControllerKind parse_controller_kind(const std::string& name)
{
  for (const auto& k : kKinds)
    if (name == k.name) return k.kind;
  std::string known;
  for (const auto& k : kKinds) known += std::string(known.empty() ? "" : ", ") + k.name;
  throw std::invalid_argument("unknown controller kind '" + name + "' (expected " + known + ")");
}

const char* to_string(ControllerKind kind)
{
  for (const auto& k : kKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

std::vector<std::string> controller_kinds()
{
  std::vector<std::string> out;
  for (const auto& k : kKinds) out.emplace_back(k.name);
  return out;
}

std::vector<std::string> baseline_kinds()
{
  std::vector<std::string> out;
  for (const auto& k : kKinds)
    if (k.kind != ControllerKind::kIrl) out.emplace_back(k.name);
  return out;
}

std::unique_ptr<Controller> make_baseline(ControllerKind kind, const InputBox& box)
{
  switch (kind) {
    case ControllerKind::kPlos:
      return std::make_unique<PlosController>(PlosParams{}, box);
    case ControllerKind::kNlgl:
      return std::make_unique<NlglController>(NlglParams{}, box);
    case ControllerKind::kBs:
      return std::make_unique<BacksteppingController>(BacksteppingParams{}, box);
    case ControllerKind::kNpfg:
      return std::make_unique<NpfgController>(NpfgControllerParams{}, box);
    case ControllerKind::kIrl:
      break;
  }
  throw std::invalid_argument("irl is not a baseline: a learned policy needs its weights");
}

std::unique_ptr<Controller> make_baseline(const std::string& kind, const InputBox& box)
{
  return make_baseline(parse_controller_kind(kind), box);
}

}  // namespace curvetrack::control
