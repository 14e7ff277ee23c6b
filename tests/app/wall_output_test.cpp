// The walls in the 3-D output (output.walls): every wall and roller as a triangle mesh in each snapshot of
// run.h5 and as a time series of surfaces in run.xdmf, moved with the wall, so ParaView shows the machine in
// the soil. Held to the wall's own motion: a kinematic roller's points are its first snapshot's, turned and
// carried exactly as its velocity and spin say.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dem/io/hdf5_run_reader.h"
#include "tests/app/reduced_seedbed_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;

const dem::io::WallSurface& wall_named(const dem::io::ParticleSnapshot& s, const std::string& name) {
  for (const auto& w : s.walls)
    if (w.name == name) return w;
  ADD_FAILURE() << "no wall '" << name << "' in the snapshot at t = " << s.time_s;
  static const dem::io::WallSurface none;
  return none;
}

dem::Vec3 centroid(const std::vector<double>& p) {
  dem::Vec3 c = dem::Vec3::Zero();
  for (std::size_t v = 0; v < p.size() / 3; ++v) c += dem::Vec3(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
  return c / static_cast<double>(p.size() / 3);
}

// scenes/examples/roller_over_bed.yaml: a cylinder of 65 mm radius starts at t = 0.35 s rolling along +x at
// 0.47 m/s, turning at 7.23 rad/s about +y.
TEST(WallOutput, AKinematicRollersSurfaceIsCarriedAndTurnedAsItsMotionSays) {
  ScratchDir dir;
  const std::string scene = std::string(ROLLSIM_SOURCE_DIR) + "/scenes/examples/roller_over_bed.yaml";
  const CliResult r = run_rollsim({"run", scene, "-o", "out", "--set", "time.duration_s=0.45", "--set",
                                   "output.snapshot_interval_s=0.05"},
                                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path h5 = dir / "out" / "run.h5";
  const std::size_t n = dem::io::snapshot_count(h5);
  ASSERT_GE(n, 9u);
  const auto first = dem::io::read_particle_snapshot(h5, 0);
  ASSERT_EQ(first.walls.size(), 5u);  // floor, two sides, the end wall and the roller
  const auto& roller0 = wall_named(first, "roller");
  EXPECT_GT(roller0.triangles.size() / 3, 100u);
  const dem::Vec3 c0 = centroid(roller0.points_m);
  EXPECT_NEAR((c0 - dem::Vec3(-0.08, 0.05, 0.0905)).norm(), 0.0, 1e-12);  // the cylinder's centre
  for (std::size_t k = 1; k < n; ++k) {
    const auto s = dem::io::read_particle_snapshot(h5, k);
    const auto& roller = wall_named(s, "roller");
    ASSERT_EQ(roller.triangles, roller0.triangles);
    const double moving_s = std::max(0.0, s.time_s - 0.35);
    const dem::Vec3 c = centroid(roller.points_m);
    EXPECT_NEAR(c.x() - c0.x(), 0.47 * moving_s, 1e-9) << "t = " << s.time_s;
    EXPECT_NEAR(c.y() - c0.y(), 0.0, 1e-12);
    EXPECT_NEAR(c.z() - c0.z(), 0.0, 1e-12);
    const Eigen::AngleAxisd turn(7.23 * moving_s, dem::Vec3::UnitY());
    double worst = 0.0;
    for (std::size_t v = 0; v < roller.points_m.size() / 3; ++v) {
      const dem::Vec3 p0(roller0.points_m[3 * v], roller0.points_m[3 * v + 1], roller0.points_m[3 * v + 2]);
      const dem::Vec3 p(roller.points_m[3 * v], roller.points_m[3 * v + 1], roller.points_m[3 * v + 2]);
      worst = std::max(worst, (p - c - turn * (p0 - c0)).norm());
    }
    EXPECT_LT(worst, 1e-9) << "t = " << s.time_s;
    EXPECT_EQ(wall_named(s, "floor").points_m, wall_named(first, "floor").points_m);  // a fixed wall stays
  }
  std::ifstream in(dir / "out" / "run.xdmf");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* wall : {"end_wall", "floor", "roller", "side_far", "side_near"})
    EXPECT_NE(xml.find(std::string("<Grid Name=\"wall_") + wall + "\""), std::string::npos) << wall;

  // h5py, as docs/output-format.md reads the file: the same snapshots and the roller's mesh in each
  const auto last = dem::io::read_particle_snapshot(h5, n - 1);
  const auto& last_roller = wall_named(last, "roller");
  expect_h5py_prints(dir.path(),
                     "import sys, h5py\n"
                     "with h5py.File(sys.argv[1], 'r') as f:\n"
                     "    snaps = sorted(f['snapshots'], key=int)\n"
                     "    last = f['snapshots'][snaps[-1]]\n"
                     "    roller = last['walls/roller']\n"
                     "    print('snapshots', len(snaps), 'particles', last['position'].shape[0],\n"
                     "          'walls', len(last['walls']), 'roller', *roller['points'].shape,\n"
                     "          *roller['triangles'].shape, 'end')\n",
                     "out/run.h5",
                     "snapshots " + std::to_string(n) + " particles " + std::to_string(last.count) + " walls 5 roller " +
                         std::to_string(last_roller.points_m.size() / 3) + " 3 " +
                         std::to_string(last_roller.triangles.size() / 3) + " 3 end");

  // output.walls: false leaves them out
  const CliResult off = run_rollsim({"run", scene, "-o", "off", "--set", "time.duration_s=0.01", "--set",
                                     "output.walls=false"},
                                    dir.path());
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_TRUE(dem::io::read_particle_snapshot(dir / "off" / "run.h5", 0).walls.empty());
}

// The machine's rollers are walls of the pass's DEM: they are in the pass's snapshots, by their machine-file
// names, beside the scene's own walls; where ParaView's pvpython is installed, its Xdmf3 reader opens the file
// with one block for the particles and one per wall.
TEST(WallOutput, TheMachinesRollersAreInThePassSnapshotsAndParaViewReadsThem) {
  ScratchDir dir;
  write_text(dir / "scene.yaml", reduced_seedbed_scene());
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path h5 = dir / "out" / "run.h5";
  const std::size_t n = dem::io::snapshot_count(h5);
  const auto bed = dem::io::read_particle_snapshot(h5, 0);
  const auto last = dem::io::read_particle_snapshot(h5, n - 1);
  EXPECT_EQ(bed.walls.size(), 5u);   // the bed's stage: the scene's walls only
  ASSERT_EQ(last.walls.size(), 7u);  // the pass: and the two rollers
  const auto& cone = wall_named(last, "forming_cone_roller");
  const auto& press = wall_named(last, "pressure_roller");
  EXPECT_GT(cone.triangles.size(), 0u);
  EXPECT_GT(press.triangles.size(), 0u);
  // the pressure roller (an 80 mm slice) spans the slice's width, centred in it, within a millimetre
  double y_lo = 1e9, y_hi = -1e9;
  for (std::size_t v = 1; v < press.points_m.size(); v += 3) {
    y_lo = std::min(y_lo, press.points_m[v]);
    y_hi = std::max(y_hi, press.points_m[v]);
  }
  EXPECT_NEAR(y_hi - y_lo, 0.08, 0.001);

  if (std::system("command -v pvpython > /dev/null 2>&1") != 0) GTEST_SKIP() << "no pvpython (paraview) installed";
  write_text(dir / "read.py",
             "import sys\n"
             "from paraview.simple import Xdmf3ReaderS, servermanager\n"
             "r = Xdmf3ReaderS(FileName=[sys.argv[1]])\n"
             "r.UpdatePipeline(time=r.TimestepValues[-1])\n"
             "d = servermanager.Fetch(r)\n"
             "it = d.NewIterator(); it.InitTraversal(); cells = []\n"
             "while not it.IsDoneWithTraversal():\n"
             "    cells.append(it.GetCurrentDataObject().GetNumberOfCells()); it.GoToNextItem()\n"
             "print('blocks', len(cells), 'cells', ' '.join(map(str, cells)))\n");
  const std::string command = "cd " + shell_quoted(dir.path().string()) + " && pvpython read.py out/run.xdmf > pv.txt 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << read_text(dir / "pv.txt");
  // 8 blocks, the particles' first with one cell per particle (their Polyvertex connectivity is in the file)
  EXPECT_NE(read_text(dir / "pv.txt").find("blocks 8 cells " + std::to_string(last.count) + " "), std::string::npos)
      << read_text(dir / "pv.txt");
}

}  // namespace
}  // namespace rollsim::test
