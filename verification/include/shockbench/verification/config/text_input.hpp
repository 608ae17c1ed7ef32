#pragma once
// Strict parsing of numbers from command-line values and text files: a malformed value is an
// error that names where it came from, never a silent zero.

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace shockbench::verification {

// Parses a whole string as a finite double ("1e-3", "-0.5"); throws std::invalid_argument
// "<what>: '<text>' is not a number" otherwise.
double parse_number(std::string_view text, std::string_view what);

// Parses "A,B,C" into three finite doubles; throws naming `what` and the expected form.
std::array<double, 3> parse_triple(std::string_view text, std::string_view what,
                                   std::string_view form);

// Reads one number per line from `path` ("-" reads standard input); blank lines and lines
// starting with '#' are skipped. Throws std::invalid_argument naming the file and line.
std::vector<double> read_positions(const std::string& path);

}  // namespace shockbench::verification
