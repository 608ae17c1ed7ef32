#pragma once
// The exact solutions against the tables they are published in: the self-check behind
// `shockbench reference check`. Each row names its source; the tolerance is the rounding of the
// printed digits (half a unit in the last one) unless its note says why it is wider.

#include <string>
#include <vector>

namespace shockbench::verification {

struct PublishedCheck {
  std::string solution;  // riemann, oblique, normal-shock, sedov, noh
  std::string quantity;  // what is compared, with its parameters
  std::string source;    // table or equation it is printed in
  double published = 0.0;
  double computed = 0.0;
  double tolerance = 0.0;  // relative
  std::string note;        // why a tolerance is wider than the printed digits, if it is
  double relative_error() const;
  bool pass() const { return relative_error() <= tolerance; }
};

std::vector<PublishedCheck> run_published_checks();

// A fixed-width table (solution, quantity, published, computed, error, tolerance, PASS/FAIL)
// followed by a summary line.
std::string format_published_checks(const std::vector<PublishedCheck>& checks);

}  // namespace shockbench::verification
