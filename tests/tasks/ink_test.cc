// The ink model on known patterns: what a firm wipe erases, what a light one leaves, and where.
#include "tasks/ink.h"

#include <gtest/gtest.h>

namespace omniumi::tasks {
namespace {

InkBoard::Spec Small() {
  InkBoard::Spec s;
  s.width = 0.2;
  s.height = 0.1;
  s.cell = 0.002;
  return s;
}

// A 0.1 m horizontal stroke 20 mm wide through the middle of the board.
InkBoard Stroked() {
  InkBoard b(Small());
  b.DrawStroke({0.05, 0.05}, {0.15, 0.05}, 0.01);
  return b;
}

// Slides a 40 x 20 mm pad along x from x0 to x1 at y = 0.05 in 1 mm steps.
void Slide(InkBoard& b, double x0, double x1, double force) {
  for (double x = x0; x < x1; x += 0.001) b.Wipe({x, 0.05}, 0.0, 0.02, 0.01, force, 0.001);
}

TEST(InkBoard, DrawsTheStrokeItWasGiven) {
  const InkBoard b = Stroked();
  // 50 columns x 10 rows inside the 20 mm band, plus the round caps.
  EXPECT_GT(b.initial_cells(), 500);
  EXPECT_LT(b.initial_cells(), 600);
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 1.0);
  EXPECT_TRUE(b.inked(50, 25));
  EXPECT_FALSE(b.inked(50, 40));
}

TEST(InkBoard, AFirmWipeErasesWhatThePadCovered) {
  InkBoard b = Stroked();
  Slide(b, 0.0, 0.22, 10.0);  // 10 N over 8 cm^2: 12.5 kPa
  EXPECT_EQ(b.inked_cells(), 0);
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 0.0);
}

TEST(InkBoard, ALightTouchLeavesTheInk) {
  InkBoard b = Stroked();
  Slide(b, 0.0, 0.22, 0.5);  // 625 Pa, below p_min
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 1.0);
}

TEST(InkBoard, HalfAStrokeWipedLeavesHalf) {
  InkBoard b = Stroked();
  // The pad's leading edge stops at x = 0.10: the stroke's left half passes under it fully.
  Slide(b, 0.0, 0.08, 10.0);
  EXPECT_NEAR(b.residual_fraction(), 0.5, 0.06);
  EXPECT_FALSE(b.inked(30, 25));
  EXPECT_TRUE(b.inked(70, 25));
}

TEST(InkBoard, WearAccumulatesOverPasses) {
  InkBoard::Spec s = Small();
  s.wear_to_erase = 200.0;
  InkBoard b(s);
  b.DrawStroke({0.05, 0.05}, {0.15, 0.05}, 0.01);
  // 2 N over 8 cm^2 = 2.5 kPa: 1.8 kPa above p_min x 0.04 m under the pad = 72 N/m a pass.
  Slide(b, 0.0, 0.22, 2.0);
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 1.0);
  Slide(b, 0.0, 0.22, 2.0);
  Slide(b, 0.0, 0.22, 2.0);
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 0.0);
}

TEST(InkBoard, ARotatedPadCoversARotatedFootprint) {
  InkBoard b(Small());
  b.DrawStroke({0.1, 0.0}, {0.1, 0.1}, 0.003);  // a vertical line
  // A pad turned 90 degrees: 20 mm along x, 40 mm along y, centred on the line.
  b.Wipe({0.1, 0.05}, 1.5707963267948966, 0.02, 0.01, 10.0, 0.01);
  int left = 0;
  for (int iy = 0; iy < b.ny(); ++iy)
    for (int ix = 0; ix < b.nx(); ++ix) left += b.inked(ix, iy) ? 1 : 0;
  // 40 mm of the 100 mm line erased.
  EXPECT_NEAR(static_cast<double>(left) / b.initial_cells(), 0.6, 0.05);
}

TEST(InkBoard, PressureFollowsTheCentreOfPressure) {
  // 4 N over the 40 x 20 mm pad is 5 kPa on average; with the centre of pressure 6 mm toward
  // the pad's +y edge the linear field is 5 kPa (1 + 3 * 0.006 v / 0.01^2): at v = -10 mm it is
  // -4 kPa (clipped: no wear), at +10 mm 14 kPa.
  InkBoard b(Small());
  b.DrawStroke({0.05, 0.043}, {0.15, 0.043}, 0.003);  // under the pad's light (-y) side
  b.DrawStroke({0.05, 0.057}, {0.15, 0.057}, 0.003);  // under its heavy (+y) side
  for (double x = 0.0; x < 0.22; x += 0.001)
    b.Wipe({x, 0.05}, 0.0, 0.02, 0.01, 4.0, 0.001, {0.0, 0.006});
  EXPECT_TRUE(b.inked(50, 21));
  EXPECT_TRUE(b.inked(50, 22));  // v = -5 mm: 0.5 kPa, still below p_min
  EXPECT_FALSE(b.inked(50, 27));
  EXPECT_FALSE(b.inked(50, 28));
  EXPECT_DOUBLE_EQ(b.residual_fraction(), 0.5);
}

TEST(InkBoard, BadSpecIsAUserError) {
  InkBoard::Spec s = Small();
  s.cell = 0.0;
  EXPECT_ANY_THROW(InkBoard{s});
}

}  // namespace
}  // namespace omniumi::tasks
