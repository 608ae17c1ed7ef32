// `judge` on snapshots whose error is known analytically (shock_fixtures.hpp): the exact solution
// plus a constant offset in every field, written in SWIFT's and Phantom's layouts by writers that
// follow those codes' documented output. Every norm must come back as the offset: to 1e-12
// relative where the layout stores doubles, to float precision where it stores floats.

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <shockbench/testing/close_to.hpp>
#include <shockbench/testing/files.hpp>
#include <shockbench/testing/foreign_snapshots.hpp>
#include <shockbench/testing/shock_fixtures.hpp>
#include <shockbench/verification/judge/judge.hpp>
#include <shockbench/verification/norms/errors_file.hpp>

namespace shockbench::verification {
namespace {

namespace st = shockbench::testing;

constexpr double kDelta = 1e-3;

// Float storage rounds each value to 2^-24 relative; the largest value of a field in Sod's tube
// (rho 1, v 0.93, p 1, e 2.8) bounds the rounding of its error.
constexpr double kFloatTolerance = 3.0 * 2.8 / (1 << 24);

double offset_of(const std::string& field) {
  const st::Offsets d;
  return kDelta * (field == "rho" ? d.rho : field == "u" ? d.v : field == "p" ? d.p : d.u);
}

JudgeResult judge_files(const std::vector<std::filesystem::path>& files, const std::string& name,
                        std::vector<std::string> overrides = {}) {
  JudgeRequest request;
  request.snapshots = files;
  request.case_name = name;
  request.overrides = std::move(overrides);
  return judge_snapshots(CaseLibrary::embedded(), request, nullptr);
}

TEST(Judge, SwiftSnapshotOfSodGivesTheOffsetInEveryNormToFloatPrecision) {
  st::TemporaryFolder dir("judge_swift");
  const auto file = dir.path / "sod_0002.hdf5";
  st::write_swift_layout(file, st::sod_particles(0.2, kDelta));
  const JudgeResult r = judge_files({file}, "sod");
  ASSERT_EQ(r.snapshots.size(), 1u);
  const auto& s = r.snapshots[0];
  EXPECT_EQ(s.table.format, SnapshotFormat::swift);
  EXPECT_EQ(s.time, 0.2);
  EXPECT_EQ(s.gamma, 1.4);  // the file's float 1.4 matches the case's, whose value is used
  EXPECT_EQ(s.table.size(), 225u);
  ASSERT_EQ(s.outcome.errors.size(), 8u);  // 1D: rho, u, p, e with both weightings
  for (const auto& row : s.outcome.errors) {
    const std::string what = row.field + " " + row.weighting;
    EXPECT_TRUE(st::close_abs(row.L1, offset_of(row.field), kFloatTolerance, what + " L1"));
    EXPECT_TRUE(st::close_abs(row.L2, offset_of(row.field), kFloatTolerance, what + " L2"));
    EXPECT_TRUE(st::close_abs(row.Linf, offset_of(row.field), kFloatTolerance, what + " Linf"));
    EXPECT_EQ(row.resolution, 225.0);  // no label of its own: the particle count
    EXPECT_EQ(row.variant, "swift");
    EXPECT_EQ(row.mask, "x in [-0.4, 0.4]");
  }
  // SWIFT's h times Kernel gamma is the support, ShockBench's 2h.
  EXPECT_TRUE(st::close_rel(s.table.h[0], 1.2348 / 400 * 1.825742 / 2, 1e-6, "h"));
  EXPECT_TRUE(s.outcome.metrics.contains("star_density"));
}

TEST(Judge, SwiftInitialConditionsInDoublesGiveTheOffsetTo1e12) {
  // makeIC's layout: singular names, doubles, Time 0 and no pressure, so the time comes from
  // Snapshot:time and p from (gamma - 1) rho u; u is set so that p is the exact one plus 2 delta.
  st::TemporaryFolder dir("judge_ic");
  st::ForeignParticles p = st::sod_particles(0.2, kDelta);
  for (std::size_t i = 0; i < p.u.size(); ++i) p.u[i] = p.p[i] / (0.4 * p.rho[i]);
  st::SwiftOptions o;
  o.initial_conditions = true;
  const auto file = dir.path / "sod_ic.hdf5";
  st::write_swift_layout(file, p, o);
  const JudgeResult r = judge_files({file}, "sod", {"Snapshot:time=0.2"});
  const auto& s = r.snapshots[0];
  bool derived = false;
  for (const auto& n : s.table.notes) derived = derived || n.find("pressure derived") == 0;
  EXPECT_TRUE(derived);
  for (const auto& row : s.outcome.errors) {
    if (row.field == "e") continue;  // u was set from the pressure, so its error is not constant
    const std::string what = row.field + " " + row.weighting;
    EXPECT_TRUE(st::close_rel(row.L1, offset_of(row.field), 1e-12, what + " L1"));
    EXPECT_TRUE(st::close_rel(row.L2, offset_of(row.field), 1e-12, what + " L2"));
    EXPECT_TRUE(st::close_rel(row.Linf, offset_of(row.field), 1e-12, what + " Linf"));
  }
}

TEST(Judge, PhantomSedovGivesTheOffsetInParticleAndBinnedNorms) {
  st::TemporaryFolder dir("judge_phantom");
  const double hfact = 1.2;
  const auto file = dir.path / "blast_00010.h5";
  st::PhantomOptions o;
  o.time = 0.08;
  o.hfact = hfact;
  o.massoftype_gas = 1.0 / (16 * 16 * 16);
  st::write_phantom_layout(file, st::sedov_phantom_particles(0.08, 10 * kDelta, 16, hfact), o);
  const JudgeResult r = judge_files({file}, "sedov");
  ASSERT_EQ(r.dim, 3);
  const auto& s = r.snapshots[0];
  EXPECT_EQ(s.table.format, SnapshotFormat::phantom);
  ASSERT_EQ(s.outcome.errors.size(), 12u);  // 3D: particle rows with both weightings, binned-r
  // h is stored as a float and rho = m (hfact/h)^3 recovers the density to 3 x 2^-24 relative
  // of the post-shock peak (6); p and v are stored in doubles.
  const double rho_tolerance = 3.0 * 6.0 / (1 << 24);
  for (const auto& row : s.outcome.errors) {
    if (row.field == "e") continue;  // u carries the pressure, so its error is not constant
    const std::string what = row.field + " " + row.weighting + " " + row.profile;
    const double offset = 10 * offset_of(row.field);
    const double tolerance = row.field == "rho" ? rho_tolerance : 1e-12 * offset;
    EXPECT_TRUE(st::close_abs(row.L1, offset, tolerance, what + " L1"));
    EXPECT_TRUE(st::close_abs(row.Linf, offset, tolerance, what + " Linf"));
  }
  EXPECT_NEAR(s.outcome.metrics["shock_radius_exact"].get<double>(), 0.376, 1e-3);
}

TEST(Judge, PhantomLeavesOutDeadParticlesAndOtherTypes) {
  st::TemporaryFolder dir("judge_phantom_types");
  st::ForeignParticles p = st::sedov_phantom_particles(0.08, 0.0, 8, 1.2);
  st::PhantomOptions o;
  o.time = 0.08;
  o.massoftype_gas = 1.0 / 512;
  o.itype.assign(p.x.size(), 1);
  o.itype[0] = 3;    // a boundary particle
  o.itype[1] = -1;   // inactive gas is still gas
  p.h[2] = -p.h[2];  // dead (accreted)
  const auto file = dir.path / "dump.h5";
  st::write_phantom_layout(file, p, o);
  const JudgeResult r = judge_files({file}, "sedov");
  EXPECT_EQ(r.snapshots[0].table.size(), 510u);
  EXPECT_EQ(r.snapshots[0].table.m[0], 1.0 / 512);
}

TEST(Judge, TextColumnsEqualTheSwiftLayoutOfTheSameParticles) {
  st::TemporaryFolder dir("judge_columns");
  const st::ForeignParticles p = st::sod_particles(0.2, kDelta);
  std::string csv = "x,vx,m,rho,p,u,h\n", spaced = "# x vx m rho p u h\n";
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    char line[512];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", p.x[i][0],
                  p.v[i][0], p.m[i], p.rho[i], p.p[i], p.u[i], p.h[i]);
    csv += line;
    std::string row = line;
    for (char& c : row) c = c == ',' ? ' ' : c;
    spaced += row;
  }
  st::write_text(dir.path / "sod.csv", csv);
  st::write_text(dir.path / "sod.txt", spaced);
  const JudgeResult r =
      judge_files({dir.path / "sod.csv", dir.path / "sod.txt"}, "sod", {"Snapshot:time=0.2"});
  ASSERT_EQ(r.snapshots.size(), 2u);
  for (std::size_t k = 0; k < r.snapshots[0].outcome.errors.size(); ++k) {
    const auto& a = r.snapshots[0].outcome.errors[k];
    const auto& b = r.snapshots[1].outcome.errors[k];
    EXPECT_EQ(a.L1, b.L1);
    EXPECT_EQ(a.Linf, b.Linf);
    EXPECT_TRUE(st::close_rel(a.L1, offset_of(a.field), 1e-12, a.field + " L1"));
  }
  EXPECT_EQ(r.snapshots[1].run.folder, r.snapshots[0].run.folder + "-2");
}

