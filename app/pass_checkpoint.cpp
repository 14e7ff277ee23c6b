#include "app/pass_checkpoint.h"

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <string>

namespace rollsim::app {

using nlohmann::json;
using coupling::Vec3;

json exact(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", value);
  return text;
}

double exact_double(const json& j) {
  const std::string& text = j.get_ref<const std::string&>();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw std::invalid_argument("checkpoint: '" + text + "' is not a hex-float number");
  return value;
}

namespace {

using app::exact;  // the double's, next to the overloads below

json exact(const std::vector<double>& values) {
  json a = json::array();
  for (double v : values) a.push_back(exact(v));
  return a;
}
std::vector<double> exact_doubles(const json& a) {
  std::vector<double> values;
  for (const json& v : a) values.push_back(exact_double(v));
  return values;
}
json exact(const Vec3& v) { return exact(std::vector<double>{v.x(), v.y(), v.z()}); }
Vec3 exact_vec3(const json& a) {
  if (a.size() != 3) throw std::invalid_argument("checkpoint: a vector without 3 components");
  return {exact_double(a[0]), exact_double(a[1]), exact_double(a[2])};
}
json exact(const std::vector<Vec3>& values) {
  json a = json::array();
  for (const Vec3& v : values) a.push_back(exact(v));
  return a;
}
std::vector<Vec3> exact_vec3s(const json& a) {
  std::vector<Vec3> values;
  for (const json& v : a) values.push_back(exact_vec3(v));
  return values;
}
json exact(const std::vector<std::vector<double>>& rows) {
  json a = json::array();
  for (const auto& r : rows) a.push_back(exact(r));
  return a;
}
std::vector<std::vector<double>> exact_rows(const json& a) {
  std::vector<std::vector<double>> rows;
  for (const json& r : a) rows.push_back(exact_doubles(r));
  return rows;
}

// A struct's doubles in a fixed order, as an array and back: one list serves both ways.
template <class T, std::size_t N>
using Fields = double T::* const (&)[N];

template <class T, std::size_t N>
json exact_fields(const T& t, Fields<T, N> fields) {
  json a = json::array();
  for (double T::*f : fields) a.push_back(exact(t.*f));
  return a;
}

// `extra` more values may follow the fields in the array (the caller reads them).
template <class T, std::size_t N>
void read_fields(T& t, Fields<T, N> fields, const json& a, const char* what, std::size_t extra = 0) {
  if (!a.is_array() || a.size() != N + extra)
    throw std::invalid_argument(std::string("checkpoint: ") + what + " without " + std::to_string(N + extra) + " values");
  for (std::size_t i = 0; i < N; ++i) t.*fields[i] = exact_double(a[i]);
}

using coupling::BodySample;
constexpr double BodySample::* kSampleFields[] = {
    &BodySample::time_s,        &BodySample::sinkage_m,        &BodySample::draft_N,           &BodySample::lateral_N,
    &BodySample::vertical_N,    &BodySample::drive_torque_N_m, &BodySample::drive_power_W,     &BodySample::spin_rad_s,
    &BodySample::forward_speed_m_s, &BodySample::slip,         &BodySample::soil_power_W,      &BodySample::floor_load_N};

using coupling::StabilityFigures;
constexpr double StabilityFigures::* kStabilityFields[] = {
    &StabilityFigures::contact_stiffness_N_m, &StabilityFigures::effective_mass_kg,  &StabilityFigures::frequency_ratio,
    &StabilityFigures::bound,                 &StabilityFigures::added_mass_kg,      &StabilityFigures::added_mass_ratio,
    &StabilityFigures::max_frequency_ratio,   &StabilityFigures::max_added_mass_ratio};

// A series row: the scalars of kSampleFields, then the position.
json sample_json(const BodySample& r) {
  json a = exact_fields(r, kSampleFields);
  for (const json& x : exact(r.position_m)) a.push_back(x);
  return a;
}
BodySample sample_from(const json& j) {
  constexpr std::size_t n = std::size(kSampleFields);
  BodySample r;
  read_fields(r, kSampleFields, j, "a series row", 3);
  r.position_m = Vec3(exact_double(j[n]), exact_double(j[n + 1]), exact_double(j[n + 2]));
  return r;
}

json machine_json(const mbd::MachineState& m) {
  const auto& q = m.base_orientation;
  return {{"time_s", exact(m.time_s)},
          {"steps", m.steps},
          {"last_down_force_N", exact(m.last_down_force_N)},
          {"last_tractor_pull_N", exact(m.last_tractor_pull_N)},
          {"pending_force_N", exact(m.pending_force_N)},
          {"pending_torque_N_m", exact(m.pending_torque_N_m)},
          {"base_position_m", exact(m.base_position_m)},
          {"base_orientation_wxyz", exact(std::vector<double>{q.w(), q.x(), q.y(), q.z()})},
          {"base_velocity_m_s", exact(m.base_velocity_m_s)},
          {"base_angular_velocity_rad_s", exact(m.base_angular_velocity_rad_s)},
          {"joint_positions", exact(m.joint_positions)},
          {"joint_velocities", exact(m.joint_velocities)},
          {"constraint_impulses", exact(m.constraint_impulses)}};
}
mbd::MachineState machine_from(const json& j) {
  mbd::MachineState m;
  m.time_s = exact_double(j.at("time_s"));
  m.steps = j.at("steps").get<std::int64_t>();
  m.last_down_force_N = exact_double(j.at("last_down_force_N"));
  m.last_tractor_pull_N = exact_double(j.at("last_tractor_pull_N"));
  m.pending_force_N = exact_vec3s(j.at("pending_force_N"));
  m.pending_torque_N_m = exact_vec3s(j.at("pending_torque_N_m"));
  m.base_position_m = exact_vec3(j.at("base_position_m"));
  const std::vector<double> q = exact_doubles(j.at("base_orientation_wxyz"));
  if (q.size() != 4) throw std::invalid_argument("checkpoint: a quaternion without 4 components");
  m.base_orientation = mbd::Quat(q[0], q[1], q[2], q[3]);
  m.base_velocity_m_s = exact_vec3(j.at("base_velocity_m_s"));
  m.base_angular_velocity_rad_s = exact_vec3(j.at("base_angular_velocity_rad_s"));
  m.joint_positions = exact_rows(j.at("joint_positions"));
  m.joint_velocities = exact_rows(j.at("joint_velocities"));
  m.constraint_impulses = exact_rows(j.at("constraint_impulses"));
  return m;
}

json coupled_json(const coupling::CoupledBodyState& c) {
  const coupling::BodyExchange& e = c.exchange;
  const coupling::StabilityFigures& f = c.stability;
  return {{"force_N", exact(e.force_N)},
          {"torque_N_m", exact(e.torque_N_m)},
          {"work_on_soil_J", exact(e.work_on_soil_J)},
          {"soil_power_W", exact(e.soil_power_W)},
          {"stability", exact_fields(f, kStabilityFields)},
          {"contacts", f.contacts},
          {"warned", c.warned}};
}
coupling::CoupledBodyState coupled_from(const json& j) {
  coupling::CoupledBodyState c;
  c.exchange.force_N = exact_vec3(j.at("force_N"));
  c.exchange.torque_N_m = exact_vec3(j.at("torque_N_m"));
  c.exchange.work_on_soil_J = exact_double(j.at("work_on_soil_J"));
  c.exchange.soil_power_W = exact_double(j.at("soil_power_W"));
  coupling::StabilityFigures& s = c.stability;
  read_fields(s, kStabilityFields, j.at("stability"), "stability figures");
  s.contacts = j.at("contacts").get<std::int32_t>();
  c.warned = j.at("warned").get<bool>();
  return c;
}

}  // namespace

json pass_state_json(const coupling::MachinePassState& s) {
  json before = json::array();
  for (const auto& p : s.before) before.push_back({{"distance_m", exact(p.distance_m)}, {"height_m", exact(p.height_m)}});
  json series = json::array();
  for (const auto& rows : s.series) {
    json body = json::array();
    for (const auto& r : rows) body.push_back(sample_json(r));
    series.push_back(std::move(body));
  }
  json coupled = json::array();
  for (const auto& c : s.cosim.coupled) coupled.push_back(coupled_json(c));
  return {{"surface_z_m", exact(s.surface_z_m)},
          {"pivot_z_m", exact(s.pivot_z_m)},
          {"profiles_before", before},
          {"flatness_before_m", exact(s.flatness_before_m)},
          {"series", series},
          {"floor_at_rest",
           {{"x_m", exact(s.floor_at_rest.x_m)}, {"y_m", exact(s.floor_at_rest.y_m)}, {"load_N", exact(s.floor_at_rest.load_N)}}},
          {"next_row_s", exact(s.next_row_s)},
          {"coupling_steps", s.coupling_steps},
          {"wall_s", exact(s.wall_s)},
          {"lower_onto_soil",
           {{"carried_since_s", exact(s.carried_since_s)},
            {"released_at_s", exact(s.released_at_s)},
            {"travel_at_release_m", exact(s.travel_at_release_m)}}},
          {"cosimulation",
           {{"machine", machine_json(s.cosim.machine)},
            {"coupled", coupled},
            {"dem_time_origin_s", exact(s.cosim.dem_time_origin_s)},
            {"dem_time_origin_step", s.cosim.dem_time_origin_step}}}};
}

coupling::MachinePassState pass_state_from_json(const json& j) {
  try {
    coupling::MachinePassState s;
    s.surface_z_m = exact_double(j.at("surface_z_m"));
    s.pivot_z_m = exact_double(j.at("pivot_z_m"));
    for (const json& p : j.at("profiles_before"))
      s.before.push_back({exact_doubles(p.at("distance_m")), exact_doubles(p.at("height_m"))});
    s.flatness_before_m = exact_doubles(j.at("flatness_before_m"));
    for (const json& body : j.at("series")) {
      std::vector<coupling::BodySample> rows;
      for (const json& r : body) rows.push_back(sample_from(r));
      s.series.push_back(std::move(rows));
    }
    const json& floor = j.at("floor_at_rest");
    s.floor_at_rest = {exact_doubles(floor.at("x_m")), exact_doubles(floor.at("y_m")), exact_doubles(floor.at("load_N"))};
    s.next_row_s = exact_double(j.at("next_row_s"));
    s.coupling_steps = j.at("coupling_steps").get<std::int64_t>();
    s.wall_s = exact_double(j.at("wall_s"));
    if (const auto lower = j.find("lower_onto_soil"); lower != j.end()) {  // a checkpoint from before it: not lowered
      s.carried_since_s = exact_double(lower->at("carried_since_s"));
      s.released_at_s = exact_double(lower->at("released_at_s"));
      s.travel_at_release_m = exact_double(lower->at("travel_at_release_m"));
    }
    const json& c = j.at("cosimulation");
    s.cosim.machine = machine_from(c.at("machine"));
    for (const json& b : c.at("coupled")) s.cosim.coupled.push_back(coupled_from(b));
    s.cosim.dem_time_origin_s = exact_double(c.at("dem_time_origin_s"));
    s.cosim.dem_time_origin_step = c.at("dem_time_origin_step").get<std::int64_t>();
    return s;
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("checkpoint: damaged machine pass state: ") + e.what());
  }
}

}  // namespace rollsim::app
