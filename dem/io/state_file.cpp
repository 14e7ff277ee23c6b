#include "dem/io/state_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <unordered_map>

#include "dem/io/hdf5_run_reader.h"
#include "dem/io/io_error.h"

namespace rollsim::dem::io {

namespace {

constexpr const char* kBonds = "state_bonds";
constexpr const char* kClumps = "state_clumps";
constexpr const char* kClumpMembers = "state_clump_members";
constexpr const char* kPairs = "state_pairs";
constexpr const char* kWallContacts = "state_wall_contacts";
constexpr const char* kWalls = "state_walls";

std::vector<std::string> names(std::initializer_list<const char*> list) { return {list.begin(), list.end()}; }

void put(std::vector<double>& row, const Vec3& v) { row.insert(row.end(), {v.x(), v.y(), v.z()}); }
Vec3 vec_at(const SeriesTable& t, size_t r, size_t c) { return {t.at(r, c), t.at(r, c + 1), t.at(r, c + 2)}; }

// One series, written row by row (nothing is written for no rows).
struct SeriesOut {
  Hdf5RunWriter& w;
  std::string name;
  std::vector<std::string> columns;
  void row(const std::vector<double>& values) { w.append_series_row(name, columns, values); }
};

std::string metadata_value(const RunMetadata& m, const std::string& key, const std::filesystem::path& file) {
  for (const auto& [k, v] : m.extra)
    if (k == key) return v;
  throw InputError(file, 0, "not a rollsim state file: no '" + key + "' in its metadata");
}

}  // namespace

void write_state_file(const std::filesystem::path& file, const State& s, RunMetadata metadata) {
  const Particles& p = s.particles;
  metadata.extra.emplace_back("time_s", fmt::format("{:.17g}", s.time_s));
  metadata.extra.emplace_back("step", std::to_string(s.step));
  metadata.extra.emplace_back("bonds_formed", s.bonds.formed ? "1" : "0");
  metadata.extra.emplace_back("bonds_broken_total", std::to_string(s.bonds.broken_total));
  if (metadata.version.empty()) metadata.version = "rollsim state 1";
  Hdf5RunWriterOptions options;
  options.write_xdmf = false;
  Hdf5RunWriter w(file, metadata, options);

  const size_t n = p.size();
  std::vector<double> clump(n);
  for (size_t i = 0; i < n; ++i) clump[i] = p.clump[i];
  const std::vector<ExtraParticleFieldView> extra = {
      {"torque", 3, flat_xyz(p.torque), "N m"},
      {"rolling_bound", 1, p.rolling_bound, "N m"},
      {"mass_kg", 1, p.mass, "kg"},
      {"inv_mass", 1, p.inv_mass, "1/kg"},
      {"inv_inertia", 1, p.inv_inertia, "1/(kg m^2)"},
      {"clump", 1, clump, ""}};
  ParticleSnapshotView v;
  v.time_s = s.time_s;
  v.step = s.step;
  v.count = n;
  v.position_m = flat_xyz(p.position);
  v.velocity_m_s = flat_xyz(p.velocity);
  v.angular_velocity_rad_s = flat_xyz(p.angular_velocity);
  v.force_N = flat_xyz(p.force);
  v.radius_m = p.radius;
  v.id = p.id;
  v.material = p.material;
  v.body = p.body;
  v.extra = extra;
  w.append_particle_snapshot(v);

  auto id = [&](size_t i) { return static_cast<double>(p.id[i]); };
  SeriesOut bonds{w, kBonds, names({"id_i", "id_j", "normal_force_N", "shear_force_x_N", "shear_force_y_N",
                                    "shear_force_z_N", "twist_moment_Nm", "bending_moment_x_Nm", "bending_moment_y_Nm",
                                    "bending_moment_z_Nm", "overburden_stress_Pa", "plastic_displacement_m"})};
  for (size_t b = 0; b < s.bonds.size(); ++b) {
    std::vector<double> row = {id(static_cast<size_t>(s.bonds.i[b])), id(static_cast<size_t>(s.bonds.j[b])),
                               s.bonds.normal_force[b]};
    put(row, s.bonds.shear_force[b]);
    row.push_back(s.bonds.twist_moment[b]);
    put(row, s.bonds.bending_moment[b]);
    row.push_back(s.bonds.overburden_stress_Pa[b]);
    row.push_back(s.bonds.plastic_displacement_m[b]);
    bonds.row(row);
  }

  const ClumpList& cl = s.clumps;
  SeriesOut clumps{w, kClumps,
                   names({"mass_kg", "inertia_1_kg_m2", "inertia_2_kg_m2", "inertia_3_kg_m2", "position_x_m",
                          "position_y_m", "position_z_m", "orientation_w", "orientation_x", "orientation_y",
                          "orientation_z", "velocity_x_m_s", "velocity_y_m_s", "velocity_z_m_s", "angular_momentum_x",
                          "angular_momentum_y", "angular_momentum_z", "force_x_N", "force_y_N", "force_z_N",
                          "torque_x_Nm", "torque_y_Nm", "torque_z_Nm", "body", "first_member", "member_count",
                          "rolling_bound_Nm"})};
  SeriesOut members{w, kClumpMembers, names({"id", "offset_x_m", "offset_y_m", "offset_z_m"})};
  for (size_t c = 0; c < cl.size(); ++c) {
    std::vector<double> row = {cl.mass[c]};
    put(row, cl.principal_inertia[c]);
    put(row, cl.position[c]);
    const Quat& q = cl.orientation[c];
    row.insert(row.end(), {q.w(), q.x(), q.y(), q.z()});
    put(row, cl.velocity[c]);
    put(row, cl.angular_momentum[c]);
    put(row, cl.force[c]);
    put(row, cl.torque[c]);
    row.insert(row.end(), {static_cast<double>(cl.body[c]), static_cast<double>(cl.member_start[c]),
                           static_cast<double>(cl.member_start[c + 1] - cl.member_start[c])});
    row.push_back(cl.rolling_bound[c]);
    clumps.row(row);
    for (std::int32_t k = cl.member_start[c]; k < cl.member_start[c + 1]; ++k) {
      std::vector<double> m = {id(static_cast<size_t>(cl.member[static_cast<size_t>(k)]))};
      put(m, cl.member_offset[static_cast<size_t>(k)]);
      members.row(m);
    }
  }

  const std::vector<std::string> history_columns = {"tangential_x_m",  "tangential_y_m",  "tangential_z_m",
                                                    "rolling_torque_x", "rolling_torque_y", "rolling_torque_z",
                                                    "normal_state"};
  auto put_history = [&](std::vector<double>& row, const ContactHistory& h) {
    put(row, h.tangential_displacement);
    put(row, h.rolling_torque);
    row.push_back(h.normal_state);
  };
  SeriesOut pairs{w, kPairs, names({"id_i", "id_j"})};
  pairs.columns.insert(pairs.columns.end(), history_columns.begin(), history_columns.end());
  const PairList& pl = s.pairs;
  for (size_t i = 0; i + 1 < pl.row_start.size(); ++i)
    for (std::int32_t k = pl.row_start[i]; k < pl.row_start[i + 1]; ++k) {
      const auto kk = static_cast<size_t>(k);
      if (!pl.touching[kk]) continue;
      std::vector<double> row = {id(i), id(static_cast<size_t>(pl.partner[kk]))};
      put_history(row, pl.history.get(kk));
      pairs.row(row);
    }
  SeriesOut walls{w, kWallContacts, names({"id", "wall", "feature"})};
  walls.columns.insert(walls.columns.end(), history_columns.begin(), history_columns.end());
  const WallContactList& wc = s.wall_contacts;
  for (size_t i = 0; i + 1 < wc.row_start.size(); ++i)
    for (std::int32_t k = wc.row_start[i]; k < wc.row_start[i + 1]; ++k) {
      const auto kk = static_cast<size_t>(k);
      if (!wc.touching[kk]) continue;
      std::vector<double> row = {id(i), static_cast<double>(wc.wall[kk]), static_cast<double>(wc.feature[kk])};
      put_history(row, wc.history[kk]);
      walls.row(row);
    }
  SeriesOut wall_states{w, kWalls,
                        names({"position_x_m", "position_y_m", "position_z_m", "orientation_w", "orientation_x",
                               "orientation_y", "orientation_z", "velocity_x_m_s", "velocity_y_m_s", "velocity_z_m_s",
                               "angular_velocity_x", "angular_velocity_y", "angular_velocity_z",
                               "torque_reference_x_m", "torque_reference_y_m", "torque_reference_z_m"})};
  for (const WallState& ws : s.walls) {
    std::vector<double> row;
    put(row, ws.position);
    row.insert(row.end(), {ws.orientation.w(), ws.orientation.x(), ws.orientation.y(), ws.orientation.z()});
    put(row, ws.velocity);
    put(row, ws.angular_velocity);
    put(row, ws.torque_reference);
    wall_states.row(row);
  }
  w.close();
}

State read_state_file(const std::filesystem::path& file) {
  const RunMetadata meta = read_run_metadata(file);
  const ParticleSnapshot snap = read_particle_snapshot(file, 0);
  State s;
  s.time_s = std::stod(metadata_value(meta, "time_s", file));
  s.step = std::stoll(metadata_value(meta, "step", file));
  s.bonds.formed = metadata_value(meta, "bonds_formed", file) == "1";
  s.bonds.broken_total = std::stoll(metadata_value(meta, "bonds_broken_total", file));
  auto field = [&](const std::string& name) -> const std::vector<double>& {
    for (const auto& e : snap.extra)
      if (e.name == name) return e.values;
    throw InputError(file, 0, "not a rollsim state file: no particle field '" + name + "'");
  };
  const auto &torque = field("torque"), &mass = field("mass_kg"), &inv_mass = field("inv_mass"),
             &inv_inertia = field("inv_inertia"), &clump = field("clump");
  // the rolling bound came with EDEM's rolling resistance taken at the kick: a file from before has none (0: the first
  // half kick after it is not braked)
  const std::vector<double>* rolling_bound = nullptr;
  for (const auto& e : snap.extra)
    if (e.name == "rolling_bound") rolling_bound = &e.values;
  const size_t n = snap.count;
  Particles& p = s.particles;
  p.reserve(n);
  std::unordered_map<std::int64_t, ParticleIndex> index_of;
  auto v3 = [](const std::vector<double>& a, size_t i) { return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]); };
  for (size_t i = 0; i < n; ++i) {
    p.add(snap.id[i], snap.position(i), snap.radius_m[i], 1.0, snap.material[i], snap.body[i]);
    p.velocity[i] = v3(snap.velocity_m_s, i);
    p.angular_velocity[i] = v3(snap.angular_velocity_rad_s, i);
    p.force[i] = v3(snap.force_N, i);
    p.torque[i] = v3(torque, i);
    if (rolling_bound) p.rolling_bound[i] = (*rolling_bound)[i];
    p.mass[i] = mass[i];
    p.inv_mass[i] = inv_mass[i];
    p.inv_inertia[i] = inv_inertia[i];
    p.clump[i] = static_cast<std::int32_t>(clump[i]);
    index_of[snap.id[i]] = static_cast<ParticleIndex>(i);
  }
  auto index = [&](double id) {
    const auto it = index_of.find(static_cast<std::int64_t>(id));
    if (it == index_of.end()) throw InputError(file, 0, fmt::format("state file: no particle of id {}", id));
    return it->second;
  };
  const auto series = series_names(file);
  auto table = [&](const char* name) {
    return std::find(series.begin(), series.end(), name) != series.end() ? read_series(file, name) : SeriesTable{};
  };

  const SeriesTable bonds = table(kBonds);
  for (size_t r = 0; r < bonds.row_count(); ++r) {
    // the overburden column came with the confinement effect: a file written before it has none (no confinement)
    s.bonds.add(index(bonds.at(r, 0)), index(bonds.at(r, 1)), bonds.columns.size() > 10 ? bonds.at(r, 10) : 0.0);
    // add() orders the pair by index; the saved state is of i = id_i (the smaller index when it was saved, and
    // the saved order is the order read back)
    s.bonds.normal_force.back() = bonds.at(r, 2);
    s.bonds.shear_force.back() = vec_at(bonds, r, 3);
    s.bonds.twist_moment.back() = bonds.at(r, 6);
    s.bonds.bending_moment.back() = vec_at(bonds, r, 7);
    // the plastic displacement came with the ductile bond: a file written before it has none (brittle bonds)
    if (bonds.columns.size() > 11) s.bonds.plastic_displacement_m.back() = bonds.at(r, 11);
  }
  s.bonds.index(n);

  const SeriesTable clumps = table(kClumps), members = table(kClumpMembers);
  ClumpList& cl = s.clumps;
  for (size_t c = 0; c < clumps.row_count(); ++c) {
    cl.mass.push_back(clumps.at(c, 0));
    cl.principal_inertia.push_back(vec_at(clumps, c, 1));
    cl.position.push_back(vec_at(clumps, c, 4));
    cl.orientation.emplace_back(clumps.at(c, 7), clumps.at(c, 8), clumps.at(c, 9), clumps.at(c, 10));
    cl.velocity.push_back(vec_at(clumps, c, 11));
    cl.angular_momentum.push_back(vec_at(clumps, c, 14));
    cl.force.push_back(vec_at(clumps, c, 17));
    cl.torque.push_back(vec_at(clumps, c, 20));
    cl.body.push_back(static_cast<std::int32_t>(clumps.at(c, 23)));
    cl.rolling_bound.push_back(clumps.columns.size() > 26 ? clumps.at(c, 26) : 0.0);  // a file from before: 0
    const auto first = static_cast<size_t>(clumps.at(c, 24)), count = static_cast<size_t>(clumps.at(c, 25));
    for (size_t k = first; k < first + count; ++k) {
      cl.member.push_back(index(members.at(k, 0)));
      cl.member_offset.push_back(vec_at(members, k, 1));
    }
    cl.member_start.push_back(static_cast<std::int32_t>(cl.member.size()));
  }

  auto history_at = [](const SeriesTable& t, size_t r, size_t c) {
    ContactHistory h;
    h.tangential_displacement = vec_at(t, r, c);
    h.rolling_torque = vec_at(t, r, c + 3);
    h.normal_state = t.at(r, c + 6);
    return h;
  };
  // the pairs in touch as a pair list (rows by the smaller index, partners increasing), so that the first
  // neighbour build carries their histories over as from any earlier list
  const SeriesTable pairs = table(kPairs);
  struct Entry {
    ParticleIndex i, j;
    ContactHistory h;
  };
  std::vector<Entry> entries;
  for (size_t r = 0; r < pairs.row_count(); ++r) {
    ParticleIndex a = index(pairs.at(r, 0)), b = index(pairs.at(r, 1));
    ContactHistory h = history_at(pairs, r, 2);
    if (a > b) {
      std::swap(a, b);
      h.flip();
    }
    entries.push_back({a, b, h});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.i != y.i ? x.i < y.i : x.j < y.j;
  });
  PairList& pl = s.pairs;
  pl.row_start.assign(n + 1, 0);
  for (const Entry& e : entries) ++pl.row_start[static_cast<size_t>(e.i) + 1];
  std::partial_sum(pl.row_start.begin(), pl.row_start.end(), pl.row_start.begin());
  pl.resize_pairs(entries.size());
  for (size_t k = 0; k < entries.size(); ++k) {
    const auto i = static_cast<size_t>(entries[k].i), j = static_cast<size_t>(entries[k].j);
    pl.partner[k] = entries[k].j;
    pl.r_star[k] = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    pl.m_star[k] = pair_reduced_mass(p.inv_mass[i], p.inv_mass[j]);
    pl.history.set(k, entries[k].h);
    pl.touching[k] = 1;
  }
  pl.build_columns(n);

  const SeriesTable wall_rows = table(kWallContacts);
  struct WallEntry {
    ParticleIndex i;
    std::int32_t wall, feature;
    ContactHistory h;
  };
  std::vector<WallEntry> wall_entries;
  for (size_t r = 0; r < wall_rows.row_count(); ++r)
    wall_entries.push_back({index(wall_rows.at(r, 0)), static_cast<std::int32_t>(wall_rows.at(r, 1)),
                            static_cast<std::int32_t>(wall_rows.at(r, 2)), history_at(wall_rows, r, 3)});
  std::sort(wall_entries.begin(), wall_entries.end(), [](const WallEntry& x, const WallEntry& y) {
    return std::tie(x.i, x.wall, x.feature) < std::tie(y.i, y.wall, y.feature);
  });
  WallContactList& wc = s.wall_contacts;
  wc.row_start.assign(n + 1, 0);
  for (const WallEntry& e : wall_entries) ++wc.row_start[static_cast<size_t>(e.i) + 1];
  std::partial_sum(wc.row_start.begin(), wc.row_start.end(), wc.row_start.begin());
  wc.resize_entries(wall_entries.size());
  for (size_t k = 0; k < wall_entries.size(); ++k) {
    wc.wall[k] = wall_entries[k].wall;
    wc.feature[k] = wall_entries[k].feature;
    wc.history[k] = wall_entries[k].h;
    wc.touching[k] = 1;
  }

  s.forces_from_last_step = true;
  const SeriesTable walls = table(kWalls);
  for (size_t r = 0; r < walls.row_count(); ++r) {
    WallState ws;
    ws.position = vec_at(walls, r, 0);
    ws.orientation = Quat(walls.at(r, 3), walls.at(r, 4), walls.at(r, 5), walls.at(r, 6));
    ws.velocity = vec_at(walls, r, 7);
    ws.angular_velocity = vec_at(walls, r, 10);
    ws.torque_reference = vec_at(walls, r, 13);
    s.walls.push_back(ws);
  }
  return s;
}

}  // namespace rollsim::dem::io
