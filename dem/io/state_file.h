#pragma once
// A whole DEM state in one run file, to save a bed (or any state) and start later runs from it: the particles
// (every array, bit for bit), the bonds with their forces and moments, the rigid clumps with their pose and
// momentum, the contact histories of the pairs and wall contacts in touch, the wall states, time and step.
// A Simulation made from the state read back continues exactly as the saved one would have (it starts from the
// saved forces: State::forces_from_last_step; test: positions equal bit for bit after 100 more steps).
//
// Layout (a run file as dem/io/hdf5_run_writer.h writes it; docs/output-format.md):
//   /snapshots/000000        the particles: the standard fields plus extra fields torque (N,3), mass_kg,
//                            inv_mass, inv_inertia, clump
//   /series/state_bonds      id_i, id_j, normal_force_N, shear_force_{x,y,z}_N, twist_moment_Nm,
//                            bending_moment_{x,y,z}_Nm, overburden_stress_Pa (fixed at formation; a file
//                            without the column reads as 0: no confinement), plastic_displacement_m (a ductile
//                            bond's; a file without it reads as 0)
//   /series/state_clumps     mass_kg, inertia_{1,2,3}_kg_m2, position_{x,y,z}_m, orientation_{w,x,y,z},
//                            velocity_{x,y,z}_m_s, angular_momentum_{x,y,z}, force_{x,y,z}, torque_{x,y,z}, body,
//                            first_member, member_count; members in /series/state_clump_members (id, offset_{x,y,z})
//   /series/state_pairs      id_i, id_j, tangential_{x,y,z}, rolling_torque_{x,y,z}, normal_state (pairs in touch;
//                            normal_state: the normal part's own history, EEPA's plastic_overlap_n (delta_p^n, m^n);
//                            read by position, so files that name it scalar0 read the same)
//   /series/state_wall_contacts  id, wall, feature, tangential_{x,y,z}, rolling_torque_{x,y,z}, normal_state
//   /series/state_walls      position_{x,y,z}, orientation_{w,x,y,z}, velocity_{x,y,z}, angular_velocity_{x,y,z},
//                            torque_reference_{x,y,z}
//   /metadata                time_s, step, bonds_formed, bonds_broken_total (and the caller's extra keys)
#include <filesystem>

#include "dem/io/hdf5_run_writer.h"
#include "dem/state.h"

namespace rollsim::dem::io {

// Writes the state to `file` (created or truncated). metadata.extra may carry the caller's keys.
void write_state_file(const std::filesystem::path& file, const State& state, RunMetadata metadata = {});

// Reads a state written by write_state_file. Throws InputError for a file that is not one.
State read_state_file(const std::filesystem::path& file);

}  // namespace rollsim::dem::io
