#pragma once
// Writes spheres as a LAMMPS/LIGGGHTS `atom_style sphere` data file (with a Velocities section), the
// inverse of lammps_data_reader.h: a settled bed saved here starts LIGGGHTS, LAMMPS or rollsim from the
// very same state. Written to a temporary name and renamed, so a reader never sees half a file.
#include <filesystem>
#include <string>

#include "dem/particles.h"

namespace rollsim::dem::io {

// Atom types are material index + 1; diameters and densities from the particles. Throws OutputError.
void write_lammps_sphere_data(const std::filesystem::path& file, const Particles& particles, const Vec3& box_lo_m,
                              const Vec3& box_hi_m, const std::string& title);

}  // namespace rollsim::dem::io
