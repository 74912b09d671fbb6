#include "engine/wall_store.hpp"

#include <cmath>
#include <numeric>

#include "kernels/segment_wall.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

WallStore::WallStore() {
  using C = WallColumns;
  ColumnTable<WallColumns>& t = table_;
  t.declare<std::string>({"name", "", "wall name", kColumnState}, &C::name);
  t.declare<Real>({"x0", "m", "first end x (the specimen lies to the left of x0 -> x1)", kColumnState}, &C::x0);
  t.declare<Real>({"y0", "m", "first end y", kColumnState}, &C::y0);
  t.declare<Real>({"x1", "m", "second end x", kColumnState}, &C::x1);
  t.declare<Real>({"y1", "m", "second end y", kColumnState}, &C::y1);
  t.declare<Real>({"vx", "m/s", "velocity x", kColumnState}, &C::vx);
  t.declare<Real>({"vy", "m/s", "velocity y", kColumnState}, &C::vy);
  t.declare<Real>({"kn", "N/m", "normal stiffness (0: the ball's)", kColumnState}, &C::kn);
  t.declare<Real>({"kn_over_ks", "1", "stiffness ratio (0: the ball's)", kColumnState}, &C::kn_over_ks);
  t.declare<Real>({"friction", "1", "friction coefficient", kColumnState}, &C::friction);
  t.declare<std::uint8_t>({"servo_enabled", "", "1: servo-controlled to servo_target_stress", kColumnState},
                          &C::servo_enabled);
  t.declare<Real>({"servo_target_stress", "Pa", "servo target, compression positive", kColumnState},
                  &C::servo_target_stress);
  t.declare<Real>({"servo_length", "m", "length the servo stress acts on (0: the wall's)", kColumnState},
                  &C::servo_length);
  t.declare<Real>({"servo_gain_factor", "1", "alpha_s", kColumnState}, &C::servo_gain_factor);
  t.declare<Real>({"servo_max_speed", "m/s", "servo speed cap", kColumnState}, &C::servo_max_speed);
  t.declare<Real>({"force_x", "N", "force of the discs on the wall this step, x", kColumnState}, &C::force_x);
  t.declare<Real>({"force_y", "N", "force of the discs on the wall this step, y", kColumnState}, &C::force_y);
  t.declare<Real>({"stiffness", "N/m", "sum of the touching contacts' kn", kColumnState}, &C::stiffness);
  t.declare<Index>({"n_contacts", "", "touching contacts", kColumnState}, &C::n_contacts);
  t.declare<Real>({"disp_since_build", "m", "travel since the last neighbour rebuild", kColumnState},
                  &C::disp_since_build);
  t.declare<Real>({"servo_floor", "N/m", "K_c when nothing touches: one contact's stiffness (derived)", 0},
                  &C::servo_floor);
}

Index WallStore::add(const WallInit& w) {
  const Index k = size();
  table_.resize(k + 1);  // new rows are zero
  const WallColumns& v = view();
  v.name[k] = w.name;
  v.x0[k] = w.x0, v.y0[k] = w.y0, v.x1[k] = w.x1, v.y1[k] = w.y1, v.vx[k] = w.vx, v.vy[k] = w.vy;
  v.kn[k] = w.kn, v.kn_over_ks[k] = w.kn_over_ks, v.friction[k] = w.friction;
  set_servo(k, ServoSettings{});
  return k;
}

void WallStore::remove(Index w) {
  std::vector<Index> kept(size());
  std::iota(kept.begin(), kept.end(), 0);
  kept.erase(kept.begin() + w);
  table_.gather(kept);
}

WallInit WallStore::init(Index w) const {
  const WallColumns& v = view();
  return {v.name[w], v.x0[w], v.y0[w], v.x1[w], v.y1[w], v.vx[w], v.vy[w], v.kn[w], v.kn_over_ks[w], v.friction[w]};
}

WallMaterial WallStore::material(Index w) const {
  const WallColumns& v = view();
  return {v.kn[w], v.kn_over_ks[w], v.friction[w]};
}

ServoSettings WallStore::servo(Index w) const {
  const WallColumns& v = view();
  return {v.servo_enabled[w] != 0, v.servo_target_stress[w], v.servo_length[w], v.servo_gain_factor[w],
          v.servo_max_speed[w]};
}

void WallStore::set_servo(Index w, const ServoSettings& s) {
  const WallColumns& v = view();
  v.servo_enabled[w] = s.enabled;
  v.servo_target_stress[w] = s.target_stress;
  v.servo_length[w] = s.length;
  v.servo_gain_factor[w] = s.gain_factor;
  v.servo_max_speed[w] = s.max_speed;
}

Real WallStore::length(Index w) const {
  const WallColumns& v = view();
  return det::hypot(v.x1[w] - v.x0[w], v.y1[w] - v.y0[w]);
}

void WallStore::inward_normal(Index w, Real& nx, Real& ny) const {
  const WallColumns& v = view();
  wall_inward_normal(v.x0[w], v.y0[w], v.x1[w], v.y1[w], nx, ny);
}

}  // namespace bpm
