#include "control/controller_factory.hpp"

#include <stdexcept>

namespace curvetrack::control {

std::unique_ptr<Controller> make_baseline(const std::string& kind, const InputBox& box)
{
  if (kind == "plos") return std::make_unique<PlosController>(PlosParams{}, box);
  if (kind == "nlgl") return std::make_unique<NlglController>(NlglParams{}, box);
  if (kind == "bs") return std::make_unique<BacksteppingController>(BacksteppingParams{}, box);
  throw std::invalid_argument("unknown baseline controller '" + kind + "' (expected plos, nlgl or bs)");
}

std::vector<std::string> controller_kinds() { return {"irl", "plos", "nlgl", "bs"}; }

}  // namespace curvetrack::control
