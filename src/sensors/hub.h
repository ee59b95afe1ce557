#pragma once
// The device hub between the sensors and the host: every sample reaches the host after a
// per-link latency plus uniform jitter, and may be dropped (probability per sample). A HubLink
// keeps the samples in flight in a fixed ring, so Push/Latest never allocate; randomness comes
// from a seeded stream, so a run is reproducible. On hardware the same assembler is fed by the
// real hub's timestamps and these links are not used.

#include <array>
#include <cstdint>

#include "core/rng.h"

namespace omniumi::sensors {

struct HubLinkSpec {
  double latency_s = 0.0;         // fixed transport delay
  double jitter_s = 0.0;          // extra delay, uniform in [0, jitter]
  double drop_probability = 0.0;  // per sample
};

// Latency bursts of the whole hub (a USB or network stall): a Poisson process of rate_hz, each
// burst lasting an exponential time of mean duration_s, during which every sample sent is
// delayed by latency_s more. Seeded; Delay(t) must be asked with non-decreasing t.
struct HubBurstSpec {
  double rate_hz = 0.0;  // 0: none
  double duration_s = 0.05;
  double latency_s = 0.05;
};
class HubBursts {
 public:
  HubBursts(const HubBurstSpec& spec, std::uint64_t seed, std::uint64_t episode)
      : latency_s_(spec.latency_s),
        events_(spec.rate_hz, spec.duration_s, core::Rng(seed, episode, "hub_bursts")) {}
  // The extra delay of a sample sent at t.
  double Delay(double t) { return events_.Active(t) ? latency_s_ : 0.0; }
  [[nodiscard]] long bursts() const { return events_.events(); }

 private:
  double latency_s_;
  core::PoissonEvents events_;
};

template <typename T, long kCapacity = 64>
class HubLink {
 public:
  HubLink(const HubLinkSpec& spec, std::uint64_t seed, std::uint64_t episode, const char* stream)
      : spec_(spec), rng_(seed, episode, stream) {}

  // A sample taken at t_sample by the device, delayed by extra_delay_s on top of the link's
  // (a latency burst of the hub). Returns false if the hub dropped it.
  bool Push(double t_sample, const T& value, double extra_delay_s = 0.0) {
    ++sent_;
    if (spec_.drop_probability > 0.0 && rng_.Uniform() < spec_.drop_probability) {
      ++dropped_;
      return false;
    }
    const double arrival =
        t_sample + spec_.latency_s + spec_.jitter_s * rng_.Uniform() + extra_delay_s;
    Slot& s = ring_[static_cast<size_t>(head_ % kCapacity)];
    s = {t_sample, arrival, sent_, value};
    ++head_;
    return true;
  }

  // Newest sample that has arrived by t_now (arrivals may be out of order under jitter: the one
  // with the latest sample time wins). nullptr if none yet.
  struct Slot {
    double t_sample = 0.0, t_arrival = 0.0;
    std::uint64_t seq = 0;
    T value{};
  };
  const Slot* Latest(double t_now) const {
    const Slot* best = nullptr;
    const long n = head_ < kCapacity ? head_ : kCapacity;
    for (long i = 0; i < n; ++i) {
      const Slot& s = ring_[static_cast<size_t>((head_ - 1 - i) % kCapacity)];
      if (s.t_arrival <= t_now && (!best || s.t_sample > best->t_sample)) best = &s;
    }
    return best;
  }
  [[nodiscard]] std::uint64_t sent() const { return sent_; }
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  HubLinkSpec spec_;
  core::Rng rng_;
  std::array<Slot, static_cast<size_t>(kCapacity)> ring_{};
  long head_ = 0;
  std::uint64_t sent_ = 0, dropped_ = 0;
};

}  // namespace omniumi::sensors
