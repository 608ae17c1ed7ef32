#pragma once
// The readers of untrusted input, each behind one function of the bytes it reads: the fuzzers
// (one libFuzzer executable per target) and the corpus replay test call the same code. A reader
// may refuse its input only with the error it documents (ParameterError and std::invalid_argument
// become exit status 2, PerfRecordError a skipped file); anything else escaping, a crash or a
// sanitizer report is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace shockbench::fuzz {

using Target = void (*)(const std::uint8_t* data, std::size_t size);

struct NamedTarget {
  std::string_view name;
  Target run;
};

void case_file(const std::uint8_t* data, std::size_t size);
void gates_file(const std::uint8_t* data, std::size_t size);
void set_override(const std::uint8_t* data, std::size_t size);
void positions(const std::uint8_t* data, std::size_t size);
void snapshot(const std::uint8_t* data, std::size_t size);
void perf_record(const std::uint8_t* data, std::size_t size);

// Every target, by the name of its corpus folder (testing/fuzz/corpus/<name>/).
const std::vector<NamedTarget>& all_targets();

// A fresh file holding the bytes, in a folder private to this process, for the readers that take
// a path; overwritten by the next call.
std::string scratch_file(const std::uint8_t* data, std::size_t size, const std::string& name);

}  // namespace shockbench::fuzz
