#include "dem/io/xdmf_writer.h"

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "dem/io/hdf5_run_reader.h"
#include "dem/io/hdf5_run_writer.h"
#include "tests/support/particle_snapshot_fixture.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::dem::io {
namespace {

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Element names in document order, checking that every start tag has its end tag. Enough XML for
// the files this writer makes (no CDATA, no comments).
std::vector<std::string> balanced_elements(const std::string& xml) {
  std::vector<std::string> open, seen;
  for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1)) {
    const std::size_t end = xml.find('>', i);
    EXPECT_NE(end, std::string::npos);
    const std::string tag = xml.substr(i + 1, end - i - 1);
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      EXPECT_FALSE(open.empty());
      EXPECT_EQ(open.back(), tag.substr(1));
      open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" />"));
    seen.push_back(name);
    if (tag.back() != '/') open.push_back(name);
  }
  EXPECT_TRUE(open.empty());
  return seen;
}

XdmfDataItem item(std::string path, std::size_t rows, int components, XdmfNumberType type, int precision) {
  return {std::move(path), rows, components, type, precision};
}

TEST(XdmfWriter, DocumentIsATemporalCollectionOfPolyvertexGrids) {
  std::vector<XdmfGrid> grids(2);
  grids[0].name = "snapshot_000000";
  grids[0].time_s = 0.1;  // not exactly representable: must be written with all its digits
  grids[0].geometry = item("/snapshots/000000/position", 4, 3, XdmfNumberType::Float, 8);
  grids[0].attributes.push_back({"velocity", item("/snapshots/000000/velocity", 4, 3, XdmfNumberType::Float, 8)});
  grids[0].attributes.push_back({"material", item("/snapshots/000000/material", 4, 1, XdmfNumberType::Int, 4)});
  grids[1].name = "snapshot_000001";
  grids[1].time_s = 2.5;
  grids[1].geometry = item("/snapshots/000001/position", 6, 3, XdmfNumberType::Float, 8);

  const std::string xml = xdmf_document("a&b.h5", grids);
  const auto elements = balanced_elements(xml);
  EXPECT_EQ(elements, (std::vector<std::string>{"Xdmf", "Domain", "Grid", "Grid", "Time", "Topology", "Geometry",
                                                "DataItem", "Attribute", "DataItem", "Attribute", "DataItem", "Grid",
                                                "Time", "Topology", "Geometry", "DataItem"}));
  EXPECT_NE(xml.find("<Xdmf Version=\"3.0\">"), std::string::npos);
  EXPECT_NE(xml.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xml.find("<Time Value=\"0.10000000000000001\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"6\" NodesPerElement=\"1\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("<Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(xml.find("<Attribute Name=\"material\" AttributeType=\"Scalar\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(xml.find("<DataItem Dimensions=\"4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
                     "a&amp;b.h5:/snapshots/000000/material</DataItem>"),
            std::string::npos)
      << xml;
}

TEST(XdmfWriter, FileIsReplacedWholeAndNoTemporaryIsLeft) {
  test::ScratchDir dir;
  const auto file = dir / "run.xdmf";
  std::ofstream(file) << "old";
  write_xdmf_file(file, "run.h5", {});
  EXPECT_NE(read_text(file).find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator{}), 1);
  EXPECT_THROW(write_xdmf_file(dir / "missing" / "run.xdmf", "run.h5", {}), OutputError);
  EXPECT_EQ(xdmf_path_for("out/run.h5"), std::filesystem::path("out/run.xdmf"));
}

// The sidecar of a real run: every DataItem names a dataset of run.h5 with the shape and number
// type it declares, so ParaView reads what the XDMF promises.
TEST(XdmfWriter, SidecarOfARunReferencesDatasetsWithTheirShapes) {
  test::ScratchDir dir;
  const auto h5_file = dir / "run.h5";
  const test::SnapshotArrays a(7, 0), b(11, 1);
  {
    Hdf5RunWriterOptions options;
    options.xdmf_min_interval_s = 3600;  // only the first snapshot's and close()'s rewrites
    Hdf5RunWriter writer(h5_file, {"scene", "v", 1, {}}, options);
    writer.append_particle_snapshot(a.view(0.0, 0));
    writer.append_particle_snapshot(b.view(0.5, 50));
    const std::string before_close = read_text(writer.xdmf_file());
    EXPECT_NE(before_close.find("snapshot_000000"), std::string::npos);
    EXPECT_EQ(before_close.find("snapshot_000001"), std::string::npos) << "throttled rewrite happened";
    writer.close();
  }
  const auto xdmf_file = dir / "run.xdmf";
  const std::string xml = read_text(xdmf_file);
  balanced_elements(xml);

  const std::regex grid_re("<Grid Name=\"(snapshot_\\d+)\" GridType=\"Uniform\">\\s*<Time Value=\"([^\"]+)\"/>");
  std::vector<std::string> grid_names, times;
  for (std::sregex_iterator it(xml.begin(), xml.end(), grid_re), end; it != end; ++it) {
    grid_names.push_back((*it)[1]);
    times.push_back((*it)[2]);
  }
  EXPECT_EQ(grid_names, (std::vector<std::string>{"snapshot_000000", "snapshot_000001"}));
  EXPECT_EQ(times, (std::vector<std::string>{"0", "0.5"}));

  const std::regex item_re(
      "<DataItem Dimensions=\"(\\d+)( 3)?\" NumberType=\"(Float|Int)\" Precision=\"(\\d)\" Format=\"HDF\">run\\.h5:([^<]+)</DataItem>");
  auto h5 = std::make_unique<H5::H5File>(h5_file.string(), H5F_ACC_RDONLY);
  int items = 0, vectors = 0;
  for (std::sregex_iterator it(xml.begin(), xml.end(), item_re), end; it != end; ++it, ++items) {
    const std::string path = (*it)[5];
    SCOPED_TRACE(path);
    H5::DataSet dataset = h5->openDataSet(path);
    H5::DataSpace space = dataset.getSpace();
    hsize_t dims[2] = {0, 0};
    const int rank = space.getSimpleExtentDims(dims);
    EXPECT_EQ(dims[0], std::stoul((*it)[1]));
    EXPECT_EQ(rank, (*it)[2].matched ? 2 : 1);
    if (rank == 2) {
      EXPECT_EQ(dims[1], 3u);
      ++vectors;
    }
    const H5::DataType type = dataset.getDataType();
    EXPECT_EQ(type.getClass() == H5T_FLOAT, (*it)[3] == "Float");
    EXPECT_EQ(type.getSize(), std::stoul((*it)[4]));
  }
  // Per grid: position, velocity, angular_velocity, force, radius, id, material, body, 2 extras.
  EXPECT_EQ(items, 20);
  EXPECT_EQ(vectors, 10);  // position, velocity, angular_velocity, force, stress
  EXPECT_NE(xml.find("<Attribute Name=\"stress\" AttributeType=\"Vector\""), std::string::npos);
  EXPECT_NE(xml.find("<Attribute Name=\"id\" AttributeType=\"Scalar\""), std::string::npos);
  EXPECT_NE(xml.find("NumberOfElements=\"11\""), std::string::npos);

  h5.reset();

  // Rebuilding the sidecar from the HDF5 file alone gives the same document.
  std::filesystem::remove(xdmf_file);
  EXPECT_EQ(rewrite_xdmf_for_run(h5_file), 2u);
  EXPECT_EQ(read_text(xdmf_file), xml);
}

}  // namespace
}  // namespace rollsim::dem::io
