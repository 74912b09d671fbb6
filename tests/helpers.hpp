// Small scene builders shared by the tests.
#pragma once
#include "engine/simulation.hpp"
#include "specimens/genesis.hpp"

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

// A specimen made by genesis (docs/physics.md "Specimen genesis"), seed keying both the
// packing and the bond strengths; reorder_every as Settings' (1: a reorder at every rebuild).
inline Simulation genesis_specimen(const Shape& shape, std::uint64_t seed, int threads,
                                   const Material& material = table1_concrete(), Real rmin = 0.27e-3,
                                   int reorder_every = Settings{}.reorder_every) {
  Settings s;
  s.threads = threads;
  s.seed = seed;
  s.reorder_every = reorder_every;
  Simulation sim(s);
  const Index mat = sim.add_material(material);
  GenesisSpec g;
  g.shape = shape;
  g.seed = seed;
  g.rmin = rmin;
  build_specimen(sim, g, mat);
  return sim;
}

}  // namespace bpm::test
