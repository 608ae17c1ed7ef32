#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <shockbench/solver/kernels/cubic_spline.hpp>
#include <shockbench/verification/problems/flow/flow_metrics.hpp>

namespace shockbench::verification {

DensityGrid density_grid(const solver::ParticleSet<2>& p, std::size_t n,
                         std::span<const solver::Body> bodies, std::size_t nx, std::size_t ny,
                         double x0, double x1, double y0, double y1) {
  using solver::CubicSpline;
  if (nx == 0 || ny == 0 || !(x1 > x0) || !(y1 > y0)) {
    throw std::invalid_argument("density grid: need nx, ny > 0 and a non-empty box");
  }
  DensityGrid g{nx, ny, x0, x1, y0, y1, {}};
  const double dx = (x1 - x0) / double(nx), dy = (y1 - y0) / double(ny);
  std::vector<double> num(nx * ny, 0.0), den(nx * ny, 0.0);
  const double norm = CubicSpline::norm[1];
  // Scatter: each particle adds to the cell centres within its support.
  for (std::size_t i = 0; i < n; ++i) {
    const double h = p.h[i], r = CubicSpline::support * h;
    const double x = p.x[i][0], y = p.x[i][1];
    const long i0 = std::max(0L, long(std::floor((x - r - x0) / dx)));
    const long i1 = std::min(long(nx) - 1, long(std::floor((x + r - x0) / dx)));
    const long j0 = std::max(0L, long(std::floor((y - r - y0) / dy)));
    const long j1 = std::min(long(ny) - 1, long(std::floor((y + r - y0) / dy)));
    for (long j = j0; j <= j1; ++j) {
      for (long k = i0; k <= i1; ++k) {
        const double cx = x0 + (double(k) + 0.5) * dx, cy = y0 + (double(j) + 0.5) * dy;
        const double q = std::hypot(cx - x, cy - y) / h;
        if (q >= CubicSpline::support) continue;
        const double w = norm / (h * h) * CubicSpline::f(q);
        num[std::size_t(j) * nx + std::size_t(k)] += p.m[i] * w;
        den[std::size_t(j) * nx + std::size_t(k)] += p.m[i] / p.rho[i] * w;
      }
    }
  }
  g.rho.assign(nx * ny, std::numeric_limits<double>::quiet_NaN());
  const std::vector<solver::BodyOutline> outlines(bodies.begin(), bodies.end());
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t k = 0; k < nx; ++k) {
      const solver::Vec<2> c(x0 + (double(k) + 0.5) * dx, y0 + (double(j) + 0.5) * dy);
      const bool solid = solver::inside_any(std::span<const solver::BodyOutline>(outlines), c);
      const std::size_t at = j * nx + k;
      if (!solid && den[at] > 0.0) g.rho[at] = num[at] / den[at];
    }
  }
  return g;
}

double grid_l1_difference(const DensityGrid& a, const DensityGrid& b) {
  if (a.nx != b.nx || a.ny != b.ny || a.x0 != b.x0 || a.x1 != b.x1 || a.y0 != b.y0 || a.y1 != b.y1
      || a.rho.size() != a.nx * a.ny || b.rho.size() != b.nx * b.ny) {
    throw std::invalid_argument("grid L1 difference: the grids differ in shape or extent");
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < a.rho.size(); ++k) {
    if (std::isfinite(a.rho[k]) && std::isfinite(b.rho[k])) {
      sum += std::abs(a.rho[k] - b.rho[k]);
      ++count;
    }
  }
  if (count == 0) throw std::invalid_argument("grid L1 difference: no cell is finite in both");
  return sum / double(count);
}

void write_density_grid(const std::filesystem::path& path, const DensityGrid& g) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  out.precision(9);
  out << "nx,ny,x0,x1,y0,y1\n"
      << g.nx << ',' << g.ny << ',' << g.x0 << ',' << g.x1 << ',' << g.y0 << ',' << g.y1 << '\n';
  for (std::size_t j = 0; j < g.ny; ++j) {
    for (std::size_t k = 0; k < g.nx; ++k) {
      const double v = g.rho[j * g.nx + k];
      if (k) out << ',';
      if (std::isfinite(v)) {
        out << v;
      } else {
        out << "nan";
      }
    }
    out << '\n';
  }
}

DensityGrid read_density_grid(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  auto fail = [&](const std::string& what) {
    return std::runtime_error(path.string() + ": not a density grid (" + what + ")");
  };
  std::string line;
  if (!std::getline(in, line) || line != "nx,ny,x0,x1,y0,y1") throw fail("header");
  DensityGrid g;
  char c = 0;
  if (!std::getline(in, line)) throw fail("extent");
  std::istringstream e(line);
  if (!(e >> g.nx >> c >> g.ny >> c >> g.x0 >> c >> g.x1 >> c >> g.y0 >> c >> g.y1)) {
    throw fail("extent");
  }
  g.rho.reserve(g.nx * g.ny);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) {
      g.rho.push_back(cell == "nan" ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell));
    }
  }
  if (g.rho.size() != g.nx * g.ny) throw fail("cell count");
  return g;
}

}  // namespace shockbench::verification
