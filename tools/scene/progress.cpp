#include "tools/scene/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include "engine/error.hpp"

namespace bpm::cli {

ProgressMode parse_progress_mode(const std::string& text, const std::string& field) {
  if (text == "auto") return ProgressMode::kAuto;
  if (text == "tty") return ProgressMode::kTty;
  if (text == "plain") return ProgressMode::kPlain;
  if (text == "none") return ProgressMode::kNone;
  throw Error(field + " = \"" + text + "\": is not a progress mode; use auto, tty, plain or none");
}

ProgressMode resolve_progress(ProgressMode mode, bool quiet) {
  if (quiet) return ProgressMode::kNone;
  if (mode != ProgressMode::kAuto) return mode;
  return isatty(fileno(stderr)) ? ProgressMode::kTty : ProgressMode::kPlain;
}

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

PhaseTicker::PhaseTicker(ProgressMode mode, std::string phase, bool announce)
    : mode_(mode), announce_(announce), phase_(std::move(phase)) {
  if (mode_ != ProgressMode::kTty && mode_ != ProgressMode::kPlain) return;
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    const auto every = std::chrono::duration<double>(mode_ == ProgressMode::kTty ? 1.0 : kPlainEverySeconds);
    while (!done_) {
      if (wake_.wait_for(lock, every, [this] { return done_; })) break;
      if (!stage_.empty()) print_locked(false);
    }
  });
}

PhaseTicker::~PhaseTicker() { finish(); }

void PhaseTicker::stage(const std::string& name) {
  if (!thread_.joinable()) return;
  std::lock_guard lock(mutex_);
  stage_ = name;
  stage_start_ = std::chrono::steady_clock::now();
  if (announce_ || mode_ == ProgressMode::kTty) print_locked(true);
}

void PhaseTicker::print_locked(bool new_stage) {
  if (mode_ == ProgressMode::kTty) {
    std::fprintf(stderr, "\r  %s: %s (%.0f s in it, %.0f s in all)      ", phase_.c_str(), stage_.c_str(),
                 seconds_since(stage_start_), seconds_since(start_));
  } else if (new_stage) {
    std::fprintf(stderr, "bpm2d: %s: %s (at %.0f s)\n", phase_.c_str(), stage_.c_str(), seconds_since(start_));
  } else {
    std::fprintf(stderr, "bpm2d: %s: %s, %.0f s in it (%.0f s in all)\n", phase_.c_str(), stage_.c_str(),
                 seconds_since(stage_start_), seconds_since(start_));
  }
  std::fflush(stderr);
}

void PhaseTicker::finish() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (mode_ == ProgressMode::kTty && !stage_.empty()) std::fprintf(stderr, "\n");
}

void Progress::update(const Simulation& sim, const History& h) {
  if ((mode_ != ProgressMode::kTty && mode_ != ProgressMode::kPlain) || h.rows() == 0) return;
  const bool tty = mode_ == ProgressMode::kTty;
  const auto now = std::chrono::steady_clock::now();
  if (first_step_ < 0) first_step_ = sim.step_count();
  const bool shear = test_ == "direct_shear";
  const bool lab = test_ != "none";
  double stress = 0, strain = 0;
  if (lab) {
    stress = h.column(shear ? "shear_stress" : test_ == "biaxial" ? "deviatoric_stress" : "stress").back();
    strain = h.column(shear ? "shear_displacement" : "axial_strain").back();
    // The peak is followed at every sample, not only at a display, so the one shown is
    // the one the summary reports.
    if (stress > peak_) {
      peak_ = stress;
      peak_time_ = now;
    }
  }
  const auto every = tty ? std::chrono::milliseconds(200) : std::chrono::milliseconds(long(1000 * kPlainEverySeconds));
  if (now - last_ < every) return;
  const double since_last = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  // Toward the post-peak stop at stop_fraction of the peak: 0 at the peak, 1 at the stop.
  const double drop = std::max(1 - stop_fraction_, 1e-9);
  const double fraction = lab && peak_ > 0 ? std::clamp((peak_ - stress) / (drop * peak_), 0.0, 1.0) : 0.0;
  const double secs = std::chrono::duration<double>(now - start_).count();
  const double rate = sim.n_particles() * double(sim.step_count() - first_step_) / std::max(secs, 1e-9);
  // ETA: once the post-peak drop is under way, from its pace; before, the time to the
  // strain limit at the present loading pace (failure usually comes sooner).
  char eta[48] = "ETA --";
  if (fraction > 0.05) {
    const double since = std::chrono::duration<double>(now - peak_time_).count();
    std::snprintf(eta, sizeof eta, "ETA %.0f s", since * (1 - fraction) / fraction);
  } else if (lab && limit_ > 0 && strain > last_strain_) {
    const double pace = (strain - last_strain_) / std::max(since_last, 1e-9);
    std::snprintf(eta, sizeof eta, "limit in %.0f s", std::max(limit_ - strain, 0.0) / pace);
  }
  last_strain_ = strain;
  std::fprintf(stderr, "%s test step %lld  %s %.4g%s  stress %.4g MPa (peak %.4g)  %.1f M p-steps/s  post-peak %3.0f%% of the drop to %.0f%%  %s%s",
               tty ? "\r " : "bpm2d:", static_cast<long long>(sim.step_count() - first_step_),
               shear ? "disp" : "strain", shear ? strain * 1e3 : strain * 100, shear ? " mm" : "%", stress / 1e6,
               peak_ / 1e6, rate / 1e6, 100 * fraction, 100 * stop_fraction_, eta, tty ? "  " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (mode_ == ProgressMode::kTty && printed_) std::fprintf(stderr, "\n");
}

}  // namespace bpm::cli
