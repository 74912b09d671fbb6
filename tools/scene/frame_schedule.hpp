// Which frames a run keeps: exactly `--frames` of them, the first and the last state
// among them, spaced by what happens rather than by steps alone (issue #39 item 5).
//
// A test's length is not known when it starts (its stop comes after a peak nobody can
// predict), so frames are taken as candidates at twice the density wanted and thinned:
// a candidate falls due every `every_steps` steps or every `every_cracks` new cracks,
// whichever comes first; when 2N candidates are held, N of them are kept and both
// intervals double; at the end, N are kept. The kept ones are those nearest to N evenly
// spaced values of the measure  m = progress / progress_final + cracks / cracks_final,
// where progress is the test's own (axial strain, shear displacement, or steps), so
// half the frames follow the loading and half the cracking: denser where bonds break,
// around the peak and the failure. Steps, strain and cracks decide, never the clock:
// the frames depend only on the inputs.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace bpm::cli {

struct FrameCandidate {
  std::int64_t step = 0;
  double progress = 0;   // axial strain, shear displacement, or steps: nondecreasing
  double cracks = 0;     // cracks formed so far
};

class FrameSchedule {
 public:
  // target: frames wanted (at least 2: the first and the last state); every_steps: the
  // first candidate interval; every_cracks: the first crack interval (at least 1).
  FrameSchedule(std::int64_t target, std::int64_t every_steps, std::int64_t every_cracks);

  // Whether a candidate frame falls due now (the first state is always one).
  bool due(std::int64_t step, std::int64_t cracks) const;
  // Records the candidate just written; returns the indices (into the candidates held,
  // ascending) of those to drop now, to keep at most 2 * target of them.
  std::vector<std::size_t> add(const FrameCandidate& c);
  // The indices to drop at the end so that exactly min(target, held) remain; the last
  // candidate held must be the final state.
  std::vector<std::size_t> finish();

  const std::vector<FrameCandidate>& held() const { return held_; }
  std::int64_t every_steps() const { return every_steps_; }
  std::int64_t next_step() const { return next_step_; }
  std::int64_t target() const { return target_; }

  // The indices of `keep` candidates among `c` nearest to evenly spaced values of the
  // measure (the first and the last always among them), ascending.
  static std::vector<std::size_t> select(const std::vector<FrameCandidate>& c, std::size_t keep);

 private:
  std::vector<std::size_t> thin_to(std::size_t keep);
  std::int64_t target_, every_steps_, every_cracks_;
  std::int64_t next_step_ = 0, next_cracks_ = 0;
  std::vector<FrameCandidate> held_;
};

}  // namespace bpm::cli
