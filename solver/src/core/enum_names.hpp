#pragma once
// The text names of an enum, one table per enum ({value, "name"}, in declaration order), and the
// parse and to_string that read it, with one message for an unknown name:
//   <what> '<name>' is unknown (allowed: <name 1>, <name 2>, ...)

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace shockbench::solver {

template <typename Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, std::string_view>, N>;

// The names, comma-separated, in table order.
template <typename Enum, std::size_t N>
std::string allowed_names(const EnumNames<Enum, N>& names) {
  std::string allowed;
  for (const auto& [value, text] : names)
    allowed += (allowed.empty() ? "" : ", ") + std::string(text);
  return allowed;
}

// The value named `name`; throws std::invalid_argument with the message above.
template <typename Enum, std::size_t N>
Enum parse_enum(std::string_view what, std::string_view name, const EnumNames<Enum, N>& names) {
  for (const auto& [value, text] : names) {
    if (text == name) return value;
  }
  throw std::invalid_argument(std::string(what) + " '" + std::string(name)
                              + "' is unknown (allowed: " + allowed_names(names) + ")");
}

// The name of `value`, "unknown" for a value outside the table.
template <typename Enum, std::size_t N>
constexpr std::string_view enum_name(Enum value, const EnumNames<Enum, N>& names) {
  for (const auto& [v, text] : names) {
    if (v == value) return text;
  }
  return "unknown";
}

}  // namespace shockbench::solver
