// Materials and the per-pair constants derived from them once per run, so the
// force pass reads a small table instead of combining materials per contact.
#pragma once
#include <string>
#include <vector>

#include "../kernels/config.hpp"

namespace bpm {

struct Material {
  std::string name = "default";
  Real density = 3000;           // kg/m3
  Real contact_modulus = 12e9;   // Ec, Pa: kn_ball = 2 t Ec
  Real kn_over_ks = 1.7;
  Real friction = 0.5;           // mu
  // Parallel bond (physics.md "Parallel bond").
  Real pb_radius_multiplier = 1.4;  // lambda
  Real pb_modulus = 1.7e9;          // Ebar, Pa
  Real pb_kn_over_ks = 3.0;
  Real pb_tensile_mean = 50e6, pb_tensile_std = 5e6;  // sigma_c, Pa
  Real pb_shear_mean = 50e6, pb_shear_std = 5e6;      // tau_c, Pa
};

// The study's Table 1 concrete (../shared/paper): Ec 12 GPa, kn/ks 1.7, mu 0.5,
// lambda 1.4, Ebar 1.7 GPa, kbar_n/kbar_s 3, sigma_c = tau_c = 50 +- 5 MPa.
inline Material table1_concrete() {
  Material m;
  m.name = "table1_concrete";
  return m;
}

// Throws bpm::Error naming the field when a material is not physical.
void validate_material(const Material& m);

}  // namespace bpm
