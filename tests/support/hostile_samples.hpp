// Malformed samples of every topic type, from a seed: what a hostile or broken participant of the
// domain could write. Each sample carries one defect that the receiver must refuse (a bad stamp,
// NaN or inf, a number of 1e300, an undefined code, a sequence or string over its limit, a policy
// basis the controller does not have), on top of noise that it must survive (random bytes in
// strings, empty sequences). The fields are filled by the generated fill() of sample_messages.hpp,
// so every field of every type can carry the defect.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "dds/sample_rules.hpp"
#include "support/sample_messages.hpp"

namespace curvetrack::test {

enum class Defect : std::uint8_t {
  stamp,       // nanosec >= 1e9, sec before the epoch, or a sec in 2036..2038 (far beyond any clock)
  non_finite,  // NaN, +inf, -inf
  huge,        // +-1e300, +-DBL_MAX, +-1e13: finite, beyond every limit of dds/sample_rules.hpp
  code,        // a status/kind/level/gusts code the IDL does not define
  text,        // a string longer than sample_limits::kStringLength
  oversized,   // a sequence one element over its limit
  basis,       // Policy: a basis name the controller does not know, or weights of the wrong size
};
constexpr std::size_t kDefects = 7;
inline const char* defect_name(Defect d)
{
  static const char* const names[kDefects] = {"stamp", "non_finite", "huge", "code", "text", "oversized", "basis"};
  return names[static_cast<std::size_t>(d)];
}

// How often each defect is chosen (relative; a type without a field for it skips it). Oversized
// sequences are rare: a Path one sample over the limit is 4 MB on the wire.
constexpr std::array<unsigned, kDefects> kDefectWeights = {300, 300, 300, 200, 40, 1, 100};

// The limit of a sequence by its field name (dds/sample_rules.hpp); 0: none.
inline std::size_t sequence_limit(const char* field)
{
  namespace lim = dds::sample_limits;
  if (!std::strcmp(field, "waypoints") || !std::strcmp(field, "control_points")) return lim::kPathPoints;
  if (!std::strcmp(field, "samples")) return lim::kPathSamples;
  if (!std::strcmp(field, "weights") || !std::strcmp(field, "basis_params")) return lim::kPolicySize;
  if (!std::strcmp(field, "counters")) return lim::kCounters;
  return 0;
}

// A filler for fill(): valid values from a SampleFiller, noise from its own generator, and the
// defect at the target-th field that can carry it (target < 0: none, only counting).
class HostileFiller {
 public:
  HostileFiller(std::uint32_t seed, Defect defect, long target)
      : base_(seed), rng_(seed * 0x9E3779B97F4A7C15ull + 7u), defect_(defect), target_(target)
  {}

  // Fields seen so far that can carry each defect.
  std::array<long, kDefects> capable{};