TEST(Judge, OriginAndDiaphragmPlaceATubeInZeroToOne) {
  // SWIFT's Sod example lies in [0, 1]: the diaphragm moved by --set, or the origin shifted.
  st::TemporaryFolder dir("judge_shift");
  const auto file = dir.path / "sod.hdf5";
  st::write_swift_layout(file, st::sod_particles(0.2, kDelta, 400, 0.5));
  const JudgeResult moved = judge_files(
      {file}, "sod", {"InitialConditions:x_diaphragm=0.5", "Metrics:x_window=[0.1,0.9]"});
  const JudgeResult shifted = judge_files({file}, "sod", {"Snapshot:origin=[0.5,0,0]"});
  for (const JudgeResult* r : {&moved, &shifted}) {
    for (const auto& row : r->snapshots[0].outcome.errors)
      EXPECT_TRUE(st::close_abs(row.L1, offset_of(row.field), kFloatTolerance, row.field));
  }
}

TEST(Judge, SnapshotOriginCentresASwiftBlastInAUnitBox) {
  st::TemporaryFolder dir("judge_box");
  const auto file = dir.path / "sedov_0005.hdf5";
  st::SwiftOptions o;
  o.dim = 2;
  o.time = 0.1;
  st::write_swift_layout(file, st::sedov_box_particles(0.1, kDelta, 64), o);
  const JudgeResult plain = judge_files({file}, "sedov");
  bool told = false;
  for (const auto& n : plain.snapshots[0].table.notes)
    told = told || n.find("needs --set Snapshot:origin=[0.5,0.5]") != std::string::npos;
  EXPECT_TRUE(told);
  const JudgeResult centred = judge_files({file}, "sedov", {"Snapshot:origin=[0.5,0.5]"});
  ASSERT_EQ(centred.snapshots[0].outcome.errors.size(), 12u);
  // Floats of values up to the post-shock density 6.
  const double tolerance = 3.0 * 6.0 / (1 << 24);
  for (const auto& row : centred.snapshots[0].outcome.errors) {
    if (row.field == "e") continue;  // e grows without bound towards the centre: floats lose it
    EXPECT_TRUE(
        st::close_abs(row.L1, offset_of(row.field), tolerance, row.field + " " + row.profile));
  }
  EXPECT_NEAR(centred.snapshots[0].outcome.metrics["shock_radius_exact"].get<double>(), 0.318,
              1e-3);
}

