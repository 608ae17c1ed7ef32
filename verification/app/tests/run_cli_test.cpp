// `shockbench run` on bad input: every mistake a person can make on the command line or in a case
// file gets one line on standard error naming what is wrong and what is allowed, exit status 2,
// nothing on standard output and no output folder.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_program.hpp"
#include <gtest/gtest.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using shockbench::testing::run_shockbench;

struct BadInput {
  std::string arguments;
  std::string expect_in_message;  // what the line must name
};

class RunBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(RunBadInput, GivesOneLineExitsWithTwoAndWritesNothing) {
  const fs::path out =
      fs::temp_directory_path() / ("shockbench_run_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const auto r = run_shockbench("run " + GetParam().arguments + " --quiet --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect_in_message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(out)) << "an output folder was written";
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    Cli, RunBadInput,
    ::testing::Values(
        BadInput{"nosuch",
                 "case 'nosuch' is unknown (allowed: noh, sedov, sod, wedge, windtunnel-step)"},
        BadInput{"sod --resolution -5", "--resolution: -5 is out of range"},
        BadInput{"sod --resolution 0", "--resolution: 0 is out of range"},
        BadInput{"sod --set Scheme:cfl=1.0", "cfl = 1 is out of range"},
        BadInput{"sod --set Scheme:cfl=1.5", "cfl = 1.5 is out of range"},
        BadInput{"sod --variant nosuch", "variant 'nosuch' is unknown (allowed: standard"},
        BadInput{"sod --set Scheme:nokey=1", "scheme parameter 'nokey' is unknown (allowed:"},
        BadInput{"sod --set Nosuch:key=1", "unknown key Nosuch:key"},
        BadInput{"sod --set Scheme:cfl", "Scheme:cfl"},
        BadInput{"sod --set InitialConditions:gamma=0.5", "gamma"},
        BadInput{"sod --set Case:end_time=-1", "Case:end_time = -1 is out of range"},
        BadInput{"sod --dim 4", "--dim"}, BadInput{"sod --dim 0", "--dim"},
        BadInput{"sod --dim 3 --set InitialConditions:lattice_3d=hexagonal", "lattice_3d"},
        BadInput{"sedov --dim 1", "case sedov runs in 2, 3 dimensions"},
        BadInput{"sod --set Case:problem=wedge", "--dim: case sod runs in 2 dimensions only"},
        BadInput{"sod --threads 0", "--threads: 0 is out of range"},
        BadInput{"sedov --dim 3 --resolution 16 --set InitialConditions:gamma=1.6666666666666667 "
                 "--set Case:end_time=0.1",
                 "cases/sedov.yaml: Metrics:r_window [0, 0.45] does not contain the shock at r = "
                 "0.4585 at t = 0.1 (gamma 1.66667) with a margin of 2% of its width (0.009): "
                 "widen the window or shorten Case:end_time"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
      return "Case" + std::to_string(info.index);
    });

// A case file with a misspelt key or a value out of range is named with the file and the key.
TEST(RunBadInput, AnOutputFolderBelowAFileIsRefusedBeforeTheRun) {
  const fs::path file =
      fs::temp_directory_path() / ("shockbench_run_file_" + std::to_string(::getpid()));
  std::ofstream(file) << "not a folder\n";
  for (const std::string command : {"run sod --resolution 50 --quiet", "verify --cases sod:1"}) {
    const auto r = run_shockbench(command + " --out " + (file / "sub").string());
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("which is not a folder"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::remove(file);
}

TEST(RunBadInput, ACaseFileErrorNamesTheFileAndTheKey) {
  const fs::path dir =
      fs::temp_directory_path() / ("shockbench_cases_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  auto write_sod = [&](const std::string& extra) {
    std::ofstream f(dir / "sod.yaml");
    f << "Case:\n  problem: sod\n  dims: [1]\n  end_time: 0.2\n"
      << extra << "Resolution:\n  default: 100\n  ladder_1d: [100]\n  quick_1d: [100]\n"
      << "InitialConditions:\n  gamma: 1.4\n  rho_left: 1.0\n  p_left: 1.0\n  v_left: 0.0\n"
      << "  rho_right: 0.125\n  p_right: 0.1\n  v_right: 0.0\n  x_min: -0.5\n"
      << "  x_diaphragm: 0.0\n  x_max: 0.5\n"
      << "Metrics:\n  profile: x\n  bins: 50\n  x_window: [-0.4, 0.4]\n";
  };
  write_sod("  end_tme: 0.3\n");
  auto r = run_shockbench("run sod --cases " + dir.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("sod.yaml: unknown key Case:end_tme (allowed in Case:"), std::string::npos)
      << r.err;
  write_sod("  snapshots: 0\n");
  r = run_shockbench("run sod --cases " + dir.string() + " --quiet --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("sod.yaml: Case:snapshots = 0 is out of range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

// The listing docs/extending.md points to: every Scheme key with its range and default.
TEST(RunHelpScheme, ListsEveryKeyWithItsRangeAndDefault) {
  const auto r = run_shockbench("run --help-scheme");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("  cfl               C in dt = C h/v_sig (default 0.3; allowed: in (0, 1))"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(default none; allowed: none, balsara, morris_monaghan, cullen_dehnen)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 23) << r.out;  // a title, 22 keys
}

}  // namespace
