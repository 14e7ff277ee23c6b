#include "mbd/machine.h"

#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#ifndef BT_USE_DOUBLE_PRECISION
#error "rollsim_mbd must be built against Bullet's double-precision (-float64) libraries"
#endif

namespace rollsim::mbd {

namespace {

static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be the double-precision build");

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }
btTransform bt(const Pose& p) { return btTransform(bt(p.orientation), bt(p.position)); }

// Collision groups: rollers meet the ground and nothing else; the other links meet nothing.
constexpr int kGroundGroup = 1, kRollerGroup = 2, kInertGroup = 4;

// The tractor link is this much heavier than everything it carries, so the machine's reactions change its
// speed by about a millionth within a step; its coordinate and speed are then reset to the prescribed ones.
constexpr double kTractorMassFactor = 1e6;

}  // namespace

struct Machine::Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<btMultiBodyJointMotor*> motors;  // per roller, null when free-rolling
  std::unique_ptr<btRigidBody> ground;
  btAlignedObjectArray<btQuaternion> scratch_rotations;
  btAlignedObjectArray<btVector3> scratch_origins;

  ~Bullet() {
    for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    if (ground) world.removeRigidBody(ground.get());
    if (body) world.removeMultiBody(body.get());
  }

  btCollisionShape* keep(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }
  // The body's collision shape in its body frame (Bullet's link frame).
  btCollisionShape* link_shape(const RigidBodySpec& spec, const BodyFrame& frame) {
    const CollisionShape& c = spec.collision;
    btCollisionShape* in_shape_frame = nullptr;
    switch (c.kind) {
      case CollisionShape::Kind::none:
        return keep(new btSphereShape(1e-3));  // motors need a collider; this one collides with nothing
      case CollisionShape::Kind::cylinder: {
        auto* cyl = new btCylinderShapeZ(btVector3(c.radius_m, c.radius_m, 0.5 * c.length_m));
        cyl->setMargin(c.margin_m);
        in_shape_frame = keep(cyl);
        break;
      }
      case CollisionShape::Kind::convex_hull: {
        auto* hull = new btConvexHullShape();
        for (const auto& p : c.points_m) hull->addPoint(bt(p), false);
        hull->recalcLocalAabb();
        hull->optimizeConvexHull();
        hull->setMargin(c.margin_m);
        in_shape_frame = keep(hull);
        break;
      }
    }
    auto* compound = new btCompoundShape(false, 1);
    compound->addChildShape(bt(frame.shape_in_body), in_shape_frame);
    return keep(compound);
  }
};

const std::string& Machine::body_name(std::size_t b) const {
  static const std::string names[] = {"tractor", "hitch", "frame"};
  if (b < kFirstRoller) return names[b];
  return spec_.rollers.at(b - kFirstRoller).body.name;
}

