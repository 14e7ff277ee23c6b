#include "dem/beds/clumps.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "dem/parallel.h"

namespace rollsim::dem {

SphereSetMassProperties sphere_set_mass_properties(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                                   const std::vector<double>& masses) {
  SphereSetMassProperties out;
  if (centres.empty() || centres.size() != radii.size() || centres.size() != masses.size())
    throw std::invalid_argument("sphere set mass properties: need one radius and one mass per centre");
  for (size_t k = 0; k < centres.size(); ++k) {
    out.mass_kg += masses[k];
    out.centre_of_mass_m += masses[k] * centres[k];
  }
  out.centre_of_mass_m /= out.mass_kg;
  for (size_t k = 0; k < centres.size(); ++k) {
    const Vec3 d = centres[k] - out.centre_of_mass_m;
    // solid sphere about its centre, then parallel axes: m ((d.d) 1 - d d^T)
    out.inertia_kg_m2 += (0.4 * masses[k] * radii[k] * radii[k] + masses[k] * d.squaredNorm()) * Mat3::Identity() -
                         masses[k] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(out.inertia_kg_m2);
  out.principal_moments = eig.eigenvalues();  // ascending
  out.principal_axes = eig.eigenvectors();
  if (out.principal_axes.determinant() < 0) out.principal_axes.col(2) = -out.principal_axes.col(2);
  return out;
}

std::int32_t ClumpList::make(Particles& p, const std::vector<ParticleIndex>& members) {
  if (members.empty()) throw std::invalid_argument("clump: no members");
  std::vector<Vec3> x;
  std::vector<double> r, m;
  for (ParticleIndex k : members) {
    const auto kk = static_cast<size_t>(k);
    if (p.clump[kk] >= 0) throw std::invalid_argument("clump: a particle is already in a clump");
    x.push_back(p.position[kk]);
    r.push_back(p.radius[kk]);
    m.push_back(p.mass[kk]);
  }
  const SphereSetMassProperties mp = sphere_set_mass_properties(x, r, m);
  const auto c = static_cast<std::int32_t>(size());
  mass.push_back(mp.mass_kg);
  principal_inertia.push_back(mp.principal_moments);
  position.push_back(mp.centre_of_mass_m);
  orientation.push_back(Quat(mp.principal_axes).normalized());
  velocity.push_back(Vec3::Zero());
  angular_momentum.push_back(Vec3::Zero());
  force.push_back(Vec3::Zero());
  torque.push_back(Vec3::Zero());
  rolling_bound.push_back(0.0);
  body.push_back(p.body[static_cast<size_t>(members.front())]);
  const Mat3 to_body = orientation.back().toRotationMatrix().transpose();
  for (ParticleIndex k : members) {
    const auto kk = static_cast<size_t>(k);
    member.push_back(k);
    member_offset.push_back(to_body * (p.position[kk] - mp.centre_of_mass_m));
    p.clump[kk] = c;
    p.inv_mass[kk] = 1.0 / mp.mass_kg;
    p.inv_inertia[kk] = 1.0 / mp.principal_moments.x();
    p.velocity[kk].setZero();
    p.angular_velocity[kk].setZero();
  }
  member_start.push_back(static_cast<std::int32_t>(member.size()));
  return c;
}

Vec3 ClumpList::angular_velocity(size_t c) const {
  const Mat3 R = orientation[c].toRotationMatrix();
  return R * (R.transpose() * angular_momentum[c]).cwiseQuotient(principal_inertia[c]);
}

double ClumpList::kinetic_energy(size_t c) const {
  return 0.5 * mass[c] * velocity[c].squaredNorm() + 0.5 * angular_momentum[c].dot(angular_velocity(c));
}

namespace {
template <class T>
void keep_entries(std::vector<T>& a, const std::vector<std::uint8_t>& keep) {
  size_t w = 0;
  for (size_t k = 0; k < a.size(); ++k)
    if (keep[k]) a[w++] = a[k];
  a.resize(w);
}
}  // namespace

void ClumpList::remap(const std::vector<ParticleIndex>& order, size_t old_count, Particles& particles) {
  if (empty()) return;
  std::vector<ParticleIndex> new_index(old_count, -1);
  for (size_t k = 0; k < order.size(); ++k) new_index[static_cast<size_t>(order[k])] = static_cast<ParticleIndex>(k);
  for (auto& k : member) k = new_index[static_cast<size_t>(k)];
  if (order.size() == old_count) return;
  // particles were removed: drop the clumps they took with them, renumber the rest
  std::vector<std::uint8_t> keep_clump(size(), 1), keep_member(member.size(), 1);
  std::vector<std::int32_t> new_clump(size(), -1);
  std::vector<std::int32_t> starts{0};
  std::int32_t kept = 0;
  for (size_t c = 0; c < size(); ++c) {
    bool gone = false;
    for (std::int32_t m = member_start[c]; m < member_start[c + 1]; ++m) gone |= member[static_cast<size_t>(m)] < 0;
    if (gone) {
      keep_clump[c] = 0;
      for (std::int32_t m = member_start[c]; m < member_start[c + 1]; ++m) keep_member[static_cast<size_t>(m)] = 0;
    } else {
      new_clump[c] = kept++;
      starts.push_back(starts.back() + (member_start[c + 1] - member_start[c]));
    }
  }
  keep_entries(mass, keep_clump);
  keep_entries(principal_inertia, keep_clump);
  keep_entries(position, keep_clump);
  keep_entries(orientation, keep_clump);
  keep_entries(velocity, keep_clump);
  keep_entries(angular_momentum, keep_clump);
  keep_entries(force, keep_clump);
  keep_entries(torque, keep_clump);
  keep_entries(rolling_bound, keep_clump);
  keep_entries(body, keep_clump);
  keep_entries(member, keep_member);
  keep_entries(member_offset, keep_member);
  member_start = std::move(starts);
  for (auto& c : particles.clump)
    if (c >= 0) c = new_clump[static_cast<size_t>(c)];
}

namespace {

// Free rotation over dt (NO_SQUISH): exact rotations about the body axes 0(dt/2) 1(dt/2) 2(dt) 1(dt/2) 0(dt/2);
// each turns the body about its axis k by h L_k / I_k and the body-frame angular momentum back by as much.
void free_rotation(Quat& q, const Vec3& L_world, const Vec3& I, double dt) {
  Vec3 L = q.conjugate() * L_world;  // body frame
  auto rotate = [&](int k, double h) {
    const double angle = h * L[k] / I[k];
    const Eigen::AngleAxisd turn(angle, Vec3::Unit(k));
    q = q * Quat(turn);
    L = Eigen::AngleAxisd(-angle, Vec3::Unit(k)) * L;
  };
  rotate(0, 0.5 * dt);
  rotate(1, 0.5 * dt);
  rotate(2, dt);
  rotate(1, 0.5 * dt);
  rotate(0, 0.5 * dt);
  q.normalize();
}

// Members of clump c at the clump's pose and twist; returns the largest squared displacement from reference.
double place_members(const ClumpList& cl, size_t c, Particles& p, const std::vector<Vec3>* reference) {
  const Mat3 R = cl.orientation[c].toRotationMatrix();
  const Vec3 w = cl.angular_velocity(c);
  double max_sq = 0.0;
  for (std::int32_t k = cl.member_start[c]; k < cl.member_start[c + 1]; ++k) {
    const auto i = static_cast<size_t>(cl.member[static_cast<size_t>(k)]);
    const Vec3 r = R * cl.member_offset[static_cast<size_t>(k)];
    p.position[i] = cl.position[c] + r;
    p.velocity[i] = cl.velocity[c] + w.cross(r);
    p.angular_velocity[i] = w;
    if (reference) max_sq = std::max(max_sq, (p.position[i] - (*reference)[i]).squaredNorm());
  }
  return max_sq;
}

}  // namespace

// The clump loops go parallel by their members, not by their clumps: the stacking box's 145 clods hold 36 000 spheres,
// and with the clump count as the measure (under kParallelMinItems) each of these loops ran on one thread, slower with
// two threads than with one (the members' forces were last written on the other core). Each clump's result depends on
// its own members only, in their fixed order, so any split gives the same bits; dynamic chunks even out clods of
// different sizes.
namespace {
bool parallel_clumps(const ClumpList& cl) { return static_cast<long>(cl.member.size()) >= kParallelMinItems && cl.size() > 1; }

// EDEM's rolling resistance on clump c after its kick (dem/rolling_brake.h): an angular impulse of up to `impulse`
// (N m s, the bound times the half step) against its rotation; an angular momentum no larger than that is stopped
// (exact for isotropic inertia; a clod's principal moments are near equal).
void brake_rotation(ClumpList& cl, size_t c, double impulse) {
  Vec3& L = cl.angular_momentum[c];
  if (!(L.squaredNorm() > impulse * impulse)) {
    L.setZero();
    return;
  }
  const Vec3 w = cl.angular_velocity(c);
  L -= (impulse / w.norm()) * w;
}
}  // namespace

double clump_kick_drift(ClumpList& cl, Particles& p, double dt, const std::vector<Vec3>& reference) {
  const std::int64_t n = static_cast<std::int64_t>(cl.size());
  const bool parallel = parallel_clumps(cl);
  const bool track = reference.size() == p.size();
  const double h = 0.5 * dt;
  double max_sq = 0.0;
#pragma omp parallel for schedule(dynamic, 4) reduction(max : max_sq) if (parallel)
  for (std::int64_t cc = 0; cc < n; ++cc) {
    const auto c = static_cast<size_t>(cc);
    cl.velocity[c] += (h / cl.mass[c]) * cl.force[c];
    cl.angular_momentum[c] += h * cl.torque[c];
    if (cl.rolling_bound[c] > 0.0) brake_rotation(cl, c, h * cl.rolling_bound[c]);
    cl.position[c] += dt * cl.velocity[c];
    free_rotation(cl.orientation[c], cl.angular_momentum[c], cl.principal_inertia[c], dt);
    max_sq = std::max(max_sq, place_members(cl, c, p, track ? &reference : nullptr));
  }
  return track ? max_sq : std::numeric_limits<double>::infinity();
}

void gather_clump_forces(ClumpList& cl, const Particles& p) {
  const std::int64_t n = static_cast<std::int64_t>(cl.size());
  const bool parallel = parallel_clumps(cl);
#pragma omp parallel for schedule(dynamic, 4) if (parallel)
  for (std::int64_t cc = 0; cc < n; ++cc) {
    const auto c = static_cast<size_t>(cc);
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    double bound = 0.0;
    for (std::int32_t k = cl.member_start[c]; k < cl.member_start[c + 1]; ++k) {
      const auto i = static_cast<size_t>(cl.member[static_cast<size_t>(k)]);
      f += p.force[i];
      t += (p.position[i] - cl.position[c]).cross(p.force[i]) + p.torque[i];
      bound += p.rolling_bound[i];
    }
    cl.force[c] = f;
    cl.torque[c] = t;
    cl.rolling_bound[c] = bound;
  }
}

void clump_kick(ClumpList& cl, Particles& p, double dt) {
  const std::int64_t n = static_cast<std::int64_t>(cl.size());
  const bool parallel = parallel_clumps(cl);
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(dynamic, 4) if (parallel)
  for (std::int64_t cc = 0; cc < n; ++cc) {
    const auto c = static_cast<size_t>(cc);
    cl.velocity[c] += (h / cl.mass[c]) * cl.force[c];
    cl.angular_momentum[c] += h * cl.torque[c];
    if (cl.rolling_bound[c] > 0.0) brake_rotation(cl, c, h * cl.rolling_bound[c]);
    const Mat3 R = cl.orientation[c].toRotationMatrix();
    const Vec3 w = cl.angular_velocity(c);
    for (std::int32_t k = cl.member_start[c]; k < cl.member_start[c + 1]; ++k) {
      const auto i = static_cast<size_t>(cl.member[static_cast<size_t>(k)]);
      p.velocity[i] = cl.velocity[c] + w.cross(R * cl.member_offset[static_cast<size_t>(k)]);
      p.angular_velocity[i] = w;
    }
  }
}

}  // namespace rollsim::dem
