#pragma once
// Initial conditions of the shock benchmarks (docs/method.md sec. 4.3, 4.4): Sod, Sedov, Noh in
// 1D, 2D and 3D Cartesian geometry, with equal-mass particles on lattices (lattice.hpp).
//
// Common to all: ideal gas p = (gamma - 1) rho u, cs = sqrt(gamma p / rho); each particle's rho
// is its lattice density m / (volume per particle), exact for the lattice; m = rho * volume per
// particle; h = eta * (volume per particle)^(1/d); ids 0..N-1 in order; level 0; Omega 1;
// alpha = the given initial viscosity parameter; a, dudt and the switch fields zero.
// Units are code units (the benchmarks are dimensionless); "resolution" is particles per unit
// length, i.e. 1 / mean spacing.

#include <vector>

#include <shockbench/solver/boundaries/box_faces.hpp>
#include <shockbench/solver/core/lattice.hpp>
#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/kernels/kernel.hpp>

namespace shockbench::solver {

template <int Dim>
struct InitialConditions {
  ParticleSet<Dim> particles;
  BoxFaces<Dim> boundary;                      // the box and what each face is
  double gamma = 1.4;                          // adiabatic index the state was set with
  std::vector<LatticeGeometry<Dim>> lattices;  // regions filled, with their actual spacings
};

// Where the origin sits relative to a lattice centred on it. particle_at_origin needs an odd
// row count per axis, so it is only possible on cubic lattices (close-packed lattices need even
// counts to tile periodically); origin_between_particles puts it at a grid corner: equidistant
// from the 2^d nearest particles (cubic), at the midpoint of a bond (hexagonal) or at a
// tetrahedral site (fcc); each lattice is symmetric about it (point inversion, resp. T_d).
enum class LatticeCentre { particle_at_origin, origin_between_particles };

// Lattice filling [-half_size, half_size]^d at mean spacing `spacing`, rows rounded to the
// nearest odd (particle_at_origin; cubic or 1D only) or even count per axis.
// Throws std::invalid_argument for particle_at_origin on a close-packed lattice in 2D/3D.
template <int Dim>
Lattice<Dim> make_centred_lattice(LatticeType type, double half_size, double spacing,
                                  LatticeCentre centre);

// Sod shock tube along x (docs/method.md sec. 4.4). Left of the diaphragm: cubic or close-packed
// lattice at mean spacing 1 / resolution; right: the same lattice type with the spacing set by
// equal particle masses, Delta_R = Delta_L (rho_left / rho_right)^(1/d) on average.
//
// Construction (exact equal masses and exact lattice densities on both sides):
//  - Transverse axes (2D, 3D): the right side has `transverse_rows` grid rows across the width;
//    the left side the whole (even, for close-packed) number of its own rows nearest to the same
//    width; that left width W is the box width, [-W/2, W/2], periodic. In 3D with a density
//    ratio 8, the right spacing is exactly twice the left in every direction; in 2D the ratio
//    8^(1/2) is irrational and the right lattice is slightly anisotropic instead (x spacing from
//    equal masses, y spacing W / transverse_rows; within a few per cent of isotropic).
//  - x: the left side fills [x_min, x_diaphragm] exactly (spacing (x_diaphragm - x_min) / rows);
//    the right side has the x spacing that makes m / (volume per particle) = rho_right exactly,
//    and the whole number of rows nearest to x_max - x_diaphragm, so the right end of the box is
//    x_max to within half a right-side row spacing (cubic) or one (close-packed: rows come in
//    pairs); exactly x_max when the rows fit (e.g. cubic, 3D, ratio 8, resolution a multiple of
//    4). boundary.box gives the actual extent.
//  - The diaphragm lies halfway between the last left row and the first right row of particles.
//  - u = p / ((gamma - 1) rho) per side. By default the jump is sharp; with smoothing_width
//    delta > 0, the states blend as q(x) = q_R + (q_L - q_R) / (1 + exp((x - x_diaphragm) /
//    delta)) for rho, p and v, and u = p(x) / ((gamma - 1) rho(x)); the particle's rho stays its
//    lattice density.
struct SodParams {
  double resolution = 100.0;  // particles per unit length on the left (densest) lattice, > 0
  double x_min = -0.5;        // left end
  double x_diaphragm = 0.0;   // position of the initial discontinuity
  double x_max = 0.5;         // nominal right end (see above)
  double rho_left = 1.0, p_left = 1.0, v_left = 0.0;  // v: x-velocity
  double rho_right = 0.125, p_right = 0.1, v_right = 0.0;
  double gamma = 1.4;
  int transverse_rows = 8;  // right-side grid rows across the width (2D, 3D); even if close-packed
  LatticeType lattice = LatticeType::cubic;
  FaceKind x_faces = FaceKind::wall;  // kind of both x faces: wall or open
  double eta = CubicSpline::default_eta;
  double alpha = 1.0;            // initial artificial-viscosity parameter
  double smoothing_width = 0.0;  // delta above; 0 = sharp
};

template <int Dim>
InitialConditions<Dim> sod_shock_tube(const SodParams& params);

// Sedov-Taylor blast (docs/method.md sec. 4.3): uniform cold gas in [-half_size, half_size]^d,
// energy E deposited as thermal energy in the particles near the origin with cubic-spline weights
//   w_i = W(|x_i|, h_dep),  h_dep = deposit_h * mean spacing,
//   u_i = u_0 + E w_i / (m sum_j w_j),
// so the deposit sums to E (to round-off) and the total energy is E + sum_i m u_0. The particle
// nearest the origin gets the most. The lattice is centred on the origin (see LatticeCentre), so
// the centre of the deposit is the origin.
struct SedovParams {
  double resolution = 32.0;  // particles per unit length, > 0
  double half_size = 0.5;    // box [-half_size, half_size]^d
  double rho0 = 1.0;
  double p0 = 1e-5;     // ambient pressure, >= 0
  double energy = 1.0;  // E, > 0
  double gamma = 1.4;
  double deposit_h = 2.0;  // h_dep / mean spacing; the deposit support 2 h_dep must be < half_size
  LatticeType lattice = LatticeType::cubic;
  LatticeCentre centre = LatticeCentre::particle_at_origin;
  FaceKind faces = FaceKind::periodic;  // all faces: periodic or wall
  double eta = CubicSpline::default_eta;
  double alpha = 1.0;
};

template <int Dim>
InitialConditions<Dim> sedov_blast(const SedovParams& params);

// Noh implosion (docs/method.md sec. 4.4): uniform cold gas in [-half_size, half_size]^d with
// v = -speed r_hat (a particle exactly at the origin stays at rest).
//
// The outer boundary is not treated: faces are open, and the gas there is a free surface (no
// inflow). With p0 ~ 0 the pre-shock gas moves ballistically, so the exact pre-shock state
// rho0 (1 + speed t / r)^(d - 1) at (r, t) needs the gas that started at r + speed t; plus a
// kernel support for the density deficit of the free surface, the valid region at time t is
// r < noh_valid_radius (half_size - speed t - support * h). The default half_size 1.5 keeps
// r < 0.9 - 2h valid at t = 0.6 (shock at r = 0.2).
struct NohParams {
  double resolution = 50.0;  // particles per unit length, > 0
  double half_size = 1.5;
  double rho0 = 1.0;
  double speed = 1.0;  // inflow speed |v|, > 0
  double p0 = 1e-6;    // >= 0
  double gamma = 5.0 / 3.0;
  LatticeType lattice = LatticeType::cubic;
  LatticeCentre centre = LatticeCentre::origin_between_particles;
  double eta = CubicSpline::default_eta;
  double alpha = 1.0;
};

template <int Dim>
InitialConditions<Dim> noh_implosion(const NohParams& params);

// Radius within which the Noh state at time t is unaffected by the untreated outer surface:
// half_size - speed t - support * eta / resolution (0 if negative). support in units of h.
double noh_valid_radius(const NohParams& params, double t, double support = CubicSpline::support);

// Building block of the problems above: appends one particle per lattice site, at rest, with
// mass `mass`, rho = mass / volume per particle, specific energy u, and h, alpha, ids as in the
// header comment; p and cs from the ideal gas with `gamma`.
template <int Dim>
void append_lattice_particles(ParticleSet<Dim>& particles, const Lattice<Dim>& lattice, double mass,
                              double u, double gamma, double eta, double alpha);

// Sets p = (gamma - 1) rho u and cs = sqrt(gamma p / rho) for particles [0, n).
template <int Dim>
void set_ideal_gas_pressure(ParticleSet<Dim>& particles, std::size_t n, double gamma);

}  // namespace shockbench::solver
