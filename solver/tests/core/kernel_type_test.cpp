// Run-time kernel choice: names, parse errors, properties by type, and the compile-time dispatch.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include <shockbench/solver/core/kernel_type.hpp>

namespace shockbench::solver {
namespace {

constexpr std::array<std::string_view, 6> names{"cubic",       "quartic",     "quintic",
                                                "wendland-c2", "wendland-c4", "wendland-c6"};

TEST(KernelType, NamesRoundTrip) {
  ASSERT_EQ(all_kernel_types.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(to_string(all_kernel_types[i]), names[i]);
    EXPECT_EQ(parse_kernel(names[i]), all_kernel_types[i]) << names[i];
    EXPECT_EQ(parse_kernel(to_string(all_kernel_types[i])), all_kernel_types[i]) << names[i];
  }
}

TEST(KernelType, UnknownNameThrowsListingAllowedNames) {
  for (const std::string_view bad : {"gaussian", "Cubic", "wendland_c2", "", "cubic "}) {
    try {
      parse_kernel(bad);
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

// Supports: Price 2012 (JCP 231:759) for the B-splines, Dehnen & Aly 2012 (MNRAS 425:1068)
// with H = 2h for the Wendland kernels. Default eta: Phantom's hfact_default per kernel
// (Price et al. 2018, PASA 35:e031).
TEST(KernelType, SupportAndDefaultEta) {
  constexpr std::array<double, 6> support{2.0, 2.5, 3.0, 2.0, 2.0, 2.0};
  constexpr std::array<double, 6> eta{1.2, 1.1, 1.0, 1.3, 1.5, 1.6};
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(support_of(all_kernel_types[i]), support[i]) << names[i];
    EXPECT_EQ(default_eta_of(all_kernel_types[i]), eta[i]) << names[i];
  }
}

template <int Dim>
void expect_dispatch_to(KernelType type) {
  const auto [name, dim] = with_kernel<Dim>(type, []<typename K>() {
    return std::pair<std::string_view, int>{K::Definition::name, K::dim};
  });
  EXPECT_EQ(name, to_string(type));
  EXPECT_EQ(dim, Dim);
}

TEST(KernelType, DispatchInstantiatesTheChosenKernelAndDimension) {
  for (const KernelType type : all_kernel_types) {
    expect_dispatch_to<1>(type);
    expect_dispatch_to<2>(type);
    expect_dispatch_to<3>(type);
  }
}

TEST(KernelType, DispatchRejectsAValueOutsideTheEnum) {
  const auto bogus = static_cast<KernelType>(99);
  EXPECT_THROW(with_kernel<3>(bogus, []<typename K>() { return K::support; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace shockbench::solver
