#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/reference/riemann.hpp>
#include <shockbench/testing/close_to.hpp>
#include <shockbench/verification/norms/star_state.hpp>

namespace shockbench::verification {
namespace {

namespace ref = shockbench::reference;
using testing::close_abs;
using testing::close_rel;

constexpr double kTime = 0.2;

struct Profile {
  std::vector<double> x, rho, p, u, h;
};

// The exact Sod solution at n evenly spaced points on [-0.5, 0.5], with rho and p on the star
// plateau left of the contact scaled by `star_factor`.
Profile sampled(const ref::RiemannSolution& s, std::size_t n, double star_factor = 1.0) {
  const auto jumps = s.jumps(kTime);  // head, tail, contact, shock
  Profile out;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = -0.5 + (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    auto state = s.state(x, kTime);
    if (x > jumps[1].position && x < jumps[2].position) {
      state.rho *= star_factor;
      state.p *= star_factor;
    }
    out.x.push_back(x);
    out.rho.push_back(state.rho);
    out.p.push_back(state.p);
    out.u.push_back(state.u);
    out.h.push_back(1.2 / static_cast<double>(n));
  }
  return out;
}

const ref::RiemannSolution& sod() {
  static const ref::RiemannSolution s(
      ref::RiemannProblem{.gamma = 1.4, .left = {1, 0, 1}, .right = {0.125, 0, 0.1}, .x0 = 0.0});
  return s;
}

StarState measure(const Profile& p) {
  return star_state(p.x, p.rho, p.p, p.u, p.h, sod().jumps(kTime), kTime);
}

TEST(StarState, TheExactProfileGivesTheExactStarStateAndShock) {
  const Profile p = sampled(sod(), 4000);
  const StarState s = measure(p);
  EXPECT_TRUE(close_rel(s.rho, sod().rho_star_left(), 1e-12, "star density"));
  EXPECT_TRUE(close_rel(s.p, sod().p_star(), 1e-12, "star pressure"));
  EXPECT_TRUE(close_rel(s.u, sod().u_star(), 1e-12, "star velocity"));
  // The jump falls between two samples 1/4000 apart; the crossing is placed between them.
  EXPECT_TRUE(close_abs(s.shock, s.shock_exact, 1.0 / 4000, "shock position"));
  EXPECT_TRUE(close_rel(s.shock_travel, s.shock_exact, 1e-15, "travel from x0 = 0"));
  // The middle half of the plateau.
  const auto jumps = sod().jumps(kTime);
  const double length = jumps[2].position - jumps[1].position;
  EXPECT_TRUE(close_rel(s.window_lo, jumps[1].position + 0.25 * length, 1e-12, "window lo"));
  EXPECT_TRUE(close_rel(s.window_hi, jumps[2].position - 0.25 * length, 1e-12, "window hi"));
  EXPECT_GT(s.particles, 0u);
}

TEST(StarState, AScaledPlateauIsMeasuredByItsFactor) {
  const StarState s = measure(sampled(sod(), 2000, 1.05));
  EXPECT_TRUE(close_rel(s.rho / sod().rho_star_left(), 1.05, 1e-12, "density factor"));
  EXPECT_TRUE(close_rel(s.p / sod().p_star(), 1.05, 1e-12, "pressure factor"));
}

TEST(StarState, TheShockCrossingIsInterpolatedBetweenParticles) {
  // Two particles either side of a jump from 0.3 to 0.1 with the mean 0.2 a quarter of the way.
  const auto jumps = sod().jumps(kTime);
  const double xs = jumps[3].position;
  Profile p = sampled(sod(), 400);
  const double threshold = 0.5 * (jumps[3].left.rho + jumps[3].right.rho);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    if (p.x[i] > jumps[2].position) p.rho[i] = p.x[i] < xs ? jumps[3].left.rho : jumps[3].right.rho;
  }
  // The first particle past the shock is raised so that the crossing moves onto it by a known
  // fraction of the gap to the next one.
  std::size_t first = 0;
  while (p.x[first] < xs) ++first;
  p.rho[first] = threshold + 0.25 * (threshold - jumps[3].right.rho);
  const double gap = p.x[first + 1] - p.x[first];
  const double expected =
      p.x[first] + (p.rho[first] - threshold) / (p.rho[first] - jumps[3].right.rho) * gap;
  EXPECT_TRUE(close_rel(measure(p).shock, expected, 1e-12, "interpolated crossing"));
}

TEST(StarState, NoParticleOnThePlateauGivesNaNAndBadInputThrows) {
  Profile p = sampled(sod(), 400);
  for (double& x : p.x) {
    if (x > -0.05 && x < 0.2) x = 0.3;  // empty the plateau
  }
  EXPECT_TRUE(std::isnan(measure(p).rho));
  p.h.pop_back();
  EXPECT_THROW(measure(p), std::invalid_argument);
  const Profile q = sampled(sod(), 10);
  std::vector<ref::Jump> no_contact = sod().jumps(kTime);
  no_contact.erase(no_contact.begin() + 2);
  EXPECT_THROW(star_state(q.x, q.rho, q.p, q.u, q.h, no_contact, kTime), std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::verification
