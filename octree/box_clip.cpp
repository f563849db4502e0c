#include "octree/box_clip.h"

#include <cmath>
#include <utility>

namespace octree {

int locatePoint(const Vec3& p, const Vec3& min, const Vec3& max) {
  int loc = 0;
  for (int i = 0; i < 3; ++i) {
    if (p[i] < min[i] - kTiny)
      loc |= 1 << (2 * i);
    else if (p[i] > max[i] + kTiny)
      loc |= 2 << (2 * i);
  }
  return loc;
}

bool clipSegment(Vec3 a, Vec3 b, const Vec3& min, const Vec3& max) {
  // Cohen-Sutherland: move the outside end onto the plane it lies beyond,
  // until both ends are inside (accept) or on one side (reject). Six moves
  // are the most a segment can need; past that the answer is "no".
  Vec3* p1 = &a;
  Vec3* p2 = &b;
  int loc1 = locatePoint(a, min, max);
  int loc2 = locatePoint(b, min, max);
  for (int moves = 6;; --moves) {
    if ((loc1 | loc2) == 0) return true;
    if (loc1 & loc2) return false;
    if (moves <= 0) return false;
    if (loc1 == 0) {
      std::swap(p1, p2);
      std::swap(loc1, loc2);
    }
    Vec3& e1 = *p1;
    const Vec3& e2 = *p2;
    for (int i = 0; i < 3; ++i) {
      const int axis_bits = 3 << (2 * i);
      double t;
      if (loc1 & axis_bits & kBelowBits) {
        t = (min[i] - e1[i]) / (e2[i] - e1[i]);
        e1[i] = min[i];
      } else if (loc1 & axis_bits & kAboveBits) {
        t = (max[i] - e1[i]) / (e2[i] - e1[i]);
        e1[i] = max[i];
      } else {
        continue;
      }
      for (int j = 0; j < 3; ++j)
        if (j != i) e1[j] = std::fma(e2[j] - e1[j], t, e1[j]);
      break;
    }
    loc1 = locatePoint(e1, min, max);
  }
}

}  // namespace octree
