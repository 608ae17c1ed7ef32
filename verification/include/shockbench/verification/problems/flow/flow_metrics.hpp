#pragma once
// Metrics of the supersonic flow cases (flow_cases.hpp) from the final particles, and the density
// on a uniform grid for self-convergence between resolutions.
//
// Shock fronts: a front along a horizontal band of particles is where the band's density, binned
// in x (bins one lattice spacing wide), first rises through a threshold coming from upstream
// (x = 0), interpolated linearly between bin centres; the threshold is the mean of the pre- and
// post-shock densities of the shock looked for.
//
// Wedge (attached shock): fronts on bands one spacing apart in the steady region, at least
// max(0.1, 5 h) above the tip and below the top, and left of the exit by the same; a straight
// line x = a + b y fitted by least squares; beta = atan(1 / b), compared with
// reference::ObliqueShock (weak branch). Plateau: particles between the fitted shock and the ramp,
// at least 3 h from both lines and from the top and exit: mean p / p1 and rho / rho1.
// Detached (theta > theta_max of M): the exact oblique shock does not exist; the metrics say so
// and give the stand-off distance of the bow shock on the floor ahead of the ramp (threshold:
// the mean of rho1 and the normal-shock density), instead of an angle.
//
// Wind tunnel (t = 4, Woodward & Colella 1984): the mean pressure of the particles within 3 h of
// the step's lower corner over p1, against the Rayleigh pitot ratio (the flow stagnates there
// behind the normal part of the bow shock); the bow-shock stand-off on the floor; the Mach stem
// (first front from upstream on bands below the roof, threshold 1.5 rho1: its height is how far
// below the roof the front stays within two spacings of its position at the roof); the reflected
// shocks' x-positions, the steepest density rise along the roof behind the stem and along the
// step top; and the mean entropy function A / A1 (A = p / rho^gamma) along the step top, against
// the value behind a normal shock (what the streamline along the step top carries).
//
// Keys of the returned JSON objects are the metrics.json keys (documented where they are set).

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/verification/problems/flow/flow_cases.hpp>

namespace shockbench::verification {

nlohmann::json wedge_metrics(const FlowGeometry& g, const solver::ParticleSet<2>& particles,
                             std::size_t n_real);

nlohmann::json windtunnel_metrics(const FlowGeometry& g, const solver::ParticleSet<2>& particles,
                                  std::size_t n_real);

// Density on the cell centres of a uniform nx x ny grid over [x0, x1] x [y0, y1], row-major
// (y slowest); NaN in cells inside a body or with no particle within reach.
struct DensityGrid {
  std::size_t nx = 0, ny = 0;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  std::vector<double> rho;
};

// Shepard-normalised SPH interpolation of the particle density with the cubic spline and each
// particle's own h: rho(x) = sum m_j W_j / sum (m_j / rho_j) W_j. Throws std::invalid_argument
// if nx or ny is 0 or the box is empty.
DensityGrid density_grid(const solver::ParticleSet<2>& particles, std::size_t n_real,
                         std::span<const solver::Body> bodies, std::size_t nx, std::size_t ny,
                         double x0, double x1, double y0, double y1);

// Mean |a - b| over the cells finite in both (the L1 norm of the difference per unit area,
// divided by the area they cover). Throws std::invalid_argument if the grids differ in shape or
// extent, or share no finite cell.
double grid_l1_difference(const DensityGrid& a, const DensityGrid& b);

// density_grid.csv: a header line "nx,ny,x0,x1,y0,y1" with its values on the next line, then ny
// lines of nx values (nan for no value). read throws std::runtime_error naming the file.
void write_density_grid(const std::filesystem::path& path, const DensityGrid& grid);
DensityGrid read_density_grid(const std::filesystem::path& path);

}  // namespace shockbench::verification
