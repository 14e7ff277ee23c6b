// The bonds in the 3-D output (output.bonds): each bond of a clod as the segment between the two spheres it joins,
// with its forces, in every snapshot of run.h5 and as the time series "bonds" of run.xdmf.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "dem/io/hdf5_run_reader.h"
#include "tests/app/one_clod_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;

TEST(BondOutput, EveryBondIsASegmentBetweenTheSpheresItJoinsWithItsForces) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  OneClodScene scene;
  scene.time = "{step_s: auto, safety_fraction: 0.1, duration_s: 0.02}";
  std::string text = scene.text();
  text = text.substr(0, text.find("measure:")) + "output: {snapshot_interval_s: 0.01}\n";  // the clod at rest only
  write_text(dir / "scene.yaml", text);
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out", "--set", "output.bonds=true"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path h5 = dir / "out" / "run.h5";
  const std::size_t n = dem::io::snapshot_count(h5);
  ASSERT_GE(n, 3u);
  const auto last = dem::io::read_particle_snapshot(h5, n - 1);
  ASSERT_TRUE(last.bonds.has_value());
  const auto& bonds = *last.bonds;
  const std::size_t count = bonds.ends.size() / 2;
  EXPECT_GT(count, 59u) << "a 50 mm clod of 59 spheres has more bonds than spheres";
  ASSERT_EQ(bonds.normal_force_N.size(), count);
  ASSERT_EQ(bonds.shear_force_N.size(), count);
  for (std::size_t b = 0; b < count; ++b) {
    const auto i = static_cast<std::size_t>(bonds.ends[2 * b]), j = static_cast<std::size_t>(bonds.ends[2 * b + 1]);
    ASSERT_LT(i, last.count);
    ASSERT_LT(j, last.count);
    // formed where the contact radii, enlarged by bond_contact_radius_factor 1.2, overlapped; the clod at rest
    // has not been pulled apart since
    EXPECT_LE((last.position(i) - last.position(j)).norm(), 1.2 * (last.radius_m[i] + last.radius_m[j]) + 1e-4);
    EXPECT_TRUE(std::isfinite(bonds.normal_force_N[b]));
    EXPECT_GE(bonds.shear_force_N[b], 0.0);
  }
  // a clod resting on a plate carries its weight through its bonds: some are loaded
  double largest = 0.0;
  for (double f : bonds.normal_force_N) largest = std::max(largest, std::abs(f));
  EXPECT_GT(largest, 1e-6);

  std::ifstream in(dir / "out" / "run.xdmf");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(xml.find("<Grid Name=\"bonds\" GridType=\"Collection\" CollectionType=\"Temporal\">"), std::string::npos);
  EXPECT_NE(xml.find("TopologyType=\"Polyline\" NumberOfElements=\"" + std::to_string(count) + "\" NodesPerElement=\"2\""),
            std::string::npos);
  EXPECT_NE(xml.find("<Attribute Name=\"normal_force_N\" AttributeType=\"Scalar\" Center=\"Cell\">"), std::string::npos);

  // h5py reads the same segments
  expect_h5py_prints(dir.path(),
                     "import sys, h5py\n"
                     "with h5py.File(sys.argv[1], 'r') as f:\n"
                     "    snaps = sorted(f['snapshots'], key=int)\n"
                     "    b = f['snapshots'][snaps[-1]]['bonds']\n"
                     "    print('bonds', *b['ends'].shape, b['normal_force_N'].shape[0], b['shear_force_N'].shape[0],\n"
                     "          'largest %.6e' % abs(b['normal_force_N'][()]).max(), 'end')\n",
                     "out/run.h5", fmt::format("bonds {} 2 {} {} largest {:.6e} end", count, count, count, largest));

  // off by default
  const CliResult off = run_rollsim({"run", "scene.yaml", "-o", "off"}, dir.path());
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_FALSE(dem::io::read_particle_snapshot(dir / "off" / "run.h5", 0).bonds.has_value());
}

}  // namespace
}  // namespace rollsim::test
