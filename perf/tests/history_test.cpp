// Reading performance records and their history folder: Google Benchmark's JSON is grouped per
// benchmark with aggregates dropped and units converted; a corrupt, foreign or empty file is
// reported by name with its reason and skipped; files are named by time and commit and never
// overwritten.

#include <fstream>
#include <sstream>
#include <string>

#include "support/perf_test_records.hpp"
#include <gtest/gtest.h>

#include <shockbench/perf/history.hpp>
#include <shockbench/perf/record.hpp>
#include <shockbench/testing/close_to.hpp>

namespace shockbench::perf {
namespace {

using shockbench::testing::close_rel;
using shockbench::testing::record_json;
using shockbench::testing::SyntheticBenchmark;
using shockbench::testing::TemporaryFolder;
using shockbench::testing::write_text;

TEST(PerfRecord, GoogleBenchmarkIterationsAreGroupedAndAggregatesDropped) {
  // As Google Benchmark 1.7 writes it with --benchmark_repetitions=2: two iterations, then
  // aggregates; times in the benchmark's unit (here us and ms), user counters alongside.
  const auto gb = nlohmann::json::parse(R"({"benchmarks": [
    {"name": "a/1", "run_name": "a/1", "run_type": "iteration", "repetitions": 2,
     "repetition_index": 0, "threads": 1, "iterations": 10, "real_time": 2.0, "cpu_time": 1.5,
     "time_unit": "us", "time/pair": 1e-9},
    {"name": "a/1", "run_name": "a/1", "run_type": "iteration", "repetitions": 2,
     "repetition_index": 1, "threads": 1, "iterations": 10, "real_time": 3.0, "cpu_time": 2.5,
     "time_unit": "us", "time/pair": 2e-9},
    {"name": "a/1_median", "run_name": "a/1", "run_type": "aggregate", "aggregate_name": "median",
     "iterations": 2, "real_time": 2.5, "cpu_time": 2.0, "time_unit": "us", "time/pair": 1.5e-9},
    {"name": "b", "run_name": "b", "run_type": "iteration", "iterations": 1, "real_time": 4.0,
     "cpu_time": 4.0, "time_unit": "ms"},
    {"name": "c", "run_name": "c", "run_type": "iteration", "iterations": 0, "real_time": 0,
     "cpu_time": 0, "time_unit": "ns", "error_occurred": true, "error_message": "wrong count"}
  ]})");
  const auto runs = benchmarks_from_google_json(gb, "kernels");
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].name, "a/1");
  EXPECT_EQ(runs[0].suite, "kernels");
  ASSERT_EQ(runs[0].cpu_time_ns.size(), 2u);
  EXPECT_TRUE(close_rel(runs[0].cpu_time_ns[0], 1500.0, 1e-15, "1.5 us in ns"));
  EXPECT_TRUE(close_rel(runs[0].real_time_ns[1], 3000.0, 1e-15, "3 us in ns"));
  ASSERT_EQ(runs[0].counters.at("time/pair").size(), 2u);
  EXPECT_TRUE(close_rel(runs[0].counters.at("time/pair")[1], 2e-9, 1e-15, "counter"));
  EXPECT_EQ(runs[0].counters.count("iterations"), 0u);  // Google Benchmark's own field
  EXPECT_TRUE(close_rel(runs[1].cpu_time_ns[0], 4e6, 1e-15, "4 ms in ns"));
  EXPECT_EQ(runs[2].error, "wrong count");
  EXPECT_TRUE(runs[2].cpu_time_ns.empty());
}

TEST(PerfRecord, RecordCarriesCommitAndControlSuite) {
  const auto r = shockbench::testing::record(
      "2026-12-14T02:15:00Z", "abcdef0123456789", 100.0,
      {{"control/triad", "control", {1, 2, 3}}, {"k/3D", "kernels", {4, 5, 6}}});
  EXPECT_EQ(r.commit, "abcdef0123456789");
  EXPECT_EQ(r.recorded_at, "2026-12-14T02:15:00Z");
  ASSERT_EQ(r.benchmarks.size(), 2u);
  EXPECT_TRUE(r.find("control/triad")->is_control());
  EXPECT_FALSE(r.find("k/3D")->is_control());
  EXPECT_EQ(r.find("k/3D")->cpu_time_ns.size(), 3u);  // the aggregate entry is not a sample
  EXPECT_EQ(r.find("missing"), nullptr);
}