Machine::Machine(MachineSpec spec, WorldSettings world) : spec_(std::move(spec)), world_(world) {
  validate(spec_);
  validate(world_);
  const std::size_t n = body_count();
  // Body frames and world poses of the body frames at t = 0.
  RigidBodySpec tractor{"tractor", 1.0, Vec3::Zero(), Mat3::Identity(), {}, 0.0};
  RigidBodySpec slider{"hitch", spec_.hitch.slider_mass_kg, Vec3::Zero(),
                       Mat3(Vec3::Constant(spec_.hitch.slider_mass_kg * 1e-2).asDiagonal()), {}, 0.0};
  tractor_mass_kg_ = kTractorMassFactor * carried_mass_kg(spec_);
  tractor.mass_kg = tractor_mass_kg_;
  tractor.inertia_kg_m2 = Mat3::Identity() * tractor_mass_kg_;
  frames_.resize(n);
  frames_[kTractor] = mbd::body_frame(tractor);
  frames_[kHitch] = mbd::body_frame(slider);
  frames_[kFrame] = mbd::body_frame(spec_.frame.body);
  for (std::size_t r = 0; r < spec_.rollers.size(); ++r) frames_[roller_body(r)] = mbd::body_frame(spec_.rollers[r].body);
  std::vector<Pose> pose0(n);  // body frames in the world at t = 0
  pose0[kTractor] = Pose{spec_.hitch.pivot_m, Quat::Identity()};
  pose0[kHitch] = pose0[kTractor];
  pose0[kFrame] = spec_.frame.shape_pose * frames_[kFrame].shape_in_body.inverse();
  for (std::size_t r = 0; r < spec_.rollers.size(); ++r)
    pose0[roller_body(r)] = spec_.rollers[r].shape_pose * frames_[roller_body(r)].shape_in_body.inverse();

  bullet_ = std::make_unique<Bullet>();
  Bullet& B = *bullet_;
  B.world.setGravity(bt(world_.gravity_m_s2));
  btContactSolverInfo& info = B.world.getSolverInfo();
  info.m_numIterations = world_.solver_iterations;

  const int links = static_cast<int>(n);
  B.body = std::make_unique<btMultiBody>(links, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true, /*canSleep=*/false);
  btMultiBody& mb = *B.body;
  mb.setBasePos(btVector3(0, 0, 0));
  mb.setWorldToBaseRot(btQuaternion::getIdentity());
  auto diag = [&](std::size_t b) { return bt(frames_[b].principal_moments); };
  // rotParentToThis maps parent-frame coordinates to this frame's: Q_this^-1 Q_parent
  auto rot = [&](std::size_t parent, std::size_t child) {
    const Quat parent_q = parent == SIZE_MAX ? Quat::Identity() : pose0[parent].orientation;
    return bt(Quat(pose0[child].orientation.conjugate() * parent_q).normalized());
  };
  // offset from the parent's centre of mass to a world point, in the parent's frame
  auto from_parent = [&](std::size_t parent, const Vec3& world_point) {
    return bt(pose0[parent].orientation.conjugate() * (world_point - pose0[parent].position));
  };
  auto body_dir = [&](std::size_t b, const Vec3& world_dir) { return bt(pose0[b].orientation.conjugate() * world_dir); };

  // tractor: prismatic along x from the base (the world origin) to the hitch pivot
  mb.setupPrismatic(static_cast<int>(kTractor), tractor_mass_kg_, diag(kTractor), -1, rot(SIZE_MAX, kTractor),
                    btVector3(1, 0, 0), bt(pose0[kTractor].position), btVector3(0, 0, 0), true);
  // hitch slider: prismatic along z on the tractor, centred on the pivot
  mb.setupPrismatic(static_cast<int>(kHitch), slider.mass_kg, diag(kHitch), static_cast<int>(kTractor),
                    rot(kTractor, kHitch), btVector3(0, 0, 1), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  // frame: revolute about y through the pivot
  mb.setupRevolute(static_cast<int>(kFrame), spec_.frame.body.mass_kg, diag(kFrame), static_cast<int>(kHitch),
                   rot(kHitch, kFrame), body_dir(kFrame, Vec3::UnitY()), btVector3(0, 0, 0),
                   bt(pose0[kFrame].orientation.conjugate() * (pose0[kFrame].position - spec_.hitch.pivot_m)), true);
  // rollers: revolute about their axes through their centres of mass
  for (std::size_t r = 0; r < spec_.rollers.size(); ++r) {
    const std::size_t b = roller_body(r);
    mb.setupRevolute(static_cast<int>(b), spec_.rollers[r].body.mass_kg, diag(b), static_cast<int>(kFrame),
                     rot(kFrame, b), body_dir(b, spec_.rollers[r].axis), from_parent(kFrame, pose0[b].position),
                     btVector3(0, 0, 0), true);
  }
  mb.finalizeMultiDof();
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  mb.setUseGyroTerm(true);
  mb.setMaxCoordinateVelocity(1e6);
  mb.setMaxAppliedImpulse(1e12);
  mb.setHasSelfCollision(false);
  B.world.addMultiBody(&mb);

  // Colliders: every link needs one for its motor to act (docs/coupling.md).
  for (std::size_t b = 0; b < n; ++b) {
    const bool roller = b >= kFirstRoller;
    const RigidBodySpec none{};
    const RigidBodySpec& shape_spec = roller ? spec_.rollers[b - kFirstRoller].body : (b == kFrame ? spec_.frame.body : none);
    btCollisionShape* shape = nullptr;
    if (roller) {
      shape = B.link_shape(shape_spec, frames_[b]);
    } else {
      shape = B.keep(new btSphereShape(1e-3));
    }
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, static_cast<int>(b));
    col->setCollisionShape(shape);
    col->setWorldTransform(bt(pose0[b]));
    col->setFriction(roller ? shape_spec.friction : 0.0);
    col->setRestitution(0.0);
    const int group = roller ? kRollerGroup : kInertGroup;
    const int mask = (roller && world_.ground) ? kGroundGroup : 0;
    B.world.addCollisionObject(col.get(), group, mask);
    mb.getLink(static_cast<int>(b)).m_collider = col.get();
    B.colliders.push_back(std::move(col));
  }

  // Hitch travel and pitch limits; roller motors.
  auto limit = [&](std::size_t link, double lo, double hi) {
    if (!std::isfinite(lo) && !std::isfinite(hi)) return;
    const double big = 1e9;
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, static_cast<int>(link), std::isfinite(lo) ? lo : -big,
                                                              std::isfinite(hi) ? hi : big);
    B.world.addMultiBodyConstraint(c.get());
    B.constraints.push_back(std::move(c));
  };
  limit(kHitch, spec_.hitch.travel_min_m, spec_.hitch.travel_max_m);
  limit(kFrame, spec_.hitch.pitch_min_rad, spec_.hitch.pitch_max_rad);
  B.motors.assign(spec_.rollers.size(), nullptr);
  for (std::size_t r = 0; r < spec_.rollers.size(); ++r) {
    const RollerDrive& d = spec_.rollers[r].drive;
    if (d.kind != RollerDrive::Kind::motor) continue;
    auto m = std::make_unique<btMultiBodyJointMotor>(&mb, static_cast<int>(roller_body(r)), d.speed_rad_s,
                                                     d.torque_limit_N_m * world_.time_step_s);
    B.motors[r] = m.get();
    B.world.addMultiBodyConstraint(m.get());
    B.constraints.push_back(std::move(m));
  }

  if (world_.ground) {
    btCollisionShape* plane = B.keep(new btStaticPlaneShape(btVector3(0, 0, 1), world_.ground->height_m));
    btRigidBody::btRigidBodyConstructionInfo ci(0.0, nullptr, plane);
    ci.m_friction = world_.ground->friction;
    ci.m_restitution = 0.0;
    B.ground = std::make_unique<btRigidBody>(ci);
    B.world.addRigidBody(B.ground.get(), kGroundGroup, kRollerGroup);
  }

  pending_force_.assign(n, Vec3::Zero());
  pending_torque_.assign(n, Vec3::Zero());
  mb.setJointPos(static_cast<int>(kTractor), spec_.tractor.distance_m(0.0));
  mb.setJointVel(static_cast<int>(kTractor), spec_.tractor.speed_at(0.0));
  B.world.forwardKinematics();
  mb.updateCollisionObjectWorldTransforms(B.scratch_rotations, B.scratch_origins);
}

