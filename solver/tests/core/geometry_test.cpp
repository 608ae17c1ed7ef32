// Run-time geometry choice: names, parse errors, the Cartesian dimension.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace shockbench::solver
