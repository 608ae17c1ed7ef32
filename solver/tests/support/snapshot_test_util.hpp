#pragma once
// Shared fixtures of the snapshot tests: a scratch directory, a particle set whose every field
// holds distinct and awkward bit patterns, and metadata touching every field.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <tuple>
#include <type_traits>

#include <gtest/gtest.h>
#include <unistd.h>

#include <shockbench/solver/core/particle_set.hpp>
#include <shockbench/solver/io/snapshot.hpp>

namespace shockbench::solver::test {

template <int D>
struct DimTag {
  static constexpr int value = D;
};
using Dims = ::testing::Types<DimTag<1>, DimTag<2>, DimTag<3>>;

// A fresh directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("shockbench_") + info->test_suite_name() + "_" + info->name()
                       + "_" + std::to_string(::getpid());
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& file) const { return path_ / file; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Values that a lossy or narrowing path would change: irrational, tiny (subnormal), huge,
// negative zero, and a different value in every field and component.
inline double awkward(std::size_t i, int field, int component) {
  switch ((i + static_cast<std::size_t>(field)) % 5) {
    case 0:
      return std::sqrt(2.0 + double(i)) * std::pow(10.0, field - 8) + component / 3.0;
    case 1:
      return -std::numeric_limits<double>::denorm_min() * double(i + 1 + field);
    case 2:
      return std::numeric_limits<double>::max() / double(i + 2 + component);
    case 3:
      return component == 0 ? -0.0 : 1.0 / 3.0 - double(field);
    default:
      return std::exp(double(field) - double(i) * 0.1) * (component + 1);
  }
}

// n particles with every field filled (plus any ghosts the caller adds after them).
template <int Dim>
ParticleSet<Dim> awkward_particles(std::size_t n) {
  ParticleSet<Dim> set;
  set.resize(n);
  int field = 0;
  set.for_each_field([&](auto& values) {
    using T = typename std::remove_reference_t<decltype(values)>::value_type;
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<T, Vec<Dim>>) {
        for (int k = 0; k < Dim; ++k) values[i][k] = awkward(i, field, k);
      } else if constexpr (std::is_same_v<T, double>) {
        values[i] = awkward(i, field, 0);
      } else if constexpr (std::is_same_v<T, std::int64_t>) {
        values[i] = (std::int64_t{1} << 62) - std::int64_t(i) * 7919 - 3;
      } else {
        values[i] = static_cast<T>(255 - i % 256);
      }
    }
    ++field;
  });
  return set;
}

// Every field of the first n particles of a and b has identical bytes.
template <int Dim>
::testing::AssertionResult same_bits(const ParticleSet<Dim>& a, const ParticleSet<Dim>& b,
                                     std::size_t n) {
  if (a.size() < n || b.size() < n) return ::testing::AssertionFailure() << "too few particles";
  int field = 0, bad = -1;
  std::apply(
      [&](auto... member) {
        auto check = [&](auto m) {
          using T = typename std::remove_reference_t<decltype(a.*m)>::value_type;
          if (bad < 0 && n > 0 && std::memcmp((a.*m).data(), (b.*m).data(), n * sizeof(T)) != 0)
            bad = field;
          ++field;
        };
        (check(member), ...);
      },
      ParticleSet<Dim>::fields());
  if (bad >= 0) return ::testing::AssertionFailure() << "field " << bad << " of fields() differs";
  return ::testing::AssertionSuccess();
}

// Same keys in the same order and the same values, doubles compared bit for bit (-0.0 != 0.0).
inline ::testing::AssertionResult same_list(const AttributeList& a, const AttributeList& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " entries vs " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].first != b[i].first)
      return ::testing::AssertionFailure()
             << "key " << i << ": " << a[i].first << " vs " << b[i].first;
    if (a[i].second.index() != b[i].second.index())
      return ::testing::AssertionFailure() << "type of " << a[i].first << " differs";
    const auto* x = std::get_if<double>(&a[i].second);
    const auto* y = std::get_if<double>(&b[i].second);
    const bool same = x ? std::memcmp(x, y, sizeof(double)) == 0 : a[i].second == b[i].second;
    if (!same) return ::testing::AssertionFailure() << "value of " << a[i].first << " differs";
  }
  return ::testing::AssertionSuccess();
}

template <int Dim>
SnapshotMetadata<Dim> full_metadata() {
  SnapshotMetadata<Dim> md;
  md.time = 0.1 + 1e-17;
  md.step = 1234567890123;
  md.dt = 1.0 / 3.0e4;
  md.next_output_index = 7;
  md.run_state = {{"LastOutputTime", 0.0987654321}, {"Substeps", std::int64_t{-5}}};
  for (int k = 0; k < Dim; ++k) {
    md.box.lo[k] = -0.5 - 0.1 * k;
    md.box.hi[k] = 0.7 + 0.3 * k;
    md.box.periodic[k] = (k % 2) == 1;
  }
  md.code_version = "0.1.0";
  md.git_commit = "0123456789abcdef0123456789abcdef01234567";
  md.build_flags = "-O3 -march=native -fno-math-errno";
  md.scheme_name = "Traditional SPH";
  md.scheme_reference = "Price (2012), J. Comput. Phys. 231, 759";
  md.kernel = "cubic spline";
  md.eta = 1.2;
  md.cfl = 0.3;
  md.scheme_parameters = {{"Viscosity alpha", 1.0},
                          {"Viscosity beta", 2.0},
                          {"Switch", std::string("Morris-Monaghan")},
                          {"Switch alpha_min", 0.1}};
  md.parameters = {{"Hydro:gamma", 5.0 / 3.0},
                   {"Case:name", std::string("sod")},
                   {"Resolution:n", std::int64_t{400}},
                   {"Output:dir", std::string("")},
                   {"A:zero", -0.0}};
  md.extra_groups = {{"Machine",
                      {{"cores", std::int64_t{2}}, {"cpu", std::string("x86-64")}},
                      {{"Levels", {0.0, 1.0, -0.0, 1e300}}, {"None", {}}}},
                     {"Empty", {}, {}}};
  return md;
}

}  // namespace shockbench::solver::test
