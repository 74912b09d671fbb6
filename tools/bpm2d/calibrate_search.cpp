#include "calibrate_search.hpp"

#include <algorithm>
#include <string_view>

#include "engine/error.hpp"
#include "kernels/det_math.hpp"
#include "run_results.hpp"

namespace bpm::cli {

Material apply(const Material& m0, const Factors& f) {
  Material m = m0;
  m.name = m0.name + "_calibrated";
  constexpr double kDeg = 0.017453292519943295;
  for_each_material_param(m, [&](const ParamInfo& p, Real& v) {
    if (p.role == ParamRole::kFrictionAngle) {
      // Its tangent scaled; a start of 0 stays 0 (no Coulomb term to raise), and a move
      // stops at kMaxFrictionAngle (or at the start's angle, if that was already above it).
      const double t = det::sin(v * kDeg) / det::cos(v * kDeg) * f.friction;
      if (v > 0) v = std::min(det::atan2(t, 1.0) / kDeg, std::max<double>(v, kMaxFrictionAngle));
    } else if (p.role == ParamRole::kSlitFraction) {
      v = std::clamp<double>(v + f.slit, 0, std::max<double>(v, kMaxSlitFraction));
    } else if (p.role != ParamRole::kNone) {
      v *= f.of(p.role);
    }
  });
  return m;
}

// Every property a target asks for was measured.
bool measured(const CalibrateOptions& o, const Measured& m) {
  return (!(asked(o.e_gpa) || asked(o.nu)) || std::isfinite(m.e)) && (!asked(o.ucs_mpa) || std::isfinite(m.ucs)) &&
         (!asked(o.bts_mpa) || std::isfinite(m.bts));
}

// The worst error over the targets, in units of each one's tolerance (<= 1: converged).
double worst_error(const CalibrateOptions& o, const Measured& m) {
  double w = 0;
  auto rel = [&](double target, double got) {
    if (asked(target)) w = std::max(w, std::abs(got / target - 1) / o.tolerance);
  };
  rel(o.e_gpa, m.e);
  rel(o.ucs_mpa, m.ucs);
  rel(o.bts_mpa, m.bts);
  if (asked(o.nu)) w = std::max(w, std::abs(m.nu - o.nu) / o.nu_tolerance);
  return std::isfinite(w) ? w : INFINITY;
}

// The bonded law's shear-to-tensile strength ratio (the means its material uses:
// pb_shear_mean / pb_tensile_mean, fj_cohesion_mean / fj_tensile_mean).
double shear_to_tensile(const Material& m) {
  double shear = 0, tensile = 0;
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
    if (!material_uses(m, p) || !std::string_view(p.name).ends_with("_mean")) return;
    if (p.role == ParamRole::kShearStrength) shear += v;
    if (p.role == ParamRole::kStrength) tensile += v;
  });
  return shear / tensile;
}

// The start's value of the parameter with that role that its laws use (NaN: none has one).
double role_value(const Material& m, ParamRole role) {
  double out = NAN;
  for_each_material_param(m, [&](const ParamInfo& p, const Real& v) {
    if (p.role == role && material_uses(m, p)) out = v;
  });
  return out;
}

constexpr double kMaxLogStep = 1.0986;     // ln 3: the moduli and strengths move at most 3x an iteration
constexpr double kMaxLogRatioStep = 0.182; // ln 1.2: the ratios at most 1.2x (the responses couple)
// The ranges a move keeps the ratios in (beyond them the model's response is out of what
// a parallel-bond material gives): kn/ks of contacts and bonds, the bond shear-to-tensile
// strength ratio.
constexpr double kRatioLo = 0.5, kRatioHi = 20, kStrengthRatioLo = 0.1, kStrengthRatioHi = 10;

// A secant slope from the last two iterations, or `had`. The properties carry the
// specimens' scatter (a few % from seed to seed, and each iteration's genesis differs),
// so only a move of more than 10% is read (its signal is above the scatter), and the
// slope stays within a factor 2 of `prior`, the model's own law.
double secant(bool have, double dx, double dy, double had, double prior) {
  if (!have || std::abs(dx) < 0.1) return had;
  const double slope = dy / dx;
  return std::isfinite(slope) ? std::clamp(slope, 0.5 * prior, 2 * prior) : had;
}

