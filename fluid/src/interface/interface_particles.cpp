// The interface particles (interface/interface_particles.hpp).
#include "interface/interface_particles.hpp"

namespace boilcht::fluid {

void detect_interface(ParticleSet& ps, const Cloud& nd, double k_nd) {
  const std::size_t n = ps.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    bool other = false;
    if (ps.kind[i] == Kind::fluid)
      for_each_pair(nd, k_nd, i, all_neighbours, [&](const Pair& p) {
        other = other || (ps.kind[p.j] == Kind::fluid && ps.phase[p.j] != ps.phase[i]);
      });
    ps.interface[i] = other ? 1 : 0;
  }
}

}  // namespace boilcht::fluid
