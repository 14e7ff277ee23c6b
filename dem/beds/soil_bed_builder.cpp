#include "dem/beds/soil_bed_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>

#include "dem/neighbors/cell_grid.h"
#include "dem/energy.h"
#include "dem/beds/region_fill.h"
#include "dem/time_step.h"

namespace rollsim::dem {

namespace {

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// A uniformly distributed rotation (Shoemake 1992).
Quat random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(rng), u2 = 2 * std::numbers::pi * unit(rng), u3 = 2 * std::numbers::pi * unit(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quat(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)).normalized();
}

// Of `candidates` rotations drawn from rng, the one that brings the template's centre of mass (its spheres' volumes
// as weights) lowest over its lowest sphere bottom: the face a clod set down by hand comes to rest on.
Quat flattest_face_rotation(const ClodTemplate& t, int candidates, std::mt19937_64& rng) {
  Vec3 com = Vec3::Zero();
  double volume = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    const double v = sphere_volume(t.radii[k]);
    com += v * t.centres[k];
    volume += v;
  }
  com /= volume;
  Quat best = Quat::Identity();
  double best_height = std::numeric_limits<double>::infinity();
  for (int c = 0; c < candidates; ++c) {
    const Quat q = random_rotation(rng);
    double lowest = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < t.size(); ++k) lowest = std::min(lowest, (q * (t.centres[k] - com)).z() - t.radii[k]);
    if (-lowest < best_height) best_height = -lowest, best = q;
  }
  return best;
}

std::vector<const ClodTemplate*> templates_of(const SoilBedRequest& q, const ClodSizeClass& c, ClodTemplateCache& cache) {
  std::vector<const ClodTemplate*> out;
  for (int k = 0; k < std::max(1, q.templates_per_class); ++k) {
    ClodPackingOptions o = q.packing;
    o.seed = q.packing.seed + static_cast<std::uint64_t>(k);
    out.push_back(&cache.get(c.shape(), o));
  }
  return out;
}

}  // namespace

std::vector<ClodSizeClass> read_clod_size_distribution(const std::filesystem::path& csv,
                                                       const std::map<std::string, double>& diameter_of) {
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument("clod size distribution: cannot read " + csv.string());
  std::string line;
  std::getline(in, line);
  const auto header = split_csv(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::invalid_argument(csv.string() + ": no column '" + name + "'");
    return static_cast<size_t>(it - header.begin());
  };
  const size_t label_col = column("size_class_mm"), fraction_col = column("volume_fraction_pct");
  std::vector<ClodSizeClass> out;
  double sum = 0.0;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto cells = split_csv(line);
    if (cells.size() <= std::max(label_col, fraction_col))
      throw std::invalid_argument(fmt::format("{}:{}: too few columns", csv.string(), line_no));
    ClodSizeClass c;
    c.label = cells[label_col];
    const std::string& fraction = cells[fraction_col];
    std::size_t used = 0;
    double pct = -1.0;
    try {
      pct = std::stod(fraction, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != fraction.size() || !std::isfinite(pct) || pct < 0)
      throw std::invalid_argument(fmt::format("{}:{}: volume_fraction_pct must be a number >= 0, got '{}'",
                                              csv.string(), line_no, fraction));
    c.volume_fraction = pct / 100.0;
    const auto d = diameter_of.find(c.label);
    if (d == diameter_of.end())
      throw std::invalid_argument(fmt::format("{}:{}: no clod diameter given for size class '{}'", csv.string(),
                                              line_no, c.label));
    c.clod_diameter_m = d->second;
    sum += c.volume_fraction;
    out.push_back(c);
  }
  if (out.empty() || std::abs(sum - 1.0) > 0.01)
    throw std::invalid_argument(fmt::format("{}: volume fractions sum to {:.2f} %, not 100 %", csv.string(), 100 * sum));
  for (auto& c : out) c.volume_fraction /= sum;
  return out;
}