  double real()
  {
    const double valid = base_.real();
    if (hit(Defect::non_finite)) {
      const double v[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
      return v[next() % 3];
    }
    if (hit(Defect::huge)) {
      const double v[] = {1e300, -1e300, std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                          1e13,  -1e13};
      return v[next() % 6];
    }
    return valid;
  }
  bool flag() { return base_.flag(); }
  template <class T>
  T integer()
  {
    return base_.integer<T>();
  }
  std::int32_t sec()
  {
    const std::int32_t valid = base_.sec();
    if (hit(Defect::stamp)) {
      const std::uint64_t variant = next() % 3;
      if (variant == 0) return -1 - static_cast<std::int32_t>(next() % 2000000000u);
      if (variant == 1) return 2100000000 + static_cast<std::int32_t>(next() % 47483647u);  // 2036..2038
      nanosec_defect_ = true;  // the defect goes into this stamp's nanosec
    }
    return valid;
  }
  std::uint32_t nanosec()
  {
    const std::uint32_t valid = base_.nanosec();
    if (nanosec_defect_) {
      nanosec_defect_ = false;
      return 1000000000u + static_cast<std::uint32_t>(next() % 3294967295u);
    }
    return valid;
  }
  std::uint8_t code()
  {
    const std::uint8_t valid = base_.code();
    if (hit(Defect::code)) return static_cast<std::uint8_t>(16 + next() % 240);  // no type defines a code above 4
    return valid;
  }
  std::string text()
  {
    std::string valid = base_.text();
    if (hit(Defect::text)) return random_bytes(dds::sample_limits::kStringLength + 1 + next() % 4096);
    if (next() % 4 == 0) return random_bytes(next() % 65);  // noise: any bytes, the empty string too
    return valid;
  }
  std::size_t length(const char* sequence)
  {
    const std::size_t valid = base_.length(sequence);
    const std::size_t limit = sequence_limit(sequence);
    if (limit > 0 && hit(Defect::oversized)) return limit + 1;
    if (next() % 4 == 0) return 0;  // noise: empty
    return valid;
  }

  std::uint64_t next()
  {
    rng_ = rng_ * 6364136223846793005ull + 1442695040888963407ull;
    return rng_ >> 33;
  }

 private:
  // Counts a field that can carry d; true if it is the one that gets the defect.
  bool hit(Defect d)
  {
    const long index = capable[static_cast<std::size_t>(d)]++;
    last_hit_ = target_ >= 0 && d == defect_ && index == target_;
    return last_hit_;
  }
  std::string random_bytes(std::size_t n)
  {
    std::string s(n, ' ');
    for (char& c : s) c = static_cast<char>(1 + next() % 255);  // a CDR string ends at its first NUL
    return s;
  }

  SampleFiller base_;
  std::uint64_t rng_;
  Defect defect_;
  long target_;
  bool last_hit_ = false;
  bool nanosec_defect_ = false;
};

template <class Msg>
struct HostileSample {
  Msg msg;
  Defect defect;
};

// The k-th malformed sample of Msg for seed: the same on every machine.
template <class Msg>
HostileSample<Msg> make_hostile_sample(std::uint32_t seed, std::uint32_t k)
{
  namespace msg = curvetrack_msgs::msg;
  const std::uint32_t sample_seed = seed * 2654435761u ^ (k * 40503u + 0x5bd1e995u);
  // First pass: which fields can carry which defect (the noise is the same in both passes, so
  // the second pass meets the same fields up to the chosen one).
  Msg probe;
  HostileFiller counter(sample_seed, Defect::stamp, -1);
  fill(probe, counter);
  std::array<long, kDefects> capable = counter.capable;
  capable[static_cast<std::size_t>(Defect::basis)] = std::is_same_v<Msg, msg::Policy> ? 1 : 0;
  unsigned total = 0;
  for (std::size_t d = 0; d < kDefects; ++d)
    if (capable[d] > 0) total += kDefectWeights[d];
  std::uint64_t pick = counter.next() % total;
  std::size_t chosen = 0;
  for (std::size_t d = 0; d < kDefects; ++d) {
    if (capable[d] == 0) continue;
    if (pick < kDefectWeights[d]) {
      chosen = d;
      break;
    }
    pick -= kDefectWeights[d];
  }
  const Defect defect = static_cast<Defect>(chosen);
  const long target = static_cast<long>(counter.next() % static_cast<std::uint64_t>(capable[chosen]));
  HostileSample<Msg> out{Msg{}, defect};
  HostileFiller filler(sample_seed, defect, defect == Defect::basis ? -1 : target);
  fill(out.msg, filler);
  if constexpr (std::is_same_v<Msg, msg::Gnss>) out.msg.fix(true);  // without a fix its fields are not read
  if constexpr (std::is_same_v<Msg, msg::LearnerStatus>)            // +inf is a singular batch's condition number
    if (out.msg.condition_number() == std::numeric_limits<double>::infinity())
      out.msg.condition_number(std::numeric_limits<double>::quiet_NaN());
  if constexpr (std::is_same_v<Msg, msg::Policy>) {
    if (defect == Defect::basis) {
      // A name the controller does not have, or a known one with the wrong number of weights.
      const char* const names[] = {"trig9 ", "TRIG9", "trig", "trig99", "", "trig9\n", "../trig9"};
      const std::uint64_t variant = filler.next() % 9;
      if (variant < 7) {
        out.msg.basis(names[variant]);
      } else {
        out.msg.basis(variant == 7 ? "trig9" : "trig10");
        std::size_t n = filler.next() % 21;
        if (n == 9 || n == 10) n = 0;
        out.msg.weights().assign(n, 1.0);
      }
    }
  }
  return out;
}

}  // namespace curvetrack::test
