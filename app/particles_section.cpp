#include "app/particles_section.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "app/scene_key_checks.h"

namespace rollsim::app {

namespace {

using dem::Vec3;

dem::FillRegion read_fill_region(const YamlSection& fill) {
  const YamlSection region = fill.section("region");
  if (!region.has("type")) expect_keys(region, {"lo_m", "lo", "hi_m", "hi", "radius_m"});
  dem::FillRegion out;
  out.kind = region.required_enum<dem::FillRegion::Kind>(
      "type", {{"box", dem::FillRegion::Kind::Box}, {"cylinder", dem::FillRegion::Kind::Cylinder}});
  if (out.kind == dem::FillRegion::Kind::Box)
    expect_keys(region, {"type", "lo_m", "lo", "hi_m", "hi"});
  else
    expect_keys(region, {"type", "lo_m", "lo", "hi_m", "hi", "radius_m"});
  const std::string_view lo = region.spelling("lo_m", "lo"), hi = region.spelling("hi_m", "hi");
  out.lo = region.required<Vec3>(lo);
  out.hi = region.required<Vec3>(hi);
  if (out.kind == dem::FillRegion::Kind::Box) {
    if ((out.hi.array() <= out.lo.array()).any()) region.fail(hi, "must be above lo_m in x, y and z");
  } else {
    // lo_m and hi_m are the centres of the bottom and top faces: the axis is vertical.
    if (out.lo.x() != out.hi.x() || out.lo.y() != out.hi.y())
      region.fail(hi, "a cylinder region's axis is vertical: lo_m and hi_m (its bottom and top centres) must share x and y");
    if (!(out.hi.z() > out.lo.z())) region.fail(hi, "must be above lo_m in z");
    out.cylinder_radius_m = region.required<double>("radius_m", Range::positive());
  }
  return out;
}

FillSourceSpec read_fill(const YamlSection& fill, std::uint64_t default_seed) {
  expect_keys(fill, {"region", "sizes", "fractions", "count", "solid_fraction", "material", "min_gap_m", "seed"});
  FillSourceSpec spec;
  dem::FillRequest& q = spec.request;
  q.region = read_fill_region(fill);
  spec.region_at = SceneKey(fill, "region");
  const auto sizes = fill.section_list("sizes");
  if (sizes.empty()) fill.fail("sizes", "needs at least one size class");
  double fraction_sum = 0.0;
  for (const YamlSection& size : sizes) {
    expect_keys(size, {"diameter_m", "radius_m", "fraction"});
    dem::SizeClass c;
    c.radius_m = one_of(size, "diameter_m", "radius_m") ? 0.5 * size.required<double>("diameter_m", Range::positive())
                                                         : size.required<double>("radius_m", Range::positive());
    c.fraction = size.optional<double>("fraction", 1.0, Range::non_negative());
    fraction_sum += c.fraction;
    q.sizes.push_back(c);
  }
  if (!(fraction_sum > 0)) fill.fail("sizes", "the fractions sum to zero");
  q.by_volume = fill.optional_enum("fractions", false, {{"number", false}, {"volume", true}});
  spec.amount_at = SceneKey(fill, one_of(fill, "count", "solid_fraction") ? "count" : "solid_fraction");
  if (fill.has("count"))
    q.count = fill.required<std::int64_t>("count", Range::positive());
  else
    q.solid_fraction = fill.required<double>("solid_fraction", Range::open(0.0, 0.74));
  q.min_gap_m = fill.optional<double>("min_gap_m", 0.0, Range::non_negative());
  q.seed = static_cast<std::uint64_t>(
      fill.optional<std::int64_t>("seed", static_cast<std::int64_t>(default_seed), Range::non_negative()));
  spec.material = fill.required<std::string>("material");
  spec.material_at = SceneKey(fill, "material");
  return spec;
}

// A source that is a file of particles of one material (lammps_data, state_file).
template <class FileSourceSpec>
FileSourceSpec read_file_source(const YamlSection& source) {
  expect_keys(source, {"file", "material"});
  FileSourceSpec spec;
  spec.file = source.required_file("file");
  spec.file_at = SceneKey(source, "file");
  spec.material = source.required<std::string>("material");
  spec.material_at = SceneKey(source, "material");
  return spec;
}

// A clod volume: {shape: sphere, diameter_m}, {shape: ellipsoid, diameters_m: [x, y, z]} or
// {shape: mesh, file, scale}.
dem::ClodShape read_clod_shape(const YamlSection& clod) {
  enum class Type { sphere, ellipsoid, mesh };
  if (!clod.has("shape")) expect_keys(clod, {"diameter_m", "diameters_m", "file", "scale"});
  const Type type = clod.required_enum<Type>(
      "shape", {{"sphere", Type::sphere}, {"ellipsoid", Type::ellipsoid}, {"mesh", Type::mesh}});
  switch (type) {
    case Type::sphere:
      expect_keys(clod, {"shape", "diameter_m"});
      return dem::ClodShape::sphere(clod.required<double>("diameter_m", Range::positive()));
    case Type::ellipsoid:
      expect_keys(clod, {"shape", "diameters_m"});
      return dem::ClodShape::ellipsoid(0.5 * clod.required<Vec3>("diameters_m", Range::positive()));
    case Type::mesh: {
      expect_keys(clod, {"shape", "file", "scale"});
      const auto file = clod.required_file("file");
      return dem::ClodShape::mesh(file, clod.optional<double>("scale", 1.0, Range::positive()));
    }
  }
  clod.fail("shape", "unknown clod shape");
}

SoilBedSourceSpec read_soil_bed(const YamlSection& bed, std::uint64_t default_seed) {
  expect_keys(bed, {"size_table", "classes", "bin_m", "material", "seed", "bed_solid_fraction",
                    "loose_solid_fraction", "clod_kind", "templates_per_class", "sphere_diameter_m", "template_seed",
                    "template_cache_dir", "template_library_dir", "one_clod", "one_clod_face"});
  SoilBedSourceSpec spec;
  dem::SoilBedRequest& q = spec.request;
  spec.size_table = bed.required_file("size_table");
  spec.table_at = SceneKey(bed, "size_table");
  q.packing.sphere_radius_m = 0.5 * bed.optional<double>("sphere_diameter_m", 0.010, Range::positive());
  q.one_clod = bed.optional<bool>("one_clod", false);
  if (bed.has("one_clod_face") && !q.one_clod) bed.fail("one_clod_face", "only with one_clod: true");
  q.one_clod_on_flattest_face =
      bed.optional_enum("one_clod_face", false, {{"random", false}, {"flattest", true}});
  const auto classes = bed.section_list("classes");
  if (q.one_clod) {
    // the bin follows the clod (one key, the clod's size, selects the test): its largest diameter plus 50 mm
    // across, as deep as the clod; the bed is that one clod
    for (const char* key : {"bin_m", "bed_solid_fraction"})
      if (bed.has(key)) bed.fail(key, "is set by one_clod from the clod's size: leave it out, or set one_clod: false");
    if (classes.size() != 1 || classes[0].has("fines"))
      bed.fail("one_clod", "needs exactly one size class, and it must be a clod (classes has " +
                               std::to_string(classes.size()) + ")");
    const YamlSection clod = classes[0].section("clod");
    const dem::ClodShape shape = read_clod_shape(clod);
    if (shape.kind == dem::ClodShape::Kind::Mesh)
      clod.fail("shape", "one_clod sizes the bin from a sphere's or an ellipsoid's diameters: give bin_m and "
                         "bed_solid_fraction for a mesh clod, with one_clod: false");
    const double extent = 2 * shape.semi_axes_m.maxCoeff();
    q.bin_m = Vec3(extent + 0.05, extent + 0.05, extent);
  } else {
    q.bin_m = bed.required<Vec3>("bin_m", Range::positive());
  }
  spec.bin_at = SceneKey(bed, q.one_clod ? "one_clod" : "bin_m");
  const double smallest_side = std::min(q.bin_m.x(), q.bin_m.y());
  if (!(q.bin_m.minCoeff() > 4 * q.packing.sphere_radius_m))
    bed.fail(q.one_clod ? "one_clod" : "bin_m", "each side of the bin must be more than two sphere diameters (" +
                                                    std::to_string(4 * q.packing.sphere_radius_m) + " m)");
  spec.classes_at = SceneKey(bed, "classes");
  std::set<std::string> labels;
  for (const YamlSection& item : classes) {
    expect_keys(item, {"size_class", "clod", "fines"});
    SoilBedClassSpec c;
    c.size_class = item.required<std::string>("size_class");
    c.at = SceneKey(item, "size_class");
    if (!labels.insert(c.size_class).second) item.fail("size_class", "size class '" + c.size_class + "' is given twice");
    if (exactly_one(item, {"clod", "fines"}) == "fines") {
      if (!item.required<bool>("fines")) item.fail("fines", "write 'fines: true', or give the class a 'clod'");
    } else {
      const YamlSection clod = item.section("clod");
      c.clod = read_clod_shape(clod);
      // a clod must fit in the bin (with room to turn): its largest diameter below the bin's width and length
      if (c.clod->kind != dem::ClodShape::Kind::Mesh && !(2 * c.clod->semi_axes_m.maxCoeff() < smallest_side))
        clod.fail(c.clod->kind == dem::ClodShape::Kind::Sphere ? "diameter_m" : "diameters_m",
                  "a clod must be smaller than the bin's length and width (" + std::to_string(smallest_side) + " m)");
    }
    spec.classes.push_back(std::move(c));
  }
  if (spec.classes.empty()) bed.fail("classes", "needs the size classes of the table (a clod or fines each)");
  q.bed_solid_fraction = bed.optional<double>("bed_solid_fraction", q.bed_solid_fraction, Range::open(0.0, 0.74));
  // random sequential addition jams near 0.38 for equal spheres: the loose bed must stay well below
  q.loose_solid_fraction = bed.optional<double>("loose_solid_fraction", q.loose_solid_fraction, Range::open_closed(0.0, 0.35));
  spec.loose_at = SceneKey(bed, "loose_solid_fraction");
  q.clod_kind = bed.optional_enum("clod_kind", dem::ClodKind::Bonded,
                                  {{"bonded", dem::ClodKind::Bonded}, {"rigid", dem::ClodKind::Rigid}});
  spec.kind_at = SceneKey(bed, "clod_kind");
  q.templates_per_class = bed.optional<int>("templates_per_class", q.templates_per_class, Range::closed(1, 16));
  q.packing.seed = static_cast<std::uint64_t>(bed.optional<std::int64_t>("template_seed", 1, Range::non_negative()));
  q.seed = static_cast<std::uint64_t>(
      bed.optional<std::int64_t>("seed", static_cast<std::int64_t>(default_seed), Range::non_negative()));
  spec.material = bed.required<std::string>("material");
  spec.material_at = SceneKey(bed, "material");
  spec.template_cache_dir = bed.optional_folder("template_cache_dir");
  // a library is read, never made: one that is not there is a misspelt path, not an empty library
  spec.template_library_dir = bed.optional_folder("template_library_dir");
  if (!spec.template_library_dir.empty() && !std::filesystem::is_directory(spec.template_library_dir))
    bed.fail("template_library_dir", "folder not found: " + spec.template_library_dir.string());
  return spec;
}

}  // namespace

std::vector<ParticleSourceSpec> read_particles(const YamlSection& root, std::uint64_t seed) {
  const auto items = root.section_list("particles");
  if (items.empty())
    root.fail("particles", "needs at least one particle source (fill, lammps_data, soil_bed or state_file)");
  std::vector<ParticleSourceSpec> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlSection& item = items[i];
    expect_keys(item, {"fill", "lammps_data", "soil_bed", "state_file"});
    const std::string_view kind = exactly_one(item, {"fill", "lammps_data", "soil_bed", "state_file"});
    // a bed brings bonds and clumps that hold particle indices: it comes first, the others are added after it
    if ((kind == "soil_bed" || kind == "state_file") && i > 0)
      item.fail(kind, "a " + std::string(kind) + " source must be the first particle source");
    if (kind == "fill")
      out.emplace_back(read_fill(item.section("fill"), seed + i));  // each fill its own default seed
    else if (kind == "lammps_data")
      out.emplace_back(read_file_source<LammpsSourceSpec>(item.section("lammps_data")));
    else if (kind == "soil_bed")
      out.emplace_back(read_soil_bed(item.section("soil_bed"), seed + i));
    else
      out.emplace_back(read_file_source<StateFileSourceSpec>(item.section("state_file")));
  }
  return out;
}

}  // namespace rollsim::app