TEST(Judge, SwiftUnitsThatAreNot1AreStatedAsAssumedAndNothingIsConverted) {
  // The cases' values have no units, so a file's are never converted: the same particles in
  // galactic units (kpc, 1e10 solar masses, kpc / (km/s)) or with no /Units give the rows of the
  // file in units of 1 bit for bit, and the summary, run.json and metrics.json say which code
  // units were assumed.
  st::TemporaryFolder dir("judge_units");
  const st::ForeignParticles p = st::sod_particles(0.2, kDelta);
  st::SwiftOptions galactic;
  galactic.unit_length = 3.08567758e21;
  galactic.unit_mass = 1.98841e43;
  galactic.unit_time = 3.08567758e16;
  st::SwiftOptions bare;
  bare.units_group = false;
  st::write_swift_layout(dir.path / "unit.hdf5", p);
  st::write_swift_layout(dir.path / "galactic.hdf5", p, galactic);
  st::write_swift_layout(dir.path / "bare.hdf5", p, bare);
  const JudgeResult unit = judge_files({dir.path / "unit.hdf5"}, "sod");
  const JudgeResult in_galactic = judge_files({dir.path / "galactic.hdf5"}, "sod");
  const JudgeResult in_none = judge_files({dir.path / "bare.hdf5"}, "sod");
  const std::string stated =
      "code units of the file assumed (/Units U_L = 3.08568e+21, U_M = 1.98841e+43, U_t = "
      "3.08568e+16): the case's values are read in those units, nothing is converted";
  EXPECT_EQ(unit.snapshots[0].table.units, "");
  EXPECT_EQ(in_galactic.snapshots[0].table.units, stated);
  EXPECT_EQ(in_none.snapshots[0].table.units,
            "code units assumed: no /Units group, so the case's values are taken in the file's "
            "units");
  for (const JudgeResult* r : {&in_galactic, &in_none}) {
    EXPECT_EQ(errors_json(r->snapshots[0].outcome.errors),
              errors_json(unit.snapshots[0].outcome.errors));
    EXPECT_EQ(r->snapshots[0].outcome.metrics, unit.snapshots[0].outcome.metrics);
  }
  EXPECT_EQ(judge_summary(unit).find("units:"), std::string::npos) << judge_summary(unit);
  EXPECT_NE(judge_summary(in_galactic).find("\n  units: " + stated + "\n"), std::string::npos)
      << judge_summary(in_galactic);

  auto written = [&](const JudgeResult& r, const std::string& name) {
    write_judgement(r, dir.path / name, "2024-01-01T00:00:00Z", 0.0, false);
    std::ifstream metrics(dir.path / name / "metrics.json");
    std::ifstream run(dir.path / name / "runs" / r.snapshots[0].run.folder / "run.json");
    return std::pair(nlohmann::json::parse(metrics)[0]["units"],
                     nlohmann::json::parse(run)["units"]);
  };
  EXPECT_EQ(written(in_galactic, "galactic"),
            std::pair(nlohmann::json(stated), nlohmann::json(stated)));
  EXPECT_EQ(written(unit, "unit"), std::pair(nlohmann::json(nullptr), nlohmann::json(nullptr)));
}

