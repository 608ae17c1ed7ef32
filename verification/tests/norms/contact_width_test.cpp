// The contact width against profiles whose crossings are known by hand.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/norms/contact_width.hpp>

namespace shockbench::verification {
namespace {

std::vector<reference::Jump> sod_like_jumps() {
  std::vector<reference::Jump> j(3);
  j[0].position = -0.5;
  j[0].kind = reference::JumpKind::rarefaction_tail;
  j[1].position = 0.0;
  j[1].kind = reference::JumpKind::contact;
  j[1].left.rho = 0.4;
  j[1].right.rho = 0.2;
  j[2].position = 0.5;
  j[2].kind = reference::JumpKind::shock;
  return j;
}

// A linear ramp from 0.4 to 0.2 over [-w/2, w/2]: 90% at -0.4 w, 10% at +0.4 w, so the width is
// 0.8 w and the centre 0; particles given in reverse order, spacing 0.001.
TEST(ContactWidth, LinearRampGivesEightTenthsOfItsLength) {
  const double w = 0.1;
  std::vector<double> x, rho, h;
  for (int k = 400; k >= -400; --k) {
    const double xi = 0.001 * k;
    const double f = std::clamp((xi + 0.5 * w) / w, 0.0, 1.0);
    x.push_back(xi);
    rho.push_back(0.4 - 0.2 * f);
    h.push_back(0.002);
  }
  const ContactWidth c = contact_width(x, rho, h, sod_like_jumps());
  EXPECT_TRUE(testing::close_abs(c.width, 0.8 * w, 1e-12, "width"));
  EXPECT_TRUE(testing::close_abs(c.centre, 0.0, 1e-12, "centre"));
  EXPECT_EQ(c.particles, 499u);  // x in (-0.25, 0.25): the midpoints to the other waves
  EXPECT_TRUE(testing::close_abs(c.mean_h, 0.002, 1e-15, "mean h"));
}

// A step between two particles: the crossings interpolate between them; an overshoot on the left
// plateau (a wiggle above 0.4) does not move the 90% point.
TEST(ContactWidth, StepBetweenTwoParticlesAndAnOvershoot) {
  std::vector<double> x = {-0.2, -0.1, -0.01, 0.01, 0.1, 0.2};
  std::vector<double> rho = {0.4, 0.45, 0.4, 0.2, 0.2, 0.2};
  std::vector<double> h(x.size(), 0.01);
  const ContactWidth c = contact_width(x, rho, h, sod_like_jumps());
  // 90% (0.38) at -0.01 + 0.02 * 0.1; 10% (0.22) at -0.01 + 0.02 * 0.9.
  EXPECT_TRUE(testing::close_abs(c.width, 0.02 * 0.8, 1e-15, "width"));
  // A rising contact (densities mirrored) gives the same width.
  auto mirrored = sod_like_jumps();
  std::swap(mirrored[1].left, mirrored[1].right);
  std::vector<double> xm = x;
  for (double& v : xm) v = -v;  // the same particles, reflected: the density now rises
  const ContactWidth m = contact_width(xm, rho, h, mirrored);
  EXPECT_TRUE(testing::close_abs(m.width, 0.02 * 0.8, 1e-15, "mirrored width"));
  EXPECT_THROW(contact_width(x, rho, std::vector<double>(2, 0.0), sod_like_jumps()),
               std::invalid_argument);
  EXPECT_THROW(contact_width(x, rho, h, {}), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::verification
