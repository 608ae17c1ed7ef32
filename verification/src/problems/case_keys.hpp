#pragma once
// Key readers shared by the case set-up and the problems: keys given per dimension or for all,
// and the lattice choice.

#include <string>
#include <vector>

#include <shockbench/verification/config/parameter_set.hpp>

namespace shockbench::verification {

// The section of a problem's own keys.
inline const std::string kIC = "InitialConditions";

// What InitialConditions:lattice may name (solver::parse_lattice).
inline const std::vector<std::string> kLattices = {"cubic", "close_packed", "body_centred"};

// end_time, 2 -> end_time_2d.
std::string dim_key(const std::string& base, int dim);

// The key to read of one that may be given per dimension (end_time_2d) or for all (end_time):
// the per-dimension key wins, unless the general one was given on the command line.
std::string key_for_dim(const ParameterSet& p, const std::string& section, const std::string& key,
                        int dim);

double per_dim_number(ParameterSet& p, const std::string& section, const std::string& key, int dim,
                      Range range);

// The same for a choice (lattice_3d or lattice); the general key is read either way, so a case
// file may give both.
std::string per_dim_choice(ParameterSet& p, const std::string& section, const std::string& key,
                           int dim, const std::vector<std::string>& allowed,
                           const std::string& fallback);

}  // namespace shockbench::verification