std::map<std::string, double> paper_clod_diameters() {
  return {{"<=10", 0.0}, {"10-29", 0.0}, {"30-69", 0.05}, {"70-109", 0.09}, {"110-150", 0.13}};
}

SoilBedPlan plan_soil_bed(const SoilBedRequest& q, ClodTemplateCache& cache) {
  if (q.classes.empty()) throw std::invalid_argument("soil bed: no size classes");
  if (q.one_clod && (q.classes.size() != 1 || !q.classes[0].is_clod()))
    throw std::invalid_argument("soil bed: one_clod needs a table of exactly one class, a clod");
  SoilBedPlan plan;
  plan.target_solid_volume_m3 = q.bin_m.prod() * q.bed_solid_fraction;
  const double v_sphere = sphere_volume(q.packing.sphere_radius_m);
  // per clod class: its templates, and the volume of n clods (place_soil_bed cycles through the templates)
  struct ClodClass {
    size_t index;
    std::vector<const ClodTemplate*> templates;
    double estimate;  // clods for the class's share of the target volume
  };
  std::vector<ClodClass> clod_classes;
  double fines_fraction = 0.0;
  for (size_t c = 0; c < q.classes.size(); ++c) {
    const ClodSizeClass& sc = q.classes[c];
    if (sc.is_clod()) {
      ClodClass cc{c, templates_of(q, sc, cache), 0.0};
      double v_mean = 0.0;
      for (const ClodTemplate* t : cc.templates) v_mean += t->solid_volume_m3() / static_cast<double>(cc.templates.size());
      cc.estimate = sc.volume_fraction * plan.target_solid_volume_m3 / v_mean;
      if (q.one_clod) {  // the sample: one clod, whatever the bin's volume would hold
        cc.estimate = 1.0;
        plan.target_solid_volume_m3 = v_mean;
      }
      clod_classes.push_back(cc);
    } else {
      fines_fraction += sc.volume_fraction;
    }
  }
  auto clods_volume = [](const ClodClass& cc, std::int64_t n) {
    double v = 0.0;
    for (std::int64_t k = 0; k < n; ++k) v += cc.templates[static_cast<size_t>(k) % cc.templates.size()]->solid_volume_m3();
    return v;
  };
  // Whole clods: each class rounds down or up, the combination with the smallest largest fraction error wins; the
  // fines then take their exact share of the total (to one sphere).
  auto evaluate = [&](const std::vector<int>& up, SoilBedPlan& out) {
    out.classes.assign(q.classes.size(), SoilBedClass{});
    double v_clods = 0.0;
    for (size_t k = 0; k < clod_classes.size(); ++k) {
      const ClodClass& cc = clod_classes[k];
      const auto n = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(cc.estimate)) + up[k]);
      SoilBedClass& o = out.classes[cc.index];
      o.clods = n;
      o.solid_volume_m3 = clods_volume(cc, n);
      for (std::int64_t j = 0; j < n; ++j)
        o.spheres += static_cast<std::int64_t>(cc.templates[static_cast<size_t>(j) % cc.templates.size()]->size());
      v_clods += o.solid_volume_m3;
    }
    const double v_total = clod_classes.empty() ? plan.target_solid_volume_m3 : v_clods / (1.0 - fines_fraction);
    out.solid_volume_m3 = 0.0;
    for (size_t c = 0; c < q.classes.size(); ++c) {
      SoilBedClass& o = out.classes[c];
      o.size_class = q.classes[c];
      if (!q.classes[c].is_clod()) {
        o.spheres = std::llround(q.classes[c].volume_fraction * v_total / v_sphere);
        o.solid_volume_m3 = static_cast<double>(o.spheres) * v_sphere;
      }
      out.solid_volume_m3 += o.solid_volume_m3;
    }
    double worst = 0.0;
    for (auto& o : out.classes) {
      o.achieved_fraction = out.solid_volume_m3 > 0 ? o.solid_volume_m3 / out.solid_volume_m3 : 0.0;
      worst = std::max(worst, std::abs(o.achieved_fraction - o.size_class.volume_fraction));
    }
    return worst;
  };
  if (q.one_clod) {  // exactly the estimate's one clod, no rounding to choose
    evaluate({0}, plan);
    return plan;
  }
  // every combination for up to 12 clod classes (a table has a handful), plain rounding beyond
  const size_t nc = clod_classes.size();
  const size_t combinations = nc <= 12 ? size_t{1} << nc : 1;
  double best = std::numeric_limits<double>::infinity();
  for (size_t mask = 0; mask < combinations; ++mask) {
    std::vector<int> up(nc);
    for (size_t k = 0; k < nc; ++k)
      up[k] = nc <= 12 ? static_cast<int>((mask >> k) & 1u)
                       : static_cast<int>(clod_classes[k].estimate - std::floor(clod_classes[k].estimate) >= 0.5);
    SoilBedPlan trial = plan;
    const double worst = evaluate(up, trial);
    if (worst < best) {
      best = worst;
      plan.classes = trial.classes;
      plan.solid_volume_m3 = trial.solid_volume_m3;
    }
  }
  return plan;
}