Machine::~Machine() = default;

void Machine::add_wrench(std::size_t b, const Vec3& f, const Vec3& t) {
  pending_force_.at(b) += f;
  pending_torque_.at(b) += t;
}

void Machine::step() {
  Bullet& B = *bullet_;
  btMultiBody& mb = *B.body;
  const double dt = world_.time_step_s;
  const double t0 = time_s_, t1 = static_cast<double>(steps_ + 1) * dt;
  const TractorMotion& tm = spec_.tractor;
  const int tractor = static_cast<int>(kTractor), hitch = static_cast<int>(kHitch);

  // tractor: the prescribed coordinate and speed, and the force that accelerates its own (huge) mass
  mb.setJointPos(tractor, tm.distance_m(t0));
  mb.setJointVel(tractor, tm.speed_at(t0));
  mb.addJointTorque(tractor, tractor_mass_kg_ * (tm.speed_at(t1) - tm.speed_at(t0)) / dt);
  const std::optional<HitchHold>& hold = spec_.hitch.hold;
  // the linkage holds the slider on its path and the frame level, as the tractor its own coordinate
  auto hold_at = [&](double t) {
    mb.setJointPos(hitch, hold->travel_at(t));
    mb.setJointVel(hitch, hold->speed_at(t));
    mb.setJointPos(static_cast<int>(kFrame), 0.0);
    mb.setJointVel(static_cast<int>(kFrame), 0.0);
  };
  if (hold) {
    hold_at(t0);
    last_down_force_N_ = 0.0;
  } else {  // down-force spring on the hitch slider
    const DownForceSpring& s = spec_.hitch.down_force;
    last_down_force_N_ = s.preload_N + s.stiffness_N_per_m * mb.getJointPos(hitch);
    mb.addJointTorque(hitch, -last_down_force_N_);
  }
  for (std::size_t b = 0; b < body_count(); ++b) {
    mb.addLinkForce(static_cast<int>(b), bt(pending_force_[b]));
    mb.addLinkTorque(static_cast<int>(b), bt(pending_torque_[b]));
    pending_force_[b].setZero();
    pending_torque_[b].setZero();
  }

  B.world.stepSimulation(dt, 0, dt);

  // what the prescription needed beyond the tractor's own inertia, then the prescribed state again
  last_tractor_pull_N_ = tractor_mass_kg_ * (tm.speed_at(t1) - mb.getJointVel(tractor)) / dt;
  mb.setJointPos(tractor, tm.distance_m(t1));
  mb.setJointVel(tractor, tm.speed_at(t1));
  if (hold) hold_at(t1);
  B.world.forwardKinematics();
  mb.updateCollisionObjectWorldTransforms(B.scratch_rotations, B.scratch_origins);
  ++steps_;
  time_s_ = t1;
}

