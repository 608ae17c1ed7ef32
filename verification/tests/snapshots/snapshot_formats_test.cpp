// The snapshot readers one by one: which layout a file is detected as, and what each reads.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <shockbench/solver/io/snapshot.hpp>
#include <shockbench/testing/files.hpp>
#include <shockbench/testing/foreign_snapshots.hpp>
#include <shockbench/testing/shock_fixtures.hpp>
#include <shockbench/verification/config/parameter_set.hpp>
#include <shockbench/verification/snapshots/snapshot_formats.hpp>

namespace shockbench::verification {
namespace {

namespace st = shockbench::testing;

TEST(SnapshotFormats, EachLayoutIsDetectedFromTheFile) {
  st::TemporaryFolder dir("formats");
  const st::ForeignParticles p = st::sod_particles(0.2, 0.0, 16);
  st::write_swift_layout(dir.path / "swift.hdf5", p);
  st::SwiftOptions ic;
  ic.initial_conditions = true;
  st::write_swift_layout(dir.path / "ic.hdf5", p, ic);
  st::PhantomOptions po;
  st::write_phantom_layout(dir.path / "phantom.h5", st::sedov_phantom_particles(0.08, 0, 2, 1.2),
                           po);
  st::write_text(dir.path / "cols.txt", "x vx m rho p h\n0 0 1 1 1 0.1\n");
  solver::ParticleSet<2> ps;
  ps.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    ps.x[i] = {0.1 * double(i), 0.2};
    ps.m[i] = ps.rho[i] = ps.h[i] = 1.0;
  }
  solver::SnapshotMetadata<2> md;
  md.time = 0.5;
  md.scheme_name = "standard";
  md.parameters = {{"Run:resolution", std::string("64.000000")},
                   {"InitialConditions:gamma", std::string("1.4")}};
  solver::write_snapshot<2>(dir.path / "own.h5", ps, 3, md);
  EXPECT_EQ(detect_snapshot_format(dir.path / "swift.hdf5"), SnapshotFormat::swift);
  EXPECT_EQ(detect_snapshot_format(dir.path / "ic.hdf5"), SnapshotFormat::swift);
  EXPECT_EQ(detect_snapshot_format(dir.path / "phantom.h5"), SnapshotFormat::phantom);
  EXPECT_EQ(detect_snapshot_format(dir.path / "cols.txt"), SnapshotFormat::columns);
  EXPECT_EQ(detect_snapshot_format(dir.path / "own.h5"), SnapshotFormat::shockbench);
  const ParticleTable own = read_particle_table(dir.path / "own.h5", std::nullopt);
  EXPECT_EQ(own.dim, 2);
  EXPECT_EQ(own.time, 0.5);
  EXPECT_EQ(own.gamma, 1.4);
  EXPECT_EQ(own.resolution, 64.0);
  EXPECT_EQ(own.variant, "standard");
  EXPECT_EQ(own.x[2][0], 0.2);
  EXPECT_EQ(own.x[2][1], 0.2);
  // A ShockBench file read as SWIFT's layout reads the same particles.
  const ParticleTable as_swift = read_particle_table(dir.path / "own.h5", SnapshotFormat::swift);
  EXPECT_EQ(as_swift.x[2][0], 0.2);
  EXPECT_THROW(read_particle_table(dir.path / "swift.hdf5", SnapshotFormat::columns),
               ParameterError);
  EXPECT_THROW(parse_snapshot_format("gadget"), ParameterError);
  EXPECT_FALSE(parse_snapshot_format("auto").has_value());
}

TEST(SnapshotFormats, SwiftInitialConditionsReadLikeSnapshots) {
  st::TemporaryFolder dir("formats_ic");
  const st::ForeignParticles p = st::sod_particles(0.2, 0.0, 16);
  st::SwiftOptions o;
  o.double_velocities = true;
  st::write_swift_layout(dir.path / "snap.hdf5", p, o);
  o.initial_conditions = true;
  st::write_swift_layout(dir.path / "ic.hdf5", p, o);
  const ParticleTable snap = read_particle_table(dir.path / "snap.hdf5", std::nullopt);
  const ParticleTable ic = read_particle_table(dir.path / "ic.hdf5", std::nullopt);
  ASSERT_EQ(snap.size(), ic.size());
  EXPECT_EQ(snap.v[3][0], p.v[3][0]);  // double velocities, read exactly
  EXPECT_EQ(ic.h[3], p.h[3]);          // SmoothingLength (singular), doubles
  EXPECT_EQ(snap.h[3], double(float(p.h[3])));
  EXPECT_TRUE(ic.p.empty());  // initial conditions carry no pressure
  EXPECT_FALSE(ic.gamma.has_value());
  EXPECT_EQ(ic.time, 0.0);
  EXPECT_EQ(snap.gamma, double(1.4f));
}

TEST(SnapshotFormats, CompleteFieldsDerivesWhatAFileLacks) {
  ParticleTable t;
  t.file = "t";
  t.dim = 2;
  t.x = {{0, 0, 0}};
  t.v = {{0, 0, 0}};
  t.m = {2.0};
  t.h = {0.5};
  t.u = {3.0};
  t.eta = 1.5;
  t.h_scale = 2.0;
  complete_fields(t, 1.4);
  EXPECT_DOUBLE_EQ(t.rho[0], 2.0 * 9.0);       // m (eta/h)^2
  EXPECT_DOUBLE_EQ(t.p[0], 0.4 * 18.0 * 3.0);  // (gamma - 1) rho u
  EXPECT_DOUBLE_EQ(t.h[0], 1.0);               // scaled after the derivation
  ParticleTable bad = t;
  bad.u = {-1.0};
  bad.p.clear();
  bad.rho = {0.0};
  EXPECT_THROW(complete_fields(bad, 1.4), ParameterError);
}

TEST(SnapshotFormats, ColumnsInMemoryReadAsTheSameColumnsInAFile) {
  st::TemporaryFolder dir("formats_columns");
  st::write_text(dir.path / "cols.csv",
                 "x,y,vx,vy,m,rho,u\n0.25,0.5,1,2,0.1,3,4\n0.75,0.5,5,6,0.1,7,8\n");
  const ParticleTable file = read_particle_table(dir.path / "cols.csv", std::nullopt);
  const std::map<std::string, std::vector<double>> columns = {
      {"x", {0.25, 0.75}}, {"y", {0.5, 0.5}}, {"vx", {1, 5}}, {"vy", {2, 6}},
      {"m", {0.1, 0.1}},   {"rho", {3, 7}},   {"u", {4, 8}}};
  const ParticleTable memory = table_from_columns("arrays", columns);
  EXPECT_EQ(memory.file, "arrays");
  EXPECT_EQ(memory.format, SnapshotFormat::columns);
  EXPECT_EQ(memory.dim, file.dim);
  EXPECT_EQ(memory.x, file.x);
  EXPECT_EQ(memory.v, file.v);
  EXPECT_EQ(memory.m, file.m);
  EXPECT_EQ(memory.rho, file.rho);
  EXPECT_EQ(memory.u, file.u);
  EXPECT_TRUE(memory.p.empty() && memory.h.empty());
  auto refused = [&](std::map<std::string, std::vector<double>> c, const std::string& words) {
    try {
      (void)table_from_columns("arrays", c);
      ADD_FAILURE() << "accepted; expected '" << words << "'";
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  auto without = [&](const std::string& key) {
    auto c = columns;
    c.erase(key);
    return c;
  };
  auto with = [&](const std::string& key, std::vector<double> values) {
    auto c = columns;
    c[key] = std::move(values);
    return c;
  };
  refused(without("vy"), "arrays: a 2D file needs column vy");
  refused(without("x"), "arrays: the columns need x (1D), x, y (2D) or x, y, z (3D)");
  refused(with("vz", {0, 0}), "arrays: column vz without a coordinate z");
  refused(with("rho", {3}), "arrays: column rho has 1 values, column m 2 (one per particle)");
  refused(with("T", {1, 2}), "arrays: column 'T' is not one of x, y, z, vx");
  std::map<std::string, std::vector<double>> empty = {{"x", {}}, {"vx", {}}};
  refused(empty, "arrays: the columns hold no particle");
}

}  // namespace
}  // namespace shockbench::verification