TEST(PerfRecord, ForeignOrNewerFilesAreRejectedWithAReason) {
  try {
    perf_record_from_json(nlohmann::json::parse(R"({"benchmarks": []})"));
    FAIL() << "a bare Google Benchmark file is not a record";
  } catch (const PerfRecordError& e) {
    EXPECT_NE(std::string(e.what()).find("marker"), std::string::npos) << e.what();
  }
  auto newer = record_json("2026-12-14T02:15:00Z", "abc", 0, {});
  newer[perf_record_marker] = perf_record_schema + 1;
  try {
    perf_record_from_json(newer);
    FAIL() << "a newer schema must not be read as this one";
  } catch (const PerfRecordError& e) {
    EXPECT_NE(std::string(e.what()).find("schema version"), std::string::npos) << e.what();
  }
  auto wrong_type = record_json("2026-12-14T02:15:00Z", "abc", 0, {{"k", "kernels", {1, 2}}});
  wrong_type["suites"][0]["google_benchmark"]["benchmarks"][0]["cpu_time"] = "fast";
  EXPECT_THROW(perf_record_from_json(wrong_type), PerfRecordError);
  auto bad_context = record_json("2026-12-14T02:15:00Z", "abc", 0, {});
  bad_context["context"]["git_dirty"] = "yes";
  EXPECT_THROW(perf_record_from_json(bad_context), PerfRecordError);
}

TEST(PerfHistory, CorruptForeignAndEmptyFilesAreReportedAndSkipped) {
  TemporaryFolder dir("perf_history");
  const auto good = record_json("2026-12-14T02:15:00Z", "abc", 0, {{"k", "kernels", {1, 2, 3}}});
  write_text(dir.path / "20261214T021500Z-abc.json", good.dump());
  const std::string text = good.dump();
  write_text(dir.path / "20261214T021600Z-corrupt.json", text.substr(0, text.size() / 2));
  write_text(dir.path / "foreign.json", R"({"benchmarks": [], "context": {}})");
  write_text(dir.path / "empty.json", "");
  write_text(dir.path / "notes.txt", "not json at all");
  write_text(dir.path / ".gitkeep", "");                  // hidden: ignored silently
  std::filesystem::create_directories(dir.path / "old");  // folders: ignored

  const PerfHistory h = read_perf_history(dir.path);
  ASSERT_EQ(h.records.size(), 1u);
  EXPECT_EQ(h.records[0].file.filename(), "20261214T021500Z-abc.json");
  ASSERT_EQ(h.skipped.size(), 4u);
  std::ostringstream report;
  report_skipped(h, report);
  const std::string r = report.str();
  EXPECT_NE(r.find("skipped " + (dir.path / "20261214T021600Z-corrupt.json").string()
                   + ": not valid JSON"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("skipped " + (dir.path / "foreign.json").string()
                   + ": not a ShockBench performance record"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("skipped " + (dir.path / "empty.json").string() + ": empty file"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("skipped " + (dir.path / "notes.txt").string() + ": not valid JSON"),
            std::string::npos)
      << r;
  EXPECT_EQ(r.find(".gitkeep"), std::string::npos) << r;
}

TEST(PerfHistory, MissingFolderIsAnError) {
  EXPECT_THROW(read_perf_history("/nonexistent/shockbench/history"), std::runtime_error);
}

TEST(PerfHistory, RecordsAreOrderedByRecordTimeAndByCommitDate) {
  TemporaryFolder dir("perf_history_order");
  // File names out of order on purpose; recorded_at decides. Commit times run the other way.
  write_text(dir.path / "a.json", record_json("2026-12-14T03:00:00Z", "c3", 100, {}).dump());
  write_text(dir.path / "b.json", record_json("2026-12-14T01:00:00Z", "c1", 300, {}).dump());
  write_text(dir.path / "c.json", record_json("2026-12-14T02:00:00Z", "c2", 200, {}).dump());
  const PerfHistory h = read_perf_history(dir.path);
  ASSERT_EQ(h.records.size(), 3u);
  EXPECT_EQ(h.records[0].commit, "c1");
  EXPECT_EQ(h.records[1].commit, "c2");
  EXPECT_EQ(h.records[2].commit, "c3");
  const auto by_date = by_commit_date(h);
  EXPECT_EQ(by_date[0]->commit, "c3");
  EXPECT_EQ(by_date[1]->commit, "c2");
  EXPECT_EQ(by_date[2]->commit, "c1");
}

TEST(PerfHistory, FileStemHasTimeAndShortCommit) {
  EXPECT_EQ(record_file_stem("2026-12-14T02:15:00Z", "0123456789abcdef", false),
            "20261214T021500Z-0123456789");
  EXPECT_EQ(record_file_stem("2026-12-14T02:15:00Z", "unknown", true),
            "20261214T021500Z-unknown-dirty");
  EXPECT_THROW(record_file_stem("2026-12-14 02:15", "abc", false), std::invalid_argument);
}

TEST(PerfHistory, NewRecordNeverOverwritesAnExistingOne) {
  TemporaryFolder dir("perf_history_write");
  const auto first = write_new_record(dir.path, "20261214T021500Z-abc", "first");
  const auto second = write_new_record(dir.path, "20261214T021500Z-abc", "second");
  EXPECT_EQ(first.filename(), "20261214T021500Z-abc.json");
  EXPECT_EQ(second.filename(), "20261214T021500Z-abc-2.json");
  EXPECT_EQ(shockbench::testing::read_whole_file(first), "first");
  EXPECT_EQ(shockbench::testing::read_whole_file(second), "second");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path)) ++files;
  EXPECT_EQ(files, 2u);  // no temporary left behind
}

}  // namespace
}  // namespace shockbench::perf
