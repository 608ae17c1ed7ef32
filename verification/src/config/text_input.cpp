#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <shockbench/verification/config/text_input.hpp>

namespace shockbench::verification {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

double parse_number(std::string_view text, std::string_view what) {
  const std::string_view t = trim(text);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (!t.empty() && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (t.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw std::invalid_argument(std::string(what) + ": '" + std::string(text)
                                + "' is not a finite number");
  }
  return value;
}

std::array<double, 3> parse_triple(std::string_view text, std::string_view what,
                                   std::string_view form) {
  std::array<double, 3> out{};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = text.find(',', start);
    const bool last = (k == 2);
    if (last != (comma == std::string_view::npos)) {
      throw std::invalid_argument(std::string(what) + ": '" + std::string(text) + "' must be "
                                  + std::string(form) + " (three numbers separated by commas)");
    }
    const std::string_view part = text.substr(start, last ? std::string_view::npos : comma - start);
    out[k] = parse_number(part, what);
    start = comma + 1;
  }
  return out;
}

std::vector<double> read_positions(const std::string& path) {
  std::ifstream file;
  std::istream* in = &std::cin;
  if (path != "-") {
    file.open(path);
    if (!file) throw std::invalid_argument("--at: cannot open '" + path + "'");
    in = &file;
  }
  const std::string name = path == "-" ? std::string("standard input") : path;
  std::vector<double> positions;
  std::string line;
  for (std::size_t number = 1; std::getline(*in, line); ++number) {
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    positions.push_back(parse_number(t, "--at " + name + " line " + std::to_string(number)));
  }
  if (positions.empty()) throw std::invalid_argument("--at: " + name + " holds no positions");
  return positions;
}

}  // namespace shockbench::verification
