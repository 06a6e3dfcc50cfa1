#include "learning/irl_sample.hpp"

#include <cmath>
#include <stdexcept>

namespace curvetrack::learning {

namespace {
bool finite(const IrlSample& s)
{
  return s.e_start.allFinite() && s.e_end.allFinite() && std::isfinite(s.rho) && std::isfinite(s.interval) && s.interval > 0.0;
}
}  // namespace

BatchAssembler::BatchAssembler(std::size_t batch_size) : batch_size_(batch_size)
{
  if (batch_size == 0) throw std::invalid_argument("batch size must be >= 1");
}

void BatchAssembler::set_version(std::uint32_t version)
{
  if (version == version_) return;
  dropped_ += held_.size();
  held_.clear();
  version_ = version;
}

bool BatchAssembler::add(const IrlSample& sample)
{
  if (sample.policy_version != version_ || !finite(sample)) {
    ++dropped_;
    return false;
  }
  held_.push_back(sample);
  return true;
}

std::vector<IrlSample> BatchAssembler::take()
{
  const std::size_t n = std::min(batch_size_, held_.size());
  std::vector<IrlSample> out(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(n));
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(n));
  return out;
}

std::vector<IrlSample> samples_of_version(const std::vector<IrlSample>& all, std::uint32_t version, std::size_t* dropped)
{
  std::vector<IrlSample> out;
  for (const IrlSample& s : all)
    if (s.policy_version == version && finite(s)) out.push_back(s);
  if (dropped) *dropped = all.size() - out.size();
  return out;
}

}  // namespace curvetrack::learning