namespace {

// One class to place: its clods' templates (none for fines) and the radius of the spheres placed for it (a
// clod's bounding sphere, or the fines' own).
struct Placing {
  const SoilBedClass* cls;
  std::vector<const ClodTemplate*> templates;
  double radius;
};

// Random sequential addition of every class's spheres (largest first) into [0, L] x [0, W] x [0, height], no two
// closer than their radii plus a gap, none closer to the bin than its radius plus the gap. The cells are as wide
// as the largest pair can reach, so a small sphere is checked against every large one near it. Returns (class,
// centre) of each, or nothing when one does not fit within 2000 tries.
std::vector<std::pair<size_t, Vec3>> random_sequential_addition(const std::vector<Placing>& order,
                                                                const SoilBedRequest& q, double height,
                                                                std::mt19937_64& rng) {
  const double gap = 0.05 * q.packing.sphere_radius_m;
  double r_max = 0.0;
  for (const Placing& p : order) r_max = std::max(r_max, p.radius);
  const Vec3 hi(q.bin_m.x(), q.bin_m.y(), height);
  CellGrid grid(Vec3::Zero(), hi, 2 * r_max + gap);
  std::vector<std::vector<std::int32_t>> cells(static_cast<size_t>(grid.cell_count()));
  std::vector<std::pair<size_t, Vec3>> out;
  std::vector<double> radius_of;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (size_t k = 0; k < order.size(); ++k) {
    const double r = order[k].radius;
    const std::int64_t count = order[k].cls->clods > 0 ? order[k].cls->clods : order[k].cls->spheres;
    const double margin = r + gap;
    if ((hi.array() < 2 * margin).any()) return {};
    for (std::int64_t n = 0; n < count; ++n) {
      bool placed = false;
      for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) x[a] = margin + unit(rng) * (hi[a] - 2 * margin);
        const auto c = grid.coords(x);
        const auto& dims = grid.dims();
        bool free = true;
        for (int dz = -1; dz <= 1 && free; ++dz)
          for (int dy = -1; dy <= 1 && free; ++dy)
            for (int dx = -1; dx <= 1 && free; ++dx) {
              const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
              if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2]) continue;
              for (std::int32_t m : cells[static_cast<size_t>(grid.index({cx, cy, cz}))]) {
                const double need = r + radius_of[static_cast<size_t>(m)] + gap;
                if ((x - out[static_cast<size_t>(m)].second).squaredNorm() < need * need) {
                  free = false;
                  break;
                }
              }
            }
        if (!free) continue;
        cells[static_cast<size_t>(grid.index_of(x))].push_back(static_cast<std::int32_t>(out.size()));
        out.emplace_back(k, x);
        radius_of.push_back(r);
        placed = true;
      }
      if (!placed) return {};
    }
  }
  return out;
}

}  // namespace

