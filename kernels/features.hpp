// Scene features, decided once per run and never per contact (architecture.md
// "Rules that keep it fast"): a kernel instantiated without a feature runs none of
// its arithmetic. One name per switch, used by every pass.
#pragma once

namespace bpm {

template <bool Shear, bool Bonds, bool Damping, bool Energy>
struct Features {
  static_assert(Shear || !Bonds, "bonds carry shear: Bonds implies Shear");
  // Shear forces anywhere (a friction above 0, or bonds): shear springs, torques and
  // rotation. Without it they are identically zero and skipped.
  static constexpr bool kShear = Shear;
  static constexpr bool kBonds = Bonds;      // intact bonds (of the run's bonded law) in the scene
  static constexpr bool kDamping = Damping;  // local damping alpha > 0
  static constexpr bool kEnergy = Energy;    // energy terms accumulated every step
};

}  // namespace bpm
