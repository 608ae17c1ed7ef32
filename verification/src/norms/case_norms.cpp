#include <algorithm>
#include <cmath>

#include <shockbench/verification/norms/case_norms.hpp>

namespace shockbench::verification {

template <int Dim>
SampledExact sample_exact(const solver::ParticleSet<Dim>& particles, std::size_t n,
                          const ExactSolution& exact, double t, ProfileCoordinate coordinate) {
  SampledExact s;
  for (auto* v : {&s.coordinate, &s.rho, &s.u, &s.p, &s.e, &s.sph_rho, &s.sph_u, &s.sph_p, &s.sph_e,
                  &s.volume, &s.h}) {
    v->resize(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = particles.x[i];
    const auto& v = particles.v[i];
    double c = x[0], speed = v[0];
    if (coordinate == ProfileCoordinate::r) {
      c = x.norm();
      speed = c > 0 ? x.dot(v) / c : 0.0;  // radial velocity
    }
    const auto state = exact.at(c, t);
    s.coordinate[i] = c;
    s.rho[i] = state.rho;
    s.u[i] = state.u;
    s.p[i] = state.p;
    s.e[i] = state.e;
    s.sph_rho[i] = particles.rho[i];
    s.sph_u[i] = speed;
    s.sph_p[i] = particles.p[i];
    s.sph_e[i] = particles.u[i];
    s.volume[i] = particles.m[i] / particles.rho[i];
    s.h[i] = particles.h[i];
  }
  return s;
}

namespace {

std::string describe_mask(const MetricsSpec& m, ProfileCoordinate c) {
  std::string out;
  const char* name = c == ProfileCoordinate::x ? "x" : "r";
  if (m.window_lo > -1e299 || m.window_hi < 1e299) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "%s in [%g, %g]", name, m.window_lo, m.window_hi);
    out += buffer;
  }
  auto add = [&](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
  char buffer[64];
  if (m.mask.jump_window_h > 0) {
    std::snprintf(buffer, sizeof buffer, "jumps +-%gh", m.mask.jump_window_h);
    add(buffer);
  }
  if (m.mask.origin_window_h > 0) {
    std::snprintf(buffer, sizeof buffer, "origin %gh", m.mask.origin_window_h);
    add(buffer);
  }
  return out.empty() ? "none" : out;
}

struct Field {
  const char* name;
  const std::vector<double>* sph;
  const std::vector<double>* exact;
};

}  // namespace

std::vector<ErrorRow> compute_error_rows(const SampledExact& s, int dim,
                                         const std::vector<double>& jumps,
                                         const MetricsSpec& metrics, const ErrorRow& base) {
  const std::size_t n = s.coordinate.size();
  std::vector<std::uint8_t> keep = build_mask(s.coordinate, s.h, jumps, metrics.mask);
  for (std::size_t i = 0; i < n; ++i) {
    if (s.coordinate[i] < metrics.window_lo || s.coordinate[i] > metrics.window_hi) keep[i] = 0;
  }
  double spacing = 0.0;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    spacing += std::pow(s.volume[i], 1.0 / dim);
    ++kept;
  }
  spacing = kept ? spacing / double(kept) : 0.0;
  const std::string mask = describe_mask(metrics, metrics.profile);
  const Field fields[] = {{"rho", &s.sph_rho, &s.rho},
                          {"u", &s.sph_u, &s.u},
                          {"p", &s.sph_p, &s.p},
                          {"e", &s.sph_e, &s.e}};
  std::vector<ErrorRow> rows;
  for (const Field& f : fields) {
    for (Weighting w : {Weighting::particle, Weighting::volume}) {
      ErrorRow r = base;
      r.field = f.name;
      r.weighting = std::string(to_string(w));
      r.profile = "particles";
      r.mask = mask;
      r.h_mean = spacing;
      const NormValues v = error_norms(
          *f.sph, *f.exact,
          w == Weighting::volume ? std::span<const double>(s.volume) : std::span<const double>(),
          keep);
      r.n = v.n;
      r.L1 = v.L1;
      r.L2 = v.L2;
      r.Linf = v.Linf;
      rows.push_back(r);
    }
  }
  if (dim > 1) {
    // Bins over the window (clipped to the particles), compared with the exact solution at each
    // bin's mean coordinate; bins within the mask windows (at the mean spacing) are left out.
    double lo = metrics.window_lo, hi = metrics.window_hi;
    const auto [mn, mx] = std::minmax_element(s.coordinate.begin(), s.coordinate.end());
    lo = std::max(lo, *mn);
    hi = std::min(hi, *mx);
    const BinnedProfile at = bin_profile(s.coordinate, s.coordinate, lo, hi, metrics.bins);
    for (const Field& f : fields) {
      const BinnedProfile sph = bin_profile(s.coordinate, *f.sph, lo, hi, metrics.bins);
      const BinnedProfile ex = bin_profile(s.coordinate, *f.exact, lo, hi, metrics.bins);
      std::vector<double> bin_sph, bin_exact, bin_c, bin_h;
      for (std::size_t b = 0; b < metrics.bins; ++b) {
        if (sph.count[b] == 0) continue;
        bin_sph.push_back(sph.mean[b]);
        bin_exact.push_back(ex.mean[b]);  // the exact solution averaged like the particles
        bin_c.push_back(at.mean[b]);
        bin_h.push_back(spacing);
      }
      const auto bin_keep = build_mask(bin_c, bin_h, jumps, metrics.mask);
      const NormValues v = error_norms(bin_sph, bin_exact, {}, bin_keep);
      ErrorRow r = base;
      r.field = f.name;
      r.weighting = "bin";
      r.profile = metrics.profile == ProfileCoordinate::x ? "binned-x" : "binned-r";
      r.mask = mask;
      r.h_mean = spacing;
      r.n = v.n;
      r.L1 = v.L1;
      r.L2 = v.L2;
      r.Linf = v.Linf;
      rows.push_back(r);
    }
  }
  return rows;
}

template SampledExact sample_exact<1>(const solver::ParticleSet<1>&, std::size_t,
                                      const ExactSolution&, double, ProfileCoordinate);
template SampledExact sample_exact<2>(const solver::ParticleSet<2>&, std::size_t,
                                      const ExactSolution&, double, ProfileCoordinate);
template SampledExact sample_exact<3>(const solver::ParticleSet<3>&, std::size_t,
                                      const ExactSolution&, double, ProfileCoordinate);

}  // namespace shockbench::verification
