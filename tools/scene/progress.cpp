#include "tools/scene/progress.hpp"

#include <algorithm>
#include <cstdio>

namespace bpm::cli {

void Progress::update(const Simulation& sim, const History& h) {
  if (!enabled_ || h.rows() == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (first_step_ < 0) first_step_ = sim.step_count();
  if (now - last_ < std::chrono::milliseconds(200)) return;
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
    // Toward the post-peak stop at 80% of the peak: 0 at the peak, 1 at the stop.
    fraction = peak_ > 0 ? std::clamp((peak_ - stress) / (0.2 * peak_), 0.0, 1.0) : 0.0;
  }
  const double secs = std::chrono::duration<double>(now - start_).count();
  const double rate = sim.n_particles() * double(sim.step_count() - first_step_) / std::max(secs, 1e-9);
  // ETA only once the post-peak drop is under way: before the peak nothing says how
  // far away failure is.
  char eta[32] = "ETA --";
  if (fraction > 0.05) {
    const double since = std::chrono::duration<double>(now - peak_time_).count();
    std::snprintf(eta, sizeof eta, "ETA %.0f s", since * (1 - fraction) / fraction);
  }
  std::fprintf(stderr, "\r  step %lld  %s %.4g%s  stress %.4g MPa (peak %.4g)  %.1f M p-steps/s  post-peak %3.0f%% %s  ",
               static_cast<long long>(sim.step_count()), shear ? "disp" : "strain",
               shear ? strain * 1e3 : strain * 100, shear ? " mm" : "%", stress / 1e6, peak_ / 1e6,
               rate / 1e6, 100 * fraction, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace bpm::cli
