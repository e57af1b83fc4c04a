// One fluid frame as VTK PolyData (.vtp, binary appended, zlib): every particle (fluid, wall and
// dummy) as a vertex at z = 0 with the point data of interface.md.
#pragma once

#include <filesystem>

namespace boilcht::fluid {
struct ParticleSet;
}

namespace boilcht::output {

void write_fluid_frame(const std::filesystem::path& file, const fluid::ParticleSet& particles);

}  // namespace boilcht::output
