#include "tools/scene/progress.hpp"

#include <algorithm>
#include <cstdio>

namespace bpm::cli {

void Progress::update(const Simulation& sim, const History& h) {
  if (!enabled_ || h.rows() == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_step_ < 0) first_step_ = sim.step_count();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  const double since_last = std::chrono::duration<double>(now - last_).count();
  last_ = now;
  const bool shear = test_ == "direct_shear";
  const bool lab = test_ != "none";
  double stress = 0, strain = 0, fraction = 0;
  if (lab) {
    stress = h.column(shear ? "shear_stress" : test_ == "biaxial" ? "deviatoric_stress" : "stress").back();
    strain = h.column(shear ? "shear_displacement" : "axial_strain").back();
    if (stress > peak_) {
      peak_ = stress;
      peak_time_ = now;
    }
    // Toward the post-peak stop at stop_fraction of the peak: 0 at the peak, 1 at the stop.
    const double drop = std::max(1 - stop_fraction_, 1e-9);
    fraction = peak_ > 0 ? std::clamp((peak_ - stress) / (drop * peak_), 0.0, 1.0) : 0.0;
  }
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
  std::fprintf(stderr, "\r  test step %lld  %s %.4g%s  stress %.4g MPa (peak %.4g)  %.1f M p-steps/s  post-peak %3.0f%% of the drop to %.0f%%  %s  ",
               static_cast<long long>(sim.step_count() - first_step_), shear ? "disp" : "strain",
               shear ? strain * 1e3 : strain * 100, shear ? " mm" : "%", stress / 1e6, peak_ / 1e6,
               rate / 1e6, 100 * fraction, 100 * stop_fraction_, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace bpm::cli
