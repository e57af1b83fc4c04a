// The number-density phase (particles/number_density.hpp).
#include "particles/number_density.hpp"

#include <cmath>
#include <type_traits>

namespace boilcht::fluid {

namespace {

// The sums of one particle's pass.
struct PairSums {
  double nd = 0.0, src = 0.0, ax = 0.0, ay = 0.0, nl = 0.0, num = 0.0;
  std::size_t len_nd = 0, len_lap = 0;
};

// n (ratio k_nd) and the Laplacian's n, λ sums (ratio k_lap) of particle i in one pass over its
// list, each pair listed in to_nd / to_lap when within either radius (w_nd: its weight); per pair
// as for_each_pair computes them, in the same order, so the same sums. Specialised on the
// periodicity and on what is summed, so that the list-only pass compiles to the comparisons and
// stores alone.
template <bool Periodic, bool NdSums, bool LapSums>
void sum_pairs(const Cloud& c, std::span<const std::int32_t> list, std::size_t i, double k_nd,
               double k_lap, double k_src, const Kernel& src_kernel, bool src_same, bool potential, std::int32_t* to_nd,
               std::int32_t* to_lap, double* w_nd, PairSums& s) {
  const double xi = c.x[i], yi = c.y[i], si = c.spacing[i];
  std::size_t len_nd = 0, len_lap = 0;
  for (const auto jj : list) {
    const auto j = static_cast<std::size_t>(jj);
    const double dx = Periodic ? c.periodicity.dx(xi, c.x[j]) : c.x[j] - xi;
    const double dy = c.y[j] - yi;
    const double r2 = dx * dx + dy * dy;
    const double re_nd = pair_radius(k_nd, si, c.spacing[j]), re_lap = pair_radius(k_lap, si, c.spacing[j]);
    const bool in_nd = r2 < re_nd * re_nd, in_lap = r2 < re_lap * re_lap;
    to_nd[len_nd] = jj;  // branch-free: in_nd, in_lap are unpredictable
    len_nd += in_nd ? 1 : 0;
    to_lap[len_lap] = jj;
    len_lap += in_lap ? 1 : 0;
    if constexpr (NdSums || LapSums) {
      const bool sum_nd = NdSums && in_nd, sum_lap = LapSums && in_lap;
      if (!sum_nd && !sum_lap) continue;
      const double r = std::sqrt(r2);
      if (sum_nd) {
        const double w = c.kernel(r, re_nd);
        w_nd[len_nd - 1] = w;  // the pair was just listed (sum_nd implies in_nd)
        if (w > 0.0) {
          s.nd += w;
          s.ax += dx * w;
          s.ay += dy * w;
          // The γ source's n (k_src ≤ k_nd, so within this pair list); the same w when its radius
          // and kernel are the number density's (src_same).
          // Or on the divergence potential of the same pair (kernel.hpp).
          s.src += potential  ? divergence_potential(r, re_nd)
                   : src_same ? w
                              : src_kernel(r, pair_radius(k_src, si, c.spacing[j]));
        }
      }
      if (sum_lap) {
        const double w = c.kernel(r, re_lap);
        if (w > 0.0) {
          s.nl += w;
          s.num += r2 * w;
        }
      }
    }
  }
  s.len_nd = len_nd;
  s.len_lap = len_lap;
}

}  // namespace

// ---- Phase: number density (eq. 7), λ (eq. 10), Laplacian normalisation 2d/(λ n) --------------
// Only what is read is summed. n and its asymmetry are read after the call at r* (free surface,
// pressure), never between the step's call at r^n (nd_read = false) and that one, which
// overwrites them; the Laplacian's n and λ only by the "local" normalisation. The pair lists are
// always made.
bool compute_number_density(ParticleSet& ps, const NumberDensityInputs& in, NumberDensityFields& out, bool nd_read) {
  const Cloud& c = in.all;
  const NeighbourList& neighbours = in.neighbours;
  const double k_nd = in.k_nd, k_lap = in.k_lap, k_src = in.k_src;
  const Kernel& source_kernel = in.source_kernel;
  const std::size_t n = ps.size();
  const bool local = in.normalisation == LaplacianNormalisation::local;
  const bool nd_sums = nd_read, lap_sums = local;  // what this call must sum
  out.nd_pairs.start_subset(neighbours);
  out.lap_pairs.start_subset(neighbours);
  if (nd_sums) out.nd_weight.resize(out.nd_pairs.storage_size());
  const bool src_same = k_src == k_nd && source_kernel.type() == c.kernel.type();
  const auto pass = [&](auto periodic, auto nd_summed, auto lap_summed) {
    constexpr bool P = decltype(periodic)::value, N = decltype(nd_summed)::value, L = decltype(lap_summed)::value;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      PairSums s;
      sum_pairs<P, N, L>(c, neighbours.of(i), i, k_nd, k_lap, k_src, source_kernel, src_same, in.potential_source, out.nd_pairs.slot(i),
                         out.lap_pairs.slot(i),
                         N ? out.nd_weight.data() + out.nd_pairs.first(i) : nullptr, s);
      out.nd_pairs.set_length(i, s.len_nd);
      out.lap_pairs.set_length(i, s.len_lap);
      if (N) {
        ps.number_density[i] = s.nd;
        out.source_density[i] = s.src;
        out.asym[i] = std::sqrt(s.ax * s.ax + s.ay * s.ay) / (in.lat_nd.n0 * ps.spacing[i]);
      }
      if (L) {
        out.n_lap[i] = s.nl;
        out.lam[i] = s.nl > 0.0 ? s.num / s.nl : 0.0;
      }
      const double dr2 = ps.spacing[i] * ps.spacing[i];
      if (local && ps.kind[i] != Kind::dummy && s.nl > 0.0 && out.lam[i] > 0.0)
        out.norm[i] = 2.0 * kDim / (out.lam[i] * s.nl);
      else
        out.norm[i] = 2.0 * kDim / (in.lat_lap.lambda0 * dr2 * in.lat_lap.n0);
      out.heat_norm[i] = out.norm[i] * dr2;  // volume-weighted: pair heat flows stay antisymmetric
    }
  };
  const auto with_sums = [&](auto periodic) {
    if (nd_sums && lap_sums) pass(periodic, std::true_type{}, std::true_type{});
    else if (nd_sums) pass(periodic, std::true_type{}, std::false_type{});
    else if (lap_sums) pass(periodic, std::false_type{}, std::true_type{});
    else pass(periodic, std::false_type{}, std::false_type{});
  };
  if (c.periodicity.periodic_x) with_sums(std::true_type{});
  else with_sums(std::false_type{});
  return nd_sums;
}

}  // namespace boilcht::fluid
