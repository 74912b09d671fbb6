#include "wall_store.hpp"

#include <cmath>

#include "../kernels/segment_wall.hpp"

namespace bpm {

Index WallStore::add(const WallInit& w) {
  x0_.push_back(w.x0);
  y0_.push_back(w.y0);
  x1_.push_back(w.x1);
  y1_.push_back(w.y1);
  vx_.push_back(w.vx);
  vy_.push_back(w.vy);
  init_.push_back(w);
  servo_.emplace_back();
  force_x_.push_back(0);
  force_y_.push_back(0);
  stiffness_.push_back(0);
  n_contacts_.push_back(0);
  disp_since_build_.push_back(0);
  return size() - 1;
}

WallView WallStore::view() {
  WallView v;
  v.n = size();
  v.x0 = x0_.data();
  v.y0 = y0_.data();
  v.x1 = x1_.data();
  v.y1 = y1_.data();
  v.vx = vx_.data();
  v.vy = vy_.data();
  return v;
}

Real WallStore::length(Index w) const { return std::hypot(x1_[w] - x0_[w], y1_[w] - y0_[w]); }

void WallStore::inward_normal(Index w, Real& nx, Real& ny) const {
  wall_inward_normal(x0_[w], y0_[w], x1_[w], y1_[w], nx, ny);
}

}  // namespace bpm
