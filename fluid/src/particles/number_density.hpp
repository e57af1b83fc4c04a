// The number-density phase (seed eq. 7 and 10): each particle's number density n_i, the γ
// source's n*_i and the asymmetry of its neighbourhood at the number density's radius; λ_i and the
// Laplacian normalisation N_i = 2d/(λ n) at the Laplacians' radius; and the pair lists within
// either radius, kept for the phases at the same positions (with the number density's weights).
#pragma once

#include <span>
#include <vector>

#include "boilcht/fluid/particles.hpp"
#include "boilcht/fluid/schemes.hpp"
#include "particles/kernel.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid {

struct NumberDensityInputs {
  const Cloud& all;                     // every pair within the search radius (its lists are subset)
  const NeighbourList& neighbours;      // the same lists
  double k_nd, k_lap, k_src;            // radius ratios: number density, Laplacians, γ source
  const Kernel& source_kernel;
  bool potential_source;                // the γ source's n on the divergence potential at k_nd
  const LatticeValues& lat_nd, lat_lap;
  LaplacianNormalisation normalisation;
};

struct NumberDensityFields {
  NeighbourList& nd_pairs;              // pairs within the number density's radius
  NeighbourList& lap_pairs;             // pairs within the Laplacians' radius
  std::vector<double>& nd_weight;       // w of each pair of nd_pairs, when summed
  std::span<double> source_density, asym, n_lap, lam, norm, heat_norm;
};

// Only what is read is summed: n, n*, the asymmetry (and nd_weight) when nd_read; n and λ of the
// Laplacians only for the "local" normalisation; the pair lists always. Returns whether n was
// summed (the nd_weight then belong to nd_pairs).
bool compute_number_density(ParticleSet& ps, const NumberDensityInputs& in, NumberDensityFields& out, bool nd_read);

}  // namespace boilcht::fluid