State place_soil_bed(const SoilBedRequest& q, const SoilBedPlan& plan, ClodTemplateCache& cache, double* loose_height) {
  const double r = q.packing.sphere_radius_m;
  // the loose arrangement's height: the clods' bounding spheres and the fines at loose_solid_fraction
  double loose_volume = 0.0;
  std::vector<Placing> order;
  for (const SoilBedClass& c : plan.classes) {
    if (c.clods > 0) {
      Placing p{&c, templates_of(q, c.size_class, cache), 0.0};
      for (const ClodTemplate* t : p.templates) p.radius = std::max(p.radius, t->bounding_radius_m);
      loose_volume += static_cast<double>(c.clods) * sphere_volume(p.radius);
      order.push_back(p);
    } else if (c.spheres > 0) {
      order.push_back({&c, {}, r});
      loose_volume += static_cast<double>(c.spheres) * sphere_volume(r);
    }
  }
  std::stable_sort(order.begin(), order.end(), [](const Placing& a, const Placing& b) { return a.radius > b.radius; });
  double height = loose_volume / (q.loose_solid_fraction * q.bin_m.x() * q.bin_m.y());
  for (const Placing& p : order) height = std::max(height, 2.2 * p.radius);

  std::mt19937_64 rng(q.seed);
  for (int attempt = 0;; ++attempt) {
    const auto spots = random_sequential_addition(order, q, height, rng);
    if (spots.empty()) {  // too dense for random addition: a taller loose arrangement
      if (attempt >= 6) throw RegionFillError("soil bed: the loose bed does not fit; lower loose_solid_fraction");
      height *= 1.3;
      continue;
    }
    State state;
    std::int32_t body = 0;
    ParticleId id = 0;
    std::vector<std::int64_t> used(order.size(), 0);
    for (const auto& [k, centre] : spots) {
      const Placing& p = order[k];
      if (p.templates.empty()) {
        state.particles.add(id++, centre, r, q.density_kg_m3, q.material, -1);
        continue;
      }
      const ClodTemplate& t = *p.templates[static_cast<size_t>(used[k]++) % p.templates.size()];
      const Quat turn = q.one_clod && q.one_clod_on_flattest_face
                            ? flattest_face_rotation(t, SoilBedRequest::kFlattestFaceCandidates, rng)
                            : random_rotation(rng);
      add_clod(state, t, centre, turn, q.material, q.density_kg_m3, body++, id, q.clod_kind);
      id += static_cast<ParticleId>(t.size());
    }
    if (q.one_clod && state.particles.size() > 0) {
      // the sample lies on its plate, as the lab sets it down: lowered until its lowest sphere touches the floor,
      // rather than dropped from a random height (a stiff bonded clod dropped by a few millimetres hops on
      // the plate for seconds: its spheres' contact damping acts on their own mass, not the clod's)
      double lowest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < state.particles.size(); ++i)
        lowest = std::min(lowest, state.particles.position[i].z() - state.particles.radius[i]);
      for (auto& x : state.particles.position) x.z() -= lowest;
      for (auto& x : state.clumps.position) x.z() -= lowest;  // a rigid clod's centre with its members
    }
    if (loose_height) *loose_height = height;
    return state;
  }
}

