// VTK XML output for ParaView: .vtp polydata snapshots and a .pvd time series.
// Formats into a caller-supplied stream; sim/ opens no files.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "sim/Particles.h"

namespace sccmix::sim {

/// Writes the fluid particles as VTK XML PolyData (ASCII) with point data velocity (m/s),
/// pressure (Pa), effective_viscosity (Pa s), tag, surface and id.
void writeVtp(std::ostream& os, const Particles& P);

/// Writes a ParaView collection: (time in s, file name relative to the .pvd).
void writePvd(std::ostream& os, const std::vector<std::pair<double, std::string>>& frames);

}  // namespace sccmix::sim
