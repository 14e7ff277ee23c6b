#pragma once
// The device in Bullet (double precision) as one articulated body, btMultiBody (Featherstone): a fixed
// base at the world origin and a chain of links in reduced (joint) coordinates,
//
//   base -> tractor (prismatic x, prescribed) -> hitch slider (prismatic z) -> frame (revolute y, pitch)
//        -> roller i (revolute about its axis, motor or free)
//
// so the joints hold exactly (no drift, no constraint softness) and the joint coordinates are the
// outputs: hitch travel, pitch, roller angle and speed. docs/coupling.md gives the reasons for this
// choice over rigid bodies with constraints.
//
// Bodies are numbered tractor 0, hitch 1, frame 2, rollers 3.. in MachineSpec order. A body's state is
// that of its body frame (centre of mass, principal axes; rigid_body.h). External wrenches added with
// add_wrench act during the next step() only: Bullet clears them after each step, so they are applied
// afresh every time.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mbd/machine_spec.h"

namespace rollsim::mbd {

// Everything a Machine carries from one step to the next, for a checkpoint (Machine::save_state): with the
// same spec and world, a machine restored from it steps on exactly as the saved one would have. The
// btMultiBody's state is its base and its joint coordinates and speeds (the link caches and world
// transforms follow from them); motor targets and limits never change (the spec's); Bullet starts every
// motor and limit row from a zero impulse (btMultiBodyConstraint::fillMultiBodyConstraint does not warm
// start), so the impulses of the last step are kept only for roller_drive_torque_N_m.
struct MachineState {
  double time_s = 0.0;
  std::int64_t steps = 0;
  double last_down_force_N = 0.0, last_tractor_pull_N = 0.0;
  std::vector<Vec3> pending_force_N, pending_torque_N_m;  // per body: the wrenches added for the next step
  Vec3 base_position_m = Vec3::Zero(), base_velocity_m_s = Vec3::Zero(), base_angular_velocity_rad_s = Vec3::Zero();
  Quat base_orientation = Quat::Identity();               // world to base, as Bullet holds it
  std::vector<std::vector<double>> joint_positions;       // per link, its position variables
  std::vector<std::vector<double>> joint_velocities;      // per link, its degrees of freedom
  std::vector<std::vector<double>> constraint_impulses;   // per limit and motor constraint, per row
};

class Machine {
 public:
  static constexpr std::size_t kTractor = 0, kHitch = 1, kFrame = 2, kFirstRoller = 3;

  // Throws std::invalid_argument for an invalid spec or world.
  Machine(MachineSpec spec, WorldSettings world);
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  // One Bullet step of world.time_step_s: the tractor's prescribed motion, the down-force spring, the
  // wrenches added since the last step, gravity, joint motors and limits, rigid contacts.
  void step();

  // Force (at the centre of mass) and torque, world frame, on body b during the next step; accumulates.
  void add_wrench(std::size_t body, const Vec3& force_N, const Vec3& torque_N_m);

  double time_s() const { return time_s_; }
  std::int64_t step_count() const { return steps_; }
  double time_step_s() const { return world_.time_step_s; }
  const MachineSpec& spec() const { return spec_; }

  std::size_t body_count() const { return kFirstRoller + spec_.rollers.size(); }
  static std::size_t roller_body(std::size_t roller) { return kFirstRoller + roller; }
  const std::string& body_name(std::size_t body) const;
  const BodyFrame& body_frame(std::size_t body) const { return frames_.at(body); }

  BodyState body_state(std::size_t body) const;  // body frame, world
  Pose shape_pose(std::size_t body) const;       // the body's shape frame, world

  // Effective mass (kg) of the whole articulated machine at a world point of a body along a world
  // direction: 1 / (J M^-1 J^T) in Bullet's joint space, what a contact there pushes against. Joint
  // limits and motors are constraints, not joints: a locked pitch or a motor-held spin do not stiffen it.
  // +infinity where no joint lets the point move that way.
  double effective_mass_kg(std::size_t body, const Vec3& point_m, const Vec3& direction) const;

  // What Bullet holds (read back from the btMultiBody, for checks against the geometry).
  double bullet_mass_kg(std::size_t body) const;
  Vec3 bullet_inertia_kg_m2(std::size_t body) const;  // diagonal, body axes

  // Joint coordinates.
  double hitch_travel_m() const;     // upward, from the start position
  double hitch_velocity_m_s() const;
  double pitch_rad() const;          // about +y, nose down positive
  double roller_angle_rad(std::size_t roller) const;
  double roller_speed_rad_s(std::size_t roller) const;  // relative to the frame, about the roller's axis
  // Torque the roller's motor applied on it about its axis during the last step (0 when free-rolling).
  double roller_drive_torque_N_m(std::size_t roller) const;
  // The down-force spring's push during the last step (N, downward).
  double down_force_N() const { return last_down_force_N_; }
  // Force along +x the tractor exerted on the implement during the last step to keep its prescribed
  // motion (N): the carried mass times the acceleration in the ramp, the machine's draft at speed.
  double tractor_pull_N() const { return last_tractor_pull_N_; }

  // The state between two steps, and back into a machine built from the same spec and world. Throws
  // std::invalid_argument for a state of another machine (link, dof or constraint counts), and
  // std::logic_error for a machine on rigid ground (Bullet's contact manifolds are not saved).
  MachineState save_state() const;
  void restore_state(const MachineState& state);

  // Lets go of the hitch the spec held (HitchHold): from the next step on the implement floats on the soil under
  // its weight and the down force, from where the hold left it and at the speed it was lowered at. A machine
  // without a hold is left as it is. (A pass that lowers the machine onto the soil and then lets it float,
  // coupling/machine_pass.h; a restored machine is let go again by its pass, the hold being the spec's.)
  void release_hold() { spec_.hitch.hold.reset(); }
  bool held() const { return spec_.hitch.hold.has_value(); }

 private:
  struct Bullet;  // the Bullet objects, kept out of this header
  MachineSpec spec_;
  WorldSettings world_;
  std::vector<BodyFrame> frames_;
  std::vector<Vec3> pending_force_, pending_torque_;
  std::unique_ptr<Bullet> bullet_;
  double time_s_ = 0.0;
  std::int64_t steps_ = 0;
  double last_down_force_N_ = 0.0;
  double last_tractor_pull_N_ = 0.0;
  double tractor_mass_kg_ = 0.0;
};

}  // namespace rollsim::mbd
