// The field lists of the engine's plain structs: what a checkpoint writes and reads
// for them (engine/fields.hpp).
#include "engine/world.hpp"

namespace bpm {

template <>
std::span<const Field<Settings>> fields_of<Settings>() {
  using S = Settings;
  static const Field<S> f[] = {
      {"thickness", &S::thickness, "m", "out-of-plane thickness t"},
      {"damping", &S::damping, "1", "local damping alpha"},
      {"timestep_factor", &S::timestep_factor, "1", "safety factor on the critical step"},
      {"fixed_timestep", &S::fixed_timestep, "s", "fixed step (0: automatic)"},
      {"check_fixed_timestep", &S::check_fixed_timestep, "", "refuse steps past the estimate"},
      {"gravity_x", &S::gravity_x, "m/s2", "gravity x"},
      {"gravity_y", &S::gravity_y, "m/s2", "gravity y"},
      {"skin", &S::skin, "m", "neighbour skin (0: 0.2 Rmin)"},
      {"threads", &S::threads, "", "threads"},
      {"track_energy", &S::track_energy, "", "energy terms accumulated"},
      {"density_scaling", &S::density_scaling, "", "masses scaled to one critical step"},
      {"reorder_every", &S::reorder_every, "", "rebuilds between reorders"},
      {"seed", &S::seed, "", "seed of the bond-strength draws"}};
  return f;
}

template <>
std::span<const Field<World>> fields_of<World>() {
  using W = World;
  static const Field<W> f[] = {
      {"step", &W::step, "", "steps taken"},
      {"time", &W::time, "s", "simulated time"},
      {"dt", &W::dt, "s", "step used by the next integration"},
      {"dt_prev", &W::dt_prev, "s", "step that produced the current positions"},
      {"dt_estimate", &W::dt_estimate, "s", "the stable estimate a fixed step was checked against"},
      {"skin", &W::skin, "m", "neighbour skin in use"},
      {"need_rebuild", &W::need_rebuild, "", "a neighbour rebuild is due"},
      {"ref_rounding", &W::ref_rounding, "m", "largest rounding of the single-precision rebuild positions"},
      {"rebuilds_since_reorder", &W::rebuilds_since_reorder, "", "rebuilds since the store was reordered"}};
  return f;
}

template <>
std::span<const Field<PeriodicCell>> fields_of<PeriodicCell>() {
  using C = PeriodicCell;
  static const Field<C> f[] = {
      {"lx", &C::lx, "m", "cell length x"},
      {"ly", &C::ly, "m", "cell length y"},
      {"x_mode", &C::x_mode, "", "x control: 0 strain rate, 1 stress"},
      {"y_mode", &C::y_mode, "", "y control: 0 strain rate, 1 stress"},
      {"x_strain_rate", &C::x_strain_rate, "1/s", "x strain rate (strain-rate control)"},
      {"y_strain_rate", &C::y_strain_rate, "1/s", "y strain rate (strain-rate control)"},
      {"x_stress", &C::x_stress, "Pa", "x target stress, compression positive (stress control)"},
      {"y_stress", &C::y_stress, "Pa", "y target stress, compression positive (stress control)"},
      {"x_max_rate", &C::x_max_rate, "1/s", "x servo's largest strain rate"},
      {"y_max_rate", &C::y_max_rate, "1/s", "y servo's largest strain rate"},
      {"x_gain", &C::x_gain, "1", "x servo gain factor"},
      {"y_gain", &C::y_gain, "1", "y servo gain factor"},
      {"x_integral", &C::x_integral, "1/s", "x stress servo's integral term"},
      {"y_integral", &C::y_integral, "1/s", "y stress servo's integral term"},
      {"rate_x", &C::rate_x, "1/s", "x strain rate of the last step"},
      {"rate_y", &C::rate_y, "1/s", "y strain rate of the last step"},
      {"sxx", &C::sxx, "Pa", "Love-Weber stress xx, compression positive"},
      {"syy", &C::syy, "Pa", "Love-Weber stress yy, compression positive"},
      {"sxy", &C::sxy, "Pa", "Love-Weber stress xy"},
      {"kxx", &C::kxx, "Pa", "affine stiffness x"},
      {"kyy", &C::kyy, "Pa", "affine stiffness y"},
      {"work_sx", &C::work_sx, "N m", "last sum f_x d_x (cell work trapezoid)"},
      {"work_sy", &C::work_sy, "N m", "last sum f_y d_y (cell work trapezoid)"},
      {"has_sums", &C::has_sums, "", "work_sx, work_sy are set"}};
  return f;
}

template <>
std::span<const Field<EnergyTally>> fields_of<EnergyTally>() {
  using E = EnergyTally;
  static const Field<E> f[] = {
      {"kinetic", &E::kinetic, "J", "kinetic energy at the last whole step"},
      {"damping", &E::damping, "J", "lost to local damping"},
      {"friction", &E::friction, "J", "lost to Coulomb slip"},
      {"broken_bonds", &E::broken_bonds, "J", "released by broken bonds"},
      {"boundary_work", &E::boundary_work, "J", "work of walls, driven discs and gravity"},
      {"initial_stored", &E::initial_stored, "J", "stored energy when tracking started"},
      {"has_baseline", &E::has_baseline, "", "the baseline was set (instability check on)"}};
  return f;
}

template <>
std::span<const Field<Crack>> fields_of<Crack>() {
  using C = Crack;
  static const Field<C> f[] = {
      {"x", &C::x, "m", "contact point x"},
      {"y", &C::y, "m", "contact point y"},
      {"angle", &C::angle, "rad", "angle of the crack line (perpendicular to n)"},
      {"length", &C::length, "m", "crack length 2 Rbar"},
      {"type", &C::type, "", "0 tensile, 1 shear"},
      {"step", &C::step, "", "step of the break"},
      {"time", &C::time, "s", "time of the break"},
      {"id_a", &C::id_a, "", "first disc id"},
      {"id_b", &C::id_b, "", "second disc id"},
      {"energy", &C::energy, "J", "strain energy the bond held"}};
  return f;
}

}  // namespace bpm
