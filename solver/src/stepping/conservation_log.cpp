#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <shockbench/solver/stepping/conservation_log.hpp>

namespace shockbench::solver {

template <int Dim>
std::string ConservationLog<Dim>::header() {
  static constexpr const char* axis[3] = {"x", "y", "z"};
  std::string h = "step,time,dt,mass";
  for (int k = 0; k < Dim; ++k) h += std::string(",momentum_") + axis[k];
  h += ",kinetic_energy,thermal_energy,total_energy,mass_error";
  for (int k = 0; k < Dim; ++k) h += std::string(",momentum_") + axis[k] + "_error";
  h += ",energy_error";
  return h;
}

template <int Dim>
ConservationLog<Dim>::ConservationLog(const std::filesystem::path& path,
                                      const ConservedTotals<Dim>& initial,
                                      std::string_view kept_rows)
    : path_(path), out_(path, std::ios::out | std::ios::trunc), initial_(initial) {
  if (!out_) throw std::runtime_error("conservation log: cannot open " + path.string());
  out_.precision(std::numeric_limits<double>::max_digits10);
  out_ << header() << '\n' << kept_rows << std::flush;
  if (!out_) throw std::runtime_error("conservation log: cannot write " + path_.string());
}

template <int Dim>
void ConservationLog<Dim>::record(std::int64_t step, double time, double dt,
                                  const ConservedTotals<Dim>& now) {
  if (!out_.is_open()) throw std::runtime_error("conservation log: " + path_.string() + " closed");
  const auto e = conservation_errors(initial_, now);
  out_ << step << ',' << time << ',' << dt << ',' << now.mass;
  for (int k = 0; k < Dim; ++k) out_ << ',' << now.momentum[k];
  out_ << ',' << now.kinetic << ',' << now.thermal << ',' << now.total() << ',' << e.mass;
  for (int k = 0; k < Dim; ++k) out_ << ',' << e.momentum[k];
  out_ << ',' << e.energy << '\n' << std::flush;
  if (!out_) throw std::runtime_error("conservation log: write to " + path_.string() + " failed");
}

template <int Dim>
std::string ConservationLog<Dim>::rows_through(const std::filesystem::path& path,
                                               std::int64_t last_step) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("conservation log " + path.string() + " cannot be read");
  std::string line;
  if (!std::getline(in, line) || line != header())
    throw std::runtime_error("conservation log " + path.string() + " does not start with the "
                             + std::to_string(Dim) + "D header");
  std::string rows;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline after it: torn by a kill
    char* end = nullptr;
    const long long step = std::strtoll(line.c_str(), &end, 10);
    if (end == line.c_str() || *end != ',')
      throw std::runtime_error("conservation log " + path.string() + ": a row does not start "
                               "with a step number");
    if (step > last_step) break;
    rows += line;
    rows += '\n';
  }
  return rows;
}

template <int Dim>
void ConservationLog<Dim>::close() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    throw std::runtime_error("conservation log: " + path_.string() + " is incomplete");
  }
}

template class ConservationLog<1>;
template class ConservationLog<2>;
template class ConservationLog<3>;

}  // namespace shockbench::solver