BodyState Machine::body_state(std::size_t b) const {
  const btMultiBody& mb = *bullet_->body;
  const int link = static_cast<int>(b);
  if (b >= body_count()) throw std::out_of_range("machine: no body " + std::to_string(b));
  std::vector<btVector3> omega(body_count() + 1), vel(body_count() + 1);
  mb.compTreeLinkVelocities(omega.data(), vel.data());
  const btMatrix3x3 basis = mb.localFrameToWorld(link, btMatrix3x3::getIdentity());
  btQuaternion q;
  basis.getRotation(q);
  BodyState s;
  s.pose.position = eig(mb.localPosToWorld(link, btVector3(0, 0, 0)));
  s.pose.orientation = Quat(q.w(), q.x(), q.y(), q.z()).normalized();
  s.velocity = eig(mb.localDirToWorld(link, vel[b + 1]));
  s.angular_velocity = eig(mb.localDirToWorld(link, omega[b + 1]));
  return s;
}

Pose Machine::shape_pose(std::size_t b) const { return body_state(b).pose * frames_.at(b).shape_in_body; }

double Machine::effective_mass_kg(std::size_t b, const Vec3& point, const Vec3& direction) const {
  btMultiBody& mb = *bullet_->body;
  const int dofs = 6 + mb.getNumDofs();
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  // the articulated inertias at the current pose (dt = 0: nothing is integrated)
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m, false, false, false);
  std::vector<btScalar> jac(static_cast<std::size_t>(dofs)), response(static_cast<std::size_t>(dofs));
  mb.fillContactJacobianMultiDof(static_cast<int>(b), bt(point), bt(direction.normalized()), jac.data(), scratch_r,
                                 scratch_v, scratch_m);
  mb.calcAccelerationDeltasMultiDof(jac.data(), response.data(), scratch_r, scratch_v);
  double inverse = 0.0;
  for (int i = 0; i < dofs; ++i) inverse += jac[static_cast<std::size_t>(i)] * response[static_cast<std::size_t>(i)];
  return inverse > 0 ? 1.0 / inverse : std::numeric_limits<double>::infinity();
}

double Machine::bullet_mass_kg(std::size_t b) const { return bullet_->body->getLinkMass(static_cast<int>(b)); }
Vec3 Machine::bullet_inertia_kg_m2(std::size_t b) const { return eig(bullet_->body->getLinkInertia(static_cast<int>(b))); }

double Machine::hitch_travel_m() const { return bullet_->body->getJointPos(static_cast<int>(kHitch)); }
double Machine::hitch_velocity_m_s() const { return bullet_->body->getJointVel(static_cast<int>(kHitch)); }
double Machine::pitch_rad() const { return bullet_->body->getJointPos(static_cast<int>(kFrame)); }
double Machine::roller_angle_rad(std::size_t r) const { return bullet_->body->getJointPos(static_cast<int>(roller_body(r))); }
double Machine::roller_speed_rad_s(std::size_t r) const { return bullet_->body->getJointVel(static_cast<int>(roller_body(r))); }
double Machine::roller_drive_torque_N_m(std::size_t r) const {
  btMultiBodyJointMotor* m = bullet_->motors.at(r);
  return m ? m->getAppliedImpulse(0) / world_.time_step_s : 0.0;
}

