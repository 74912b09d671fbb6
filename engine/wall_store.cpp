#include "engine/wall_store.hpp"

#include <cmath>
#include <numeric>

#include "kernels/segment_wall.hpp"
#include "kernels/det_math.hpp"

namespace bpm {

WallStore::WallStore() {
  WallNameColumns::declare<WallColumns>(table_);
  WallKernelColumns::declare<WallColumns>(table_);
  WallEngineColumns::declare<WallColumns>(table_);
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