// Messages name the file and what is wrong.
void expect_refused(const std::vector<std::filesystem::path>& files, const std::string& name,
                    const std::string& words, std::vector<std::string> overrides = {}) {
  try {
    (void)judge_files(files, name, std::move(overrides));
    ADD_FAILURE() << "accepted; expected an error with '" << words << "'";
  } catch (const ParameterError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(words), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(Judge, BadFilesAreRefusedNamingTheFileAndTheProblem) {
  st::TemporaryFolder dir("judge_bad");
  const st::ForeignParticles p = st::sod_particles(0.2, kDelta, 80);
  auto swift = [&](const std::string& name, st::SwiftOptions o, st::ForeignParticles q) {
    const auto f = dir.path / name;
    st::write_swift_layout(f, q, o);
    return f;
  };
  st::SwiftOptions o;
  o.leave_out = "Masses";
  expect_refused({swift("no_masses.hdf5", o, p)}, "sod", "/PartType0/Masses is missing");
  o = {};
  o.coordinates_two_columns = true;
  expect_refused({swift("two_columns.hdf5", o, p)}, "sod", "has shape 45 x 2, expected N x 3");
  o = {};
  o.total_particles = 180;
  expect_refused({swift("part.hdf5", o, p)}, "sod", "holds 45 of the 180 gas particles");
  st::ForeignParticles nan = p;
  nan.rho[7] = std::nan("");
  expect_refused({swift("nan.hdf5", {}, nan)}, "sod", "the density of particle 7 is nan");
  o = {};
  o.gamma = 5.0f / 3.0f;
  const auto five_thirds = swift("gamma.hdf5", o, p);
  expect_refused({five_thirds}, "sod", "adiabatic index 1.66667 (/HydroScheme Adiabatic index)");
  EXPECT_NO_THROW(
      judge_files({five_thirds}, "sod", {"InitialConditions:gamma=1.6666666666666667"}));
  expect_refused({swift("sod1d.hdf5", {}, p)}, "sedov",
                 "a 1D snapshot, but --case sedov runs in 2, 3");
  const auto good = swift("good.hdf5", {}, p);
  const auto truncated = dir.path / "truncated.hdf5";
  {
    std::filesystem::copy_file(good, truncated);
    std::filesystem::resize_file(truncated, std::filesystem::file_size(good) / 2);
  }
  expect_refused({truncated}, "sod", "truncated or corrupt HDF5 file");
  const auto other = dir.path / "other.h5";
  {
    const hid_t f = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(H5Gcreate2(f, "/Grid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    H5Fclose(f);
  }
  expect_refused({other}, "sod", "unknown HDF5 layout");
  st::write_text(dir.path / "notes.txt", "a regular file\n");
  expect_refused({dir.path / "notes.txt"}, "sod",
                 "unknown layout: not HDF5, and as text columns its header 'a'");
  st::write_text(dir.path / "cols.csv", "x,vx,m,rho,p,h\n0.1,0,1,1,1,0.01\n");
  expect_refused({dir.path / "cols.csv"}, "sod", "holds no time (give --set Snapshot:time=T)");
  expect_refused({good}, "sod", "unknown key Snapshot:tme", {"Snapshot:tme=1"});
  o = {};
  o.dim = 2;
  expect_refused({swift("plane.hdf5", o, p)}, "wedge", "has no exact solution");
  expect_refused({good, dir.path / "nosuch.h5"}, "sod", "nosuch.h5: no such file");
  st::PhantomOptions po;
  po.leave_out = "hfact";
  st::write_phantom_layout(dir.path / "phantom.h5", st::sedov_phantom_particles(0.08, 0, 4, 1.2),
                           po);
  expect_refused({dir.path / "phantom.h5"}, "sedov", "/header/hfact is missing");
}

}  // namespace
}  // namespace shockbench::verification
