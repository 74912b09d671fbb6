#include "tools/scene/frame_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>


namespace bpm::cli {
namespace {
std::int64_t plus_saturated(std::int64_t a, std::int64_t b) {
  std::int64_t out;
  return __builtin_add_overflow(a, b, &out) ? (b > 0 ? INT64_MAX : INT64_MIN) : out;
}
// Twice the interval, capped at 2^50 (far beyond any test); one already above the cap
// is kept, and the doubling cannot overflow.
std::int64_t doubled_capped(std::int64_t every) {
  constexpr std::int64_t kCap = std::int64_t(1) << 50;
  return every > kCap / 2 ? std::max(every, kCap) : 2 * every;
}
}  // namespace

FrameSchedule::FrameSchedule(std::int64_t target, std::int64_t every_steps, std::int64_t every_cracks)
    : target_(std::max<std::int64_t>(target, 2)),
      every_steps_(std::max<std::int64_t>(every_steps, 1)),
      every_cracks_(std::max<std::int64_t>(every_cracks, 1)) {}

bool FrameSchedule::due(std::int64_t step, std::int64_t cracks) const {
  return held_.empty() || step >= next_step_ || cracks >= next_cracks_;
}

std::vector<std::size_t> FrameSchedule::add(const FrameCandidate& c) {
  held_.push_back(c);
  std::vector<std::size_t> dropped;
  if (held_.size() >= static_cast<std::size_t>(2 * target_)) {
    dropped = thin_to(static_cast<std::size_t>(target_));
    // Half as many candidates per unit of the test from here on; the step interval
    // cannot overflow (it is capped far beyond any test's length).
    every_steps_ = doubled_capped(every_steps_);
    every_cracks_ = doubled_capped(every_cracks_);
  }
  // Saturated: a scene's frames_every may be any positive integer up to 2^63 - 1 ("one
  // frame only"), and a signed overflow here would be undefined.
  next_step_ = plus_saturated(c.step, every_steps_);
  next_cracks_ = plus_saturated(static_cast<std::int64_t>(c.cracks), every_cracks_);
  return dropped;
}

std::vector<std::size_t> FrameSchedule::finish() {
  return thin_to(std::min(held_.size(), static_cast<std::size_t>(target_)));
}

std::vector<std::size_t> FrameSchedule::thin_to(std::size_t keep) {
  const std::vector<std::size_t> kept = select(held_, keep);
  std::vector<std::size_t> dropped;
  std::vector<FrameCandidate> rest;
  std::size_t k = 0;
  for (std::size_t i = 0; i < held_.size(); ++i) {
    if (k < kept.size() && kept[k] == i) {
      rest.push_back(held_[i]);
      ++k;
    } else {
      dropped.push_back(i);
    }
  }
  held_ = std::move(rest);
  return dropped;
}

std::vector<std::size_t> FrameSchedule::select(const std::vector<FrameCandidate>& c, std::size_t keep) {
  const std::size_t n = c.size();
  if (keep >= n) {
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }
  if (keep == 0) return {};
  if (keep == 1) return {n - 1};
  // The measure: each part scaled by its span over the candidates (a part that does not
  // move, e.g. no cracks yet, counts for nothing).
  const double p0 = c.front().progress, p_span = c.back().progress - p0;
  const double c0 = c.front().cracks, c_span = c.back().cracks - c0;
  std::vector<double> m(n);
  for (std::size_t i = 0; i < n; ++i)
    m[i] = (p_span > 0 ? (c[i].progress - p0) / p_span : 0) + (c_span > 0 ? (c[i].cracks - c0) / c_span : 0);
  // Neither part moved: spaced by steps.
  if (!(m.back() > 0))
    for (std::size_t i = 0; i < n; ++i) m[i] = double(c[i].step - c.front().step);
  std::vector<std::size_t> out = {0};
  for (std::size_t j = 1; j + 1 < keep; ++j) {
    const double t = m.back() * double(j) / double(keep - 1);
    // After the previous pick, leaving a candidate for each pick still to come.
    const std::size_t lo = out.back() + 1, hi = n - 1 - (keep - 1 - j);
    // m rises along the candidates: walk forward while the next one is nearer (linear in
    // all, for the 100000 frames a scene may ask).
    std::size_t best = lo;
    while (best < hi && std::abs(m[best + 1] - t) <= std::abs(m[best] - t)) ++best;
    out.push_back(best);
  }
  out.push_back(n - 1);
  return out;
}

}  // namespace bpm::cli
