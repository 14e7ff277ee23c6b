#pragma once
// The contact law as named parts in fixed slots (after LAMMPS granular's sub-models):
//   normal | damping | tangential | rolling | cohesion | bond
// Each part describes itself (dem/contact/part_descriptor.h: name, history, pair keys, conflicts) and is listed
// once (dem/contact/parts/part_list.h); part_table() gathers the descriptors, so the scene format, validation,
// `rollsim check` and docs all read the same table. The neighbour search and the integrator never change.
#include <string>
#include <string_view>
#include <vector>

#include "dem/contact/part_descriptor.h"
#include "dem/contact/parts/part_list.h"

namespace rollsim::dem {

enum class DampingPart { None, HertzRestitution };
enum class TangentialPart { None, MindlinNoSlip };
enum class RollingPart { None, ConstantDirectionalTorque, ElasticPlasticSpringDashpot };
enum class CohesionPart { None, Jkr };
enum class BondPart { None, ParallelBond };

// How the constant directional torque (rolling part 'cdt') reads the contact (docs/contact-models.md):
//   Edem      EDEM's standard rolling friction: on each particle tau_i = -mu_r F_n R_i w_i/|w_i|, its own angular
//             velocity, R_i the distance from the contact point to its centre of mass (a clod's, for a clod
//             member); the EPSD law's rolling radius from the same distances
//   Relative  against the relative rotation w_i - w_j (twisting kept), arms the sphere radii r_i and r_j (rollsim
//             before EDEM's form was followed)
//   Liggghts  LIGGGHTS' cdt: against the relative rotation with its twisting part removed, arm R* = r_i r_j /
//             (r_i + r_j) (a wall: r_i) on both
enum class RollingConvention { Edem, Relative, Liggghts };
// Under Edem, the arm of a rigid clod member's contact: the contact point's distance from the clod's centre of mass
// (EDEM's help: "the distance of the contact point from the center of mass", a multi-sphere particle having one), or
// from the member sphere's own centre (the element's; which of the two EDEM takes, its documentation does not say:
// docs/contact-models.md). A free sphere's arm is its own either way.
enum class RollingArm { ClodCentreOfMass, SphereCentre };

// JkrConvention: dem/contact/parts/jkr_cohesion.h, with the part that reads it.

struct ContactLaw {
  NormalPart normal = NormalPart::Hertz;
  DampingPart damping = DampingPart::HertzRestitution;
  TangentialPart tangential = TangentialPart::MindlinNoSlip;
  RollingPart rolling = RollingPart::ConstantDirectionalTorque;
  CohesionPart cohesion = CohesionPart::None;
  BondPart bond = BondPart::None;
  RollingConvention rolling_convention = RollingConvention::Edem;
  RollingArm rolling_arm = RollingArm::ClodCentreOfMass;
  JkrConvention jkr_convention = JkrConvention::Edem;
  // Elastic-plastic spring-dashpot rolling (Ai et al. 2011, type C): viscous damping ratio eta_r.
  double rolling_damping_ratio = 0.3;
  // Bond part: bonds form at this simulated time between particles of one clod whose contact spheres
  // (radius bond_contact_radius_factor x the particle radius) overlap, for material pairs with bond properties.
  double bond_formation_time_s = 0.0;
  double bond_contact_radius_factor = 1.2;
};

using ContactPartInfo = PartDescriptor;

// Every part of every slot, the normal parts in their enum order.
const std::vector<ContactPartInfo>& part_table();

// Name of a slot in the scene file: "normal", "damping", ...
std::string_view slot_name(ContactSlot slot);

// Looks a part up by slot and name; throws std::invalid_argument listing the allowed names.
const ContactPartInfo& find_part(ContactSlot slot, std::string_view name);
// Whether the part with this enum value in this slot keeps a per-contact history (its descriptor declares one):
// the pair list stores only the slots the law's parts keep (dem/neighbors/pair_histories.h).
bool part_keeps_history(ContactSlot slot, int value);

// The law's part in a slot.
const ContactPartInfo& part_in_use(const ContactLaw& law, ContactSlot slot);
// Whether the law uses this part.
bool uses_part(const ContactLaw& law, const ContactPartInfo& part);

// The first conflict a part in use declares with another part in use: the message, and the slot of the part that
// declares it (for a scene reader to name the key); "" when there is none.
std::string part_conflict(const ContactLaw& law, ContactSlot* declared_by = nullptr);

// Refuses incompatible mixes with a message naming the parts (throws std::invalid_argument): the conflicts each
// part in use declares, and the parts' own settings.
void validate(const ContactLaw& law);

// The scene-file names of the rolling conventions: "edem", "relative", "liggghts".
std::string_view rolling_convention_name(RollingConvention c);
// Looks a convention up by name; throws std::invalid_argument listing the allowed names.
RollingConvention find_rolling_convention(std::string_view name);
std::string_view rolling_arm_name(RollingArm a);
// Whether the law's rolling resistance is EDEM's, applied by the kick from each particle's bound
// (Particles::rolling_bound, dem/rolling_brake.h): only then do the contacts sum bounds and the kicks brake.
inline bool uses_rolling_bounds(const ContactLaw& law) {
  return law.rolling == RollingPart::ConstantDirectionalTorque && law.rolling_convention == RollingConvention::Edem;
}
RollingArm find_rolling_arm(std::string_view name);
// The JKR conventions' names: "edem", "hysteretic"; and the look-up.
std::string_view jkr_convention_name(JkrConvention c);
JkrConvention find_jkr_convention(std::string_view name);

// e.g. "normal=hertz damping=hertz_restitution tangential=mindlin_no_slip rolling=cdt cohesion=none bond=none"
std::string describe(const ContactLaw& law);

}  // namespace rollsim::dem
