#pragma once
// `shockbench compare`: the same runs as a suite, read side by side per case. For each case and
// dimension, per variant: the L1 norms of the finest finished run, the fitted orders over the
// ladder, wall time, particles and neighbours per particle; and per field the variant with the
// smallest error.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <shockbench/verification/suite/suite_results.hpp>

namespace shockbench::verification {

struct VariantRow {
  std::string variant;
  double resolution = 0.0;  // of the finest finished run
  std::size_t particles = 0;
  double neighbours = 0.0;
  double wall_s = 0.0;         // of the finest run
  double ladder_wall_s = 0.0;  // of every run of the ladder
  std::vector<double> l1;      // per field, the finest run's L1 (particle weighting); NaN if none
  std::vector<double> order;   // per field, the fitted order; NaN if no fit
  // The finest run's case metrics among comparison_metrics() (the wedge's angle error, the wind
  // tunnel's features, Sedov's radius error, ...): the figures of the cases without an exact
  // solution at the particles.
  std::map<std::string, double> metrics;
};

// Metric keys the comparison shows when a run has them, in this order.
const std::vector<std::string>& comparison_metrics();

struct CaseComparison {
  std::string case_name;
  int dim = 1;
  std::vector<std::string> fields;  // rho, u, p, e
  std::vector<VariantRow> rows;
  std::vector<std::string> best;  // per field, the variant with the smallest L1 (at the same
                                  // resolution as the others' finest; "" when not comparable)
};

std::vector<CaseComparison> compare_variants(const SuitePlan& plan,
                                             const std::vector<RunOutcome>& outcomes,
                                             const std::vector<SuiteFit>& fits);

std::string comparison_table(const std::vector<CaseComparison>& cases);
nlohmann::json comparison_json(const std::vector<CaseComparison>& cases);

}  // namespace shockbench::verification