MachineState Machine::save_state() const {
  const btMultiBody& mb = *bullet_->body;
  MachineState s;
  s.time_s = time_s_;
  s.steps = steps_;
  s.last_down_force_N = last_down_force_N_;
  s.last_tractor_pull_N = last_tractor_pull_N_;
  s.pending_force_N = pending_force_;
  s.pending_torque_N_m = pending_torque_;
  s.base_position_m = eig(mb.getBasePos());
  const btQuaternion q = mb.getWorldToBaseRot();
  s.base_orientation = Quat(q.w(), q.x(), q.y(), q.z());
  s.base_velocity_m_s = eig(mb.getBaseVel());
  s.base_angular_velocity_rad_s = eig(mb.getBaseOmega());
  for (int i = 0; i < mb.getNumLinks(); ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const btScalar* q_i = mb.getJointPosMultiDof(i);
    const btScalar* v_i = mb.getJointVelMultiDof(i);
    s.joint_positions.emplace_back(q_i, q_i + link.m_posVarCount);
    s.joint_velocities.emplace_back(v_i, v_i + link.m_dofCount);
  }
  for (const auto& c : bullet_->constraints) {
    std::vector<double> rows(static_cast<std::size_t>(c->getNumRows()));
    for (int r = 0; r < c->getNumRows(); ++r) rows[static_cast<std::size_t>(r)] = c->getAppliedImpulse(r);
    s.constraint_impulses.push_back(std::move(rows));
  }
  return s;
}

void Machine::restore_state(const MachineState& s) {
  Bullet& B = *bullet_;
  btMultiBody& mb = *B.body;
  if (world_.ground)
    throw std::logic_error("machine: a machine on rigid ground cannot be restored (Bullet's contact manifolds "
                           "with the ground are not part of its saved state)");
  const auto links = static_cast<std::size_t>(mb.getNumLinks());
  if (s.pending_force_N.size() != body_count() || s.pending_torque_N_m.size() != body_count() ||
      s.joint_positions.size() != links || s.joint_velocities.size() != links ||
      s.constraint_impulses.size() != B.constraints.size())
    throw std::invalid_argument("machine: the saved state is of another machine (body, link or constraint count)");
  for (std::size_t i = 0; i < links; ++i) {
    const btMultibodyLink& link = mb.getLink(static_cast<int>(i));
    if (s.joint_positions[i].size() != static_cast<std::size_t>(link.m_posVarCount) ||
        s.joint_velocities[i].size() != static_cast<std::size_t>(link.m_dofCount))
      throw std::invalid_argument("machine: the saved state is of another machine (joint " + std::to_string(i) + ")");
  }
  for (std::size_t c = 0; c < B.constraints.size(); ++c)
    if (s.constraint_impulses[c].size() != static_cast<std::size_t>(B.constraints[c]->getNumRows()))
      throw std::invalid_argument("machine: the saved state is of another machine (constraint rows)");
  time_s_ = s.time_s;
  steps_ = s.steps;
  last_down_force_N_ = s.last_down_force_N;
  last_tractor_pull_N_ = s.last_tractor_pull_N;
  pending_force_ = s.pending_force_N;
  pending_torque_ = s.pending_torque_N_m;
  mb.setBasePos(bt(s.base_position_m));
  const Quat& q = s.base_orientation;
  mb.setWorldToBaseRot(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  mb.setBaseVel(bt(s.base_velocity_m_s));
  mb.setBaseOmega(bt(s.base_angular_velocity_rad_s));
  for (std::size_t i = 0; i < links; ++i) {
    mb.setJointPosMultiDof(static_cast<int>(i), s.joint_positions[i].data());  // updates the link's cache
    mb.setJointVelMultiDof(static_cast<int>(i), s.joint_velocities[i].data());
  }
  for (std::size_t c = 0; c < B.constraints.size(); ++c) {
    // a constraint allocates its rows at its first step (createConstraintRows); a fresh machine has not stepped
    B.constraints[c]->finalizeMultiDof();
    for (int r = 0; r < B.constraints[c]->getNumRows(); ++r)
      B.constraints[c]->internalSetAppliedImpulse(r, s.constraint_impulses[c][static_cast<std::size_t>(r)]);
  }
  // the link frames and the colliders' transforms, as step() leaves them
  B.world.forwardKinematics();
  mb.updateCollisionObjectWorldTransforms(B.scratch_rotations, B.scratch_origins);
}

}  // namespace rollsim::mbd
