// Run-time geometry choice: names, parse errors, the Cartesian dimension, and the dispatch to a
// curvilinear kernel.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <gtest/gtest.h>

#include <shockbench/solver/core/curvilinear_dispatch.hpp>
#include <shockbench/solver/core/geometry.hpp>

namespace shockbench::solver {
namespace {

constexpr std::array<std::string_view, 3> names{"planar", "cylindrical", "spherical"};

TEST(Geometry, NamesRoundTrip) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(to_string(all_geometries[i]), names[i]);
    EXPECT_EQ(parse_geometry(names[i]), all_geometries[i]) << names[i];
  }
}

TEST(Geometry, UnknownNameThrowsListingAllowedNames) {
  for (const std::string_view bad : {"Spherical", "sphere", "", "planar "}) {
    try {
      parse_geometry(bad);
      ADD_FAILURE() << "no exception for '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("'" + std::string(bad) + "'"), std::string::npos) << message;
      for (const std::string_view name : names) {
        EXPECT_NE(message.find(name), std::string::npos) << message << " lacks " << name;
      }
    }
  }
}

TEST(Geometry, CartesianDimensionIsOneTwoThree) {
  EXPECT_EQ(cartesian_dimension(Geometry::planar), 1);
  EXPECT_EQ(cartesian_dimension(Geometry::cylindrical), 2);
  EXPECT_EQ(cartesian_dimension(Geometry::spherical), 3);
}

TEST(Geometry, DispatchInstantiatesTheChosenKernelAndGeometry) {
  for (const Geometry geometry : all_geometries) {
    for (const KernelType type : all_kernel_types) {
      const auto [name, dim] = with_curvilinear_kernel(geometry, type, []<typename K>() {
        return std::pair<std::string_view, int>{K::Definition::name, K::cartesian_dim};
      });
      EXPECT_EQ(name, to_string(type));
      EXPECT_EQ(dim, cartesian_dimension(geometry));
    }
  }
  // The spherical M4 is the closed form; its cylindrical twin reads a table.
  EXPECT_TRUE((with_curvilinear_kernel(Geometry::spherical, KernelType::cubic, []<typename K>() {
    return std::is_same_v<K, SphericalCubicSplineKernel>;
  })));
  EXPECT_TRUE((with_curvilinear_kernel(Geometry::cylindrical, KernelType::cubic, []<typename K>() {
    return std::is_same_v<K, TabulatedCurvilinearKernel<CubicSpline, 2>>;
  })));
}

TEST(Geometry, DispatchRejectsAValueOutsideTheEnum) {
  const auto bogus = static_cast<Geometry>(7);
  EXPECT_THROW(
      with_curvilinear_kernel(bogus, KernelType::cubic, []<typename K>() { return K::support; }),
      std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
