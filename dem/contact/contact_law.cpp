#include "dem/contact/contact_law.h"

#include <stdexcept>

namespace rollsim::dem {

const std::vector<ContactPartInfo>& part_table() {
  static const std::vector<ContactPartInfo> table = [] {
    using namespace part_rows;
    std::vector<ContactPartInfo> t(kNormalPartDescriptors.begin(), kNormalPartDescriptors.end());
    const std::vector<ContactPartInfo> rest = {
        {ContactSlot::Damping, "none", static_cast<int>(DampingPart::None), "no normal or tangential damping"},
        {ContactSlot::Damping, "hertz_restitution", static_cast<int>(DampingPart::HertzRestitution),
         "EDEM/Tsuji damping -2 sqrt(5/6) beta sqrt(S m*) v from the pair restitution (a linear normal spring: "
         "-2 beta sqrt(k m*) v, the restitution exactly)"},
        {ContactSlot::Tangential, "none", static_cast<int>(TangentialPart::None), "frictionless"},
        {ContactSlot::Tangential, "mindlin_no_slip", static_cast<int>(TangentialPart::MindlinNoSlip),
         "Mindlin no-slip spring S_t = 8 G* sqrt(R* delta) with Coulomb limit", kMindlinHistory},
        {ContactSlot::Rolling, "none", static_cast<int>(RollingPart::None), "no rolling resistance"},
        {ContactSlot::Rolling, "cdt", static_cast<int>(RollingPart::ConstantDirectionalTorque),
         "constant directional torque -mu_r |F_n| R_i w/|w| (EDEM default)"},
        {ContactSlot::Rolling, "epsd", static_cast<int>(RollingPart::ElasticPlasticSpringDashpot),
         "elastic-plastic spring-dashpot (Ai et al. 2011, type C)", kEpsdHistory},
        {ContactSlot::Cohesion, "none", static_cast<int>(CohesionPart::None), "no cohesion"},
        JkrCohesion::descriptor,
        {ContactSlot::Bond, "none", static_cast<int>(BondPart::None), "no bonds"},
        {ContactSlot::Bond, "parallel_bond", static_cast<int>(BondPart::ParallelBond),
         "Potyondy & Cundall parallel bond inside clods (EDEM Hertz-Mindlin with Bonding), breaks at sigma_c / tau_c",
         kBondHistory, kBondKeys},
    };
    t.insert(t.end(), rest.begin(), rest.end());
    return t;
  }();
  return table;
}

bool part_keeps_history(ContactSlot slot, int value) {
  for (const auto& part : part_table())
    if (part.slot == slot && part.value == value) return !part.history.empty();
  return false;
}

std::string_view slot_name(ContactSlot slot) {
  switch (slot) {
    case ContactSlot::Normal: return "normal";
    case ContactSlot::Damping: return "damping";
    case ContactSlot::Tangential: return "tangential";
    case ContactSlot::Rolling: return "rolling";
    case ContactSlot::Cohesion: return "cohesion";
    case ContactSlot::Bond: return "bond";
  }
  return "?";
}

const ContactPartInfo& find_part(ContactSlot slot, std::string_view name) {
  std::string allowed;
  for (const auto& part : part_table()) {
    if (part.slot != slot) continue;
    if (part.name == name) return part;
    allowed += (allowed.empty() ? "" : ", ") + std::string(part.name);
  }
  throw std::invalid_argument("unknown " + std::string(slot_name(slot)) + " part '" + std::string(name) +
                              "' (allowed: " + allowed + ")");
}

static int slot_value(const ContactLaw& law, ContactSlot slot) {
  switch (slot) {
    case ContactSlot::Normal: return static_cast<int>(law.normal);
    case ContactSlot::Damping: return static_cast<int>(law.damping);
    case ContactSlot::Tangential: return static_cast<int>(law.tangential);
    case ContactSlot::Rolling: return static_cast<int>(law.rolling);
    case ContactSlot::Cohesion: return static_cast<int>(law.cohesion);
    case ContactSlot::Bond: return static_cast<int>(law.bond);
  }
  return -1;
}

bool uses_part(const ContactLaw& law, const ContactPartInfo& part) { return slot_value(law, part.slot) == part.value; }

const ContactPartInfo& part_in_use(const ContactLaw& law, ContactSlot slot) {
  for (const auto& part : part_table())
    if (part.slot == slot && part.value == slot_value(law, slot)) return part;
  throw std::invalid_argument("contact law: no part with value " + std::to_string(slot_value(law, slot)) +
                              " in slot " + std::string(slot_name(slot)));
}

std::string part_conflict(const ContactLaw& law, ContactSlot* declared_by) {
  // the conflicts the parts in use declare (each written once, by one of the two parts)
  for (const auto& part : part_table()) {
    if (!uses_part(law, part)) continue;
    for (const PartConflict& conflict : part.conflicts)
      if (part_in_use(law, conflict.slot).name == conflict.name) {
        if (declared_by) *declared_by = part.slot;
        return std::string(slot_name(conflict.slot)) + " part '" + std::string(conflict.name) + "' " +
               std::string(conflict.reason) + ": use it without " + std::string(slot_name(part.slot)) + " part '" +
               std::string(part.name) + "'";
      }
  }
  return "";
}

void validate(const ContactLaw& law) {
  if (const std::string conflict = part_conflict(law); !conflict.empty()) throw std::invalid_argument(conflict);
  if (law.rolling == RollingPart::ElasticPlasticSpringDashpot &&
      !(law.rolling_damping_ratio >= 0.0 && law.rolling_damping_ratio <= 1.0))
    throw std::invalid_argument("rolling part 'epsd' needs a damping ratio in [0, 1]");
  if (law.bond == BondPart::ParallelBond) {
    if (!(law.bond_formation_time_s >= 0.0))
      throw std::invalid_argument("bond part 'parallel_bond' needs a bond formation time >= 0");
    if (!(law.bond_contact_radius_factor >= 1.0))
      throw std::invalid_argument("bond part 'parallel_bond' needs a contact radius factor >= 1 (contact radius / radius)");
  }
}

namespace {
template <class E, size_t N>
E find_named(const std::pair<E, std::string_view> (&names)[N], std::string_view name, const char* what) {
  std::string allowed;
  for (const auto& [value, n] : names) {
    if (n == name) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument(std::string("unknown ") + what + " '" + std::string(name) + "' (allowed: " + allowed + ")");
}
template <class E, size_t N>
std::string_view name_in(const std::pair<E, std::string_view> (&names)[N], E value) {
  for (const auto& [v, n] : names)
    if (v == value) return n;
  return "?";
}
constexpr std::pair<RollingConvention, std::string_view> kRollingConventions[] = {
    {RollingConvention::Edem, "edem"}, {RollingConvention::Relative, "relative"}, {RollingConvention::Liggghts, "liggghts"}};
constexpr std::pair<RollingArm, std::string_view> kRollingArms[] = {{RollingArm::ClodCentreOfMass, "clod_centre_of_mass"},
                                                                     {RollingArm::SphereCentre, "sphere_centre"}};
constexpr std::pair<JkrConvention, std::string_view> kJkrConventions[] = {{JkrConvention::Edem, "edem"},
                                                                          {JkrConvention::Hysteretic, "hysteretic"}};
}  // namespace

std::string_view rolling_convention_name(RollingConvention c) { return name_in(kRollingConventions, c); }
RollingConvention find_rolling_convention(std::string_view name) {
  return find_named(kRollingConventions, name, "rolling convention");
}
std::string_view rolling_arm_name(RollingArm a) { return name_in(kRollingArms, a); }
RollingArm find_rolling_arm(std::string_view name) { return find_named(kRollingArms, name, "rolling arm"); }
std::string_view jkr_convention_name(JkrConvention c) { return name_in(kJkrConventions, c); }
JkrConvention find_jkr_convention(std::string_view name) { return find_named(kJkrConventions, name, "JKR convention"); }

std::string describe(const ContactLaw& law) {
  std::string s;
  for (const ContactSlot slot : {ContactSlot::Normal, ContactSlot::Damping, ContactSlot::Tangential, ContactSlot::Rolling,
                                 ContactSlot::Cohesion, ContactSlot::Bond})
    s += (s.empty() ? "" : " ") + std::string(slot_name(slot)) + "=" + std::string(part_in_use(law, slot).name);
  if (law.rolling == RollingPart::ConstantDirectionalTorque || law.rolling == RollingPart::ElasticPlasticSpringDashpot)
    s += " rolling_convention=" + std::string(rolling_convention_name(law.rolling_convention));
  if (law.rolling != RollingPart::None && law.rolling_convention == RollingConvention::Edem &&
      law.rolling_arm != RollingArm::ClodCentreOfMass)
    s += " rolling_arm=" + std::string(rolling_arm_name(law.rolling_arm));
  if (law.cohesion == CohesionPart::Jkr) s += " jkr_convention=" + std::string(jkr_convention_name(law.jkr_convention));
  return s;
}

}  // namespace rollsim::dem