Model soil_bed_model(Model base, const SoilBedRequest& q, const State& loose, double height, std::int32_t wall_material) {
  if (loose.particles.size() == 0) throw std::invalid_argument("soil bed: no particles to settle");
  const double L = q.bin_m.x(), W = q.bin_m.y();
  auto plane = [&](const char* name, const Vec3& point, const Vec3& normal) {
    Wall w;
    w.name = name;
    w.shape = geometry::InfinitePlane{point, normal};
    w.material = wall_material;
    base.walls.push_back(w);
  };
  plane("bin floor", Vec3::Zero(), Vec3::UnitZ());
  plane("bin x0", Vec3::Zero(), Vec3::UnitX());
  plane("bin x1", Vec3(L, 0, 0), -Vec3::UnitX());
  plane("bin y0", Vec3::Zero(), Vec3::UnitY());
  plane("bin y1", Vec3(0, W, 0), -Vec3::UnitY());
  base.gravity = Vec3(0, 0, -9.81);
  const double margin = 4 * q.packing.sphere_radius_m;
  base.domain_lo = Vec3(-margin, -margin, -margin);
  base.domain_hi = Vec3(L + margin, W + margin, height + margin);
  base.pair_constants.clear();
  if (!(base.time_step_s > 0)) {
    base.time_step_s = 1.0;  // finalize() wants one; the real one follows from the particles
    base.finalize();
    // 0.1 T_R, not the usual 0.2: in a bed of the paper's JKR soil, loose spheres held by several adhesive
    // contacts ring in rotation at 0.2 T_R (their angular velocity flips by tens of rad/s from step to step) and
    // the bed does not come to rest; at 0.1 T_R it settles (docs/clods.md)
    base.time_step_s = time_step_limits(base, loose.particles, 0.1).recommended_s;
  }
  base.finalize();
  return base;
}

SettleReport settle_soil_bed(Simulation& sim, double depth, double max_time_s, double kinetic_fraction) {
  double weight = 0.0;
  for (double m : sim.state().particles.mass) weight += m * sim.model().gravity.norm();
  const double limit = kinetic_fraction * weight * depth;
  const double t_end = sim.state().time_s + max_time_s;
  const auto chunk = std::max<std::int64_t>(1, static_cast<std::int64_t>(0.01 / sim.model().time_step_s));
  SettleReport rep;
  double ke = 0.0;
  while (sim.state().time_s < t_end) {
    sim.advance(chunk);
    ke = compute_energy(sim.model(), sim.state()).kinetic_J();  // (clump members counted as spheres: a bound)
    if (ke < limit) break;
  }
  rep.time_s = sim.state().time_s;
  rep.kinetic_energy_J = ke;
  rep.bonds = static_cast<std::int64_t>(sim.state().bonds.size());
  rep.broken_bonds = sim.state().bonds.broken_total;
  return rep;
}

SurfaceProfile surface_profile(const Particles& p, const Vec3& bin, double pitch) {
  SurfaceProfile s;
  s.pitch_m = pitch;
  s.nx = std::max(1, static_cast<int>(std::floor(bin.x() / pitch)));
  s.ny = std::max(1, static_cast<int>(std::floor(bin.y() / pitch)));
  s.height_m.assign(static_cast<size_t>(s.nx * s.ny), 0.0);
  const double x0 = 0.5 * (bin.x() - (s.nx - 1) * pitch), y0 = 0.5 * (bin.y() - (s.ny - 1) * pitch);
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& c = p.position[i];
    const double r = p.radius[i];
    const int ix0 = std::max(0, static_cast<int>(std::ceil((c.x() - r - x0) / pitch)));
    const int ix1 = std::min(s.nx - 1, static_cast<int>(std::floor((c.x() + r - x0) / pitch)));
    const int iy0 = std::max(0, static_cast<int>(std::ceil((c.y() - r - y0) / pitch)));
    const int iy1 = std::min(s.ny - 1, static_cast<int>(std::floor((c.y() + r - y0) / pitch)));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double dx = x0 + ix * pitch - c.x(), dy = y0 + iy * pitch - c.y();
        const double d2 = r * r - dx * dx - dy * dy;
        if (d2 < 0) continue;
        double& h = s.height_m[static_cast<size_t>(iy * s.nx + ix)];
        h = std::max(h, c.z() + std::sqrt(d2));
      }
  }
  double sum = 0.0;
  for (double h : s.height_m) sum += h;
  s.mean_height_m = sum / static_cast<double>(s.height_m.size());
  double sq = 0.0;
  for (double h : s.height_m) sq += (h - s.mean_height_m) * (h - s.mean_height_m);
  s.flatness_Sd_m = s.height_m.size() > 1 ? std::sqrt(sq / static_cast<double>(s.height_m.size() - 1)) : 0.0;
  return s;
}

}  // namespace rollsim::dem
