// Small scene builders shared by the tests.
#pragma once
#include "engine/simulation.hpp"

namespace bpm::test {

// A material with the given contact modulus, no friction unless asked.
inline Material plain_material(Real ec = 1e9, Real mu = 0, Real ratio = 1.7, Real density = 2500) {
  Material m;
  m.name = "test";
  m.contact_modulus = ec;
  m.friction = mu;
  m.kn_over_ks = ratio;
  m.density = density;
  return m;
}

inline Real disc_mass(Real density, Real r, Real t = 1) { return density * 3.14159265358979323846 * r * r * t; }

}  // namespace bpm::test
