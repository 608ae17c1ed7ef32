#include "targets/fuzz_targets.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <shockbench/perf/record.hpp>
#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/verification/config/case_library.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/config/text_input.hpp>
#include <shockbench/verification/gates/gates.hpp>
#include <shockbench/verification/problems/case_setup.hpp>

namespace shockbench::fuzz {
namespace {

namespace fs = std::filesystem;
namespace ver = shockbench::verification;

// A run set up from fuzzed input may ask for any resolution: keep its particles to a few
// thousand, so that an input is judged in milliseconds and memory stays flat.
const char* const kSmallRun = "Run:memory_limit=0.005";

std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

const fs::path& scratch_folder() {
  static const fs::path folder = [] {
    const fs::path f =
        fs::temp_directory_path() / ("shockbench-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(f);
    return f;
  }();
  return folder;
}

template <int Dim>
void prepare(const ver::CaseLibrary& library, const ver::CaseRequest& request) {
  (void)ver::prepare_case<Dim>(library, request);
}

// Sets up a case in its dimension; refusals are ParameterError or std::invalid_argument.
void set_up(const ver::CaseLibrary& library, ver::CaseRequest request) {
  try {
    request.dim = ver::resolve_dimension(library, request);
    if (request.dim == 1) prepare<1>(library, request);
    if (request.dim == 2) prepare<2>(library, request);
    if (request.dim == 3) prepare<3>(library, request);
  } catch (const ver::ParameterError&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

std::string scratch_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const fs::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

void case_file(const std::uint8_t* data, std::size_t size) {
  const fs::path folder = scratch_folder() / "cases";
  fs::remove_all(folder);
  fs::create_directories(folder);
  {
    std::ofstream out(folder / "fuzzed.yaml", std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const auto library = ver::CaseLibrary::from_directory(folder);
    for (const auto& name : library.case_names()) {
      set_up(library, ver::CaseRequest{name, 0, 0.0, "standard", {kSmallRun}});
    }
  } catch (const ver::ParameterError&) {
  }
}

void gates_file(const std::uint8_t* data, std::size_t size) {
  try {
    (void)ver::parse_gates(text_of(data, size), "fuzzed.yaml");
  } catch (const ver::ParameterError&) {
  }
}

void set_override(const std::uint8_t* data, std::size_t size) {
  static const auto library = ver::CaseLibrary::embedded();
  // The fuzzed assignment comes last, as on a command line, so it may undo the size limit: the
  // resolution is fixed by the request, which no --set can change.
  set_up(library, ver::CaseRequest{"sod", 1, 50.0, "standard", {kSmallRun, text_of(data, size)}});
}

void positions(const std::uint8_t* data, std::size_t size) {
  try {
    (void)ver::read_positions(scratch_file(data, size, "positions.txt"));
  } catch (const std::invalid_argument&) {
  }
}

void snapshot(const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_file(data, size, "snapshot.hdf5");
  for (int dim = 1; dim <= 3; ++dim) {
    try {
      if (dim == 1) (void)solver::read_snapshot<1>(path);
      if (dim == 2) (void)solver::read_snapshot<2>(path);
      if (dim == 3) (void)solver::read_snapshot<3>(path);
    } catch (const std::runtime_error&) {
    } catch (const std::invalid_argument&) {
    }
  }
}

void perf_record(const std::uint8_t* data, std::size_t size) {
  try {
    (void)perf::read_perf_record(scratch_file(data, size, "record.json"));
  } catch (const perf::PerfRecordError&) {
  }
}

const std::vector<NamedTarget>& all_targets() {
  static const std::vector<NamedTarget> targets = {
      {"case_file", case_file}, {"gates_file", gates_file}, {"set_override", set_override},
      {"positions", positions}, {"snapshot", snapshot},     {"perf_record", perf_record}};
  return targets;
}

}  // namespace shockbench::fuzz
