// The clipping-set rules of clip_set.h on their own: what a crossing does to
// the set, which children inherit which set, and the penetration count.
#include "engine/shading/clip_set.h"

#include <gtest/gtest.h>

namespace engine {
namespace {

TEST(ClipState, EnteringAddsLeavingRemoves) {
  ClipState s;
  EXPECT_EQ(s.crossed(clipBit(0) | clipBit(3), true), clipBit(0) | clipBit(3));
  s.set = clipBit(0) | clipBit(3) | clipBit(5);
  // Leaving takes every cut modifier out, also one another antimatter put in
  // (overlapping antimatter volumes do not nest: sets have no counts).
  EXPECT_EQ(s.crossed(clipBit(0) | clipBit(3), false), clipBit(5));
  EXPECT_EQ(s.crossed(clipBit(3), true), s.set);  // already in: unchanged
  EXPECT_TRUE(s.ignores(3));
  EXPECT_FALSE(s.ignores(1));
  EXPECT_FALSE(s.ignores(-1));  // not a clipped modifier
}

TEST(ClipState, TransmittedChildrenTakeTheNextSetReflectedOnesTheSet) {
  ClipState s;
  s.set = clipBit(1);
  s.next = clipBit(1) | clipBit(2);  // as an antimatter crossing left it
  const ClipState t = s.child(true), r = s.child(false);
  EXPECT_EQ(t.set, s.next);
  EXPECT_EQ(t.next, t.set);  // rayclear()
  EXPECT_EQ(r.set, s.set);
  EXPECT_EQ(r.next, r.set);
}

TEST(ClipState, OnlyTransmittedLinksCountCrossings) {
  ClipState s;
  s.noteHit(2, true);
  const ClipState through = s.child(true);
  EXPECT_EQ(through.crossings[2], 1);
  EXPECT_EQ(through.pending_slot, -1);  // the child's own hit is not yet known
  EXPECT_EQ(s.child(false).crossings[2], 0);
  // A reflection further down keeps what was counted above it.
  ClipState below = through;
  below.noteHit(-1, true);
  EXPECT_EQ(below.child(false).crossings[2], 1);
  // In through a front, out through a back: not inside any more.
  ClipState out = through;
  out.noteHit(2, false);
  EXPECT_EQ(out.child(true).crossings[2], 0);
}

TEST(ClipState, InsideSumsTheCutModifiers) {
  ClipState s;
  s.crossings[0] = 1;
  s.crossings[1] = -1;
  s.crossings[4] = 2;
  EXPECT_EQ(s.inside(clipBit(0)), 1);
  EXPECT_EQ(s.inside(clipBit(0) | clipBit(1)), 0);
  EXPECT_EQ(s.inside(clipBit(4) | clipBit(0)), 3);
  EXPECT_EQ(s.inside(clipBit(7)), 0);
}

TEST(ClipState, CountsSaturateInsteadOfWrapping) {
  ClipState s;
  s.crossings[0] = 127;
  s.noteHit(0, true);
  EXPECT_EQ(s.child(true).crossings[0], 127);
  s.crossings[0] = -127;
  s.noteHit(0, false);
  EXPECT_EQ(s.child(true).crossings[0], -127);
}

}  // namespace
}  // namespace engine