// The next factors, by stages folded into one step: E from the moduli (linear), nu from
// kn/ks, the strength level from BTS (or UCS), and with both, UCS/BTS from tau_c/sigma_c.
// Throws an Error naming the target when it has moved out of reach.
Factors next_factors(const CalibrateOptions& o, const Material& m0, const Factors& f, const Measured& m, Search& s) {
  Factors n = f;
  const bool have = s.have_prev;
  if (asked(o.nu)) {
    s.nu_slope = secant(have, det::log(f.ratio / s.prev.ratio), m.nu - s.prev_m.nu, s.nu_slope, Search{}.nu_slope);
    // E's response to kn/ks from the last step, once E's own share (the moduli) is taken out.
    const double dr = have ? det::log(f.ratio / s.prev.ratio) : 0;
    if (have && std::abs(dr) > 0.1) {
      const double a = (det::log(m.e / s.prev_m.e) - det::log(f.modulus / s.prev.modulus)) / dr;
      if (std::isfinite(a)) s.e_ratio_slope = std::clamp(a, -1.6, -0.4);
    }
    const double want = (o.nu - m.nu) / s.nu_slope;
    n.ratio = f.ratio * det::exp(std::clamp(want, -kMaxLogRatioStep, kMaxLogRatioStep));
    // Every stiffness ratio the material's laws read stays within [kRatioLo, kRatioHi].
    double lo = 0, hi = HUGE_VAL;
    std::string ratios;
    for_each_material_param(m0, [&](const ParamInfo& p, const Real& v) {
      if (p.role != ParamRole::kStiffnessRatio || !material_uses(m0, p)) return;
      lo = std::max(lo, kRatioLo / v);
      hi = std::min(hi, kRatioHi / v);
      ratios += (ratios.empty() ? "" : ", ") + std::string(p.name) + " " + number(v * f.ratio);
    });
    // Out of reach: already at a bound and asked past it, or asked more than 2x past one.
    const double needed = f.ratio * det::exp(want);
    if ((n.ratio < lo && f.ratio <= lo * 1.0001) || (n.ratio > hi && f.ratio >= hi * 0.9999) || needed < lo / 2 ||
        needed > 2 * hi)
      throw Error("--target-nu " + number(o.nu) + ": out of reach: nu = " + number(m.nu) +
                  " with the stiffness ratios at their bound (" + ratios + "; the model keeps them in [" + number(kRatioLo) + ", " +
                  number(kRatioHi) + "]); ask a nu nearer " + number(m.nu));
    n.ratio = std::clamp(n.ratio, lo, hi);
  }
  // E from the moduli (proportional), less what the kn/ks move will do to it.
  if (asked(o.e_gpa))
    n.modulus = f.modulus * o.e_gpa / m.e * det::exp(-s.e_ratio_slope * det::log(n.ratio / f.ratio));
  const bool bts = asked(o.bts_mpa), ucs = asked(o.ucs_mpa);
  if (bts || ucs) {
    // The strength level: both strengths by one factor, toward BTS when asked, else UCS.
    const double level = std::sqrt(f.tensile * f.shear), prev_level = have ? std::sqrt(s.prev.tensile * s.prev.shear) : level;
    const double got = bts ? m.bts : m.ucs, prev_got = bts ? s.prev_m.bts : s.prev_m.ucs;
    s.strength_power =
        secant(have, det::log(level / prev_level), det::log(got / prev_got), s.strength_power, Search{}.strength_power);
    const double step = std::clamp(det::log((bts ? o.bts_mpa : o.ucs_mpa) / got) / s.strength_power, -kMaxLogStep, kMaxLogStep);
    double ratio = f.shear / f.tensile;  // tau_c / sigma_c over the start's
    if (bts && ucs) {
      const double prev_ratio = have ? s.prev.shear / s.prev.tensile : ratio;
      const double d_ratio_of_strengths = det::log((m.ucs / m.bts) / (s.prev_m.ucs / s.prev_m.bts));
      s.ratio_power = secant(have, det::log(ratio / prev_ratio), d_ratio_of_strengths, s.ratio_power, Search{}.ratio_power);
      // A slit move of more than 0.05 is read (the ratio unchanged by it: one lever a step).
      // Slits raise UCS/BTS only where the unbonded joints' compression and friction keep
      // the specimen's structure; where they lowered it, no slit fraction reaches the target.
      if (have && std::abs(f.slit - s.prev.slit) > 0.05 && std::isfinite(d_ratio_of_strengths)) {
        const double power = d_ratio_of_strengths / (f.slit - s.prev.slit);
        if (!(power > 0))
          throw Error("--target-ucs " + number(o.ucs_mpa) + " with --target-bts " + number(o.bts_mpa) + ": out of reach: "
                      "UCS/BTS = " + number(m.ucs / m.bts) + " measured with the shear-to-tensile strength ratio at its "
                      "bound " + number(kStrengthRatioHi) + ", and a slit fraction raised by " +
                      number(f.slit - s.prev.slit) + " lowered UCS/BTS (from " + number(s.prev_m.ucs / s.prev_m.bts) +
                      "); ask UCS and BTS nearer the measured ratio, or change what the calibration does not move "
                      "(fj_install_gap, fj_friction, fj_elements)");
        s.slit_power = std::clamp(power, 0.5 * Search{}.slit_power, 2 * Search{}.slit_power);
      }
      const double needed_log = det::log((o.ucs_mpa / o.bts_mpa) / (m.ucs / m.bts));
      const double want = needed_log / s.ratio_power;
      const double start_ratio = shear_to_tensile(m0);
      const double absolute = ratio * det::exp(want) * start_ratio;
      const double start_slit = role_value(m0, ParamRole::kSlitFraction);
      const bool slits = std::isfinite(start_slit);  // the law has a slit fraction to raise
      if (slits && want > 0 && ratio * start_ratio >= kStrengthRatioHi * 0.9999) {
        // The strengths' ratio at its bound: the rest of the way by slits, which weaken
        // compression less than tension (broken-off joints still carry compression).
        if (start_slit + f.slit >= kMaxSlitFraction * 0.9999)
          throw Error("--target-ucs " + number(o.ucs_mpa) + " with --target-bts " + number(o.bts_mpa) + ": out of reach: "
                      "UCS/BTS = " + number(o.ucs_mpa / o.bts_mpa) + " asked, " + number(m.ucs / m.bts) + " measured "
                      "with the shear-to-tensile strength ratio at its bound " + number(kStrengthRatioHi) +
                      " and the slit fraction at " + number(kMaxSlitFraction) + "; ask UCS and BTS nearer the measured ratio");
        n.slit = f.slit + std::clamp(needed_log / s.slit_power, 0.0, 0.2);
      } else {
        ratio *= det::exp(std::clamp(want, -kMaxLogRatioStep, kMaxLogRatioStep));
        const bool past = absolute < kStrengthRatioLo / 2 || (absolute > 2 * kStrengthRatioHi && !slits);
        if (past || ratio * start_ratio < kStrengthRatioLo || (ratio * start_ratio > kStrengthRatioHi && !slits))
          throw Error("--target-ucs " + number(o.ucs_mpa) + " with --target-bts " + number(o.bts_mpa) + ": out of reach: "
                      "UCS/BTS = " + number(o.ucs_mpa / o.bts_mpa) + " asked, " + number(m.ucs / m.bts) + " measured; the "
                      "bonded law \"" + m0.bond_model + "\" would need a shear-to-tensile strength ratio of " + number(absolute) +
                      ", outside [" + number(kStrengthRatioLo) + ", " + number(kStrengthRatioHi) +
                      "]; ask UCS and BTS nearer the measured ratio, or one of them");
        ratio = std::min(ratio, kStrengthRatioHi / start_ratio);
        // The friction angle's tangent moves with the ratio (both raise UCS over BTS).
        n.friction = f.friction * ratio / (f.shear / f.tensile);
      }
    }
    const double new_level = level * det::exp(step);
    n.tensile = new_level / std::sqrt(ratio);
    n.shear = new_level * std::sqrt(ratio);
  }
  s.have_prev = true;
  s.prev = f;
  s.prev_m = m;
  return n;
}

}  // namespace bpm::cli
