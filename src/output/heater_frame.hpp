// One heater frame as a VTK rectilinear grid (.vtr, binary appended, zlib). The wetted face is
// at y = 0 and the heater occupies y < 0, so a fluid frame (y >= 0) lines up with it in ParaView.
#pragma once

#include <filesystem>
#include <vector>

namespace boilcht::heater {
class HeaterSolver;
}

namespace boilcht::output {

void write_heater_frame(const std::filesystem::path& file, const heater::HeaterSolver& heater);

}  // namespace boilcht::output
