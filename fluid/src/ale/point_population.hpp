// Point insertion and merging of the re-configuration phase (method.md §3 step R, "Adding and
// removing particles for variable resolution"; issue 5 item 3): after the points have reached
// r^{n+1}, a point is split in two where the spacing opens beyond insert_spacing_ratio of the
// target spacing Δr_t(x), and two points are merged into one where they close below
// merge_spacing_ratio of it. Runs in "ale" motion only (fluid_solver.cpp, step()).
//
// Mass representation: a particle carries the area Δr_i² (2-D, per metre of depth) and the mass
// m_i = ρ_i Δr_i² (particles.hpp; the solver's kinetic and thermal energies use the same weights).
// Both operations conserve, to round-off,
//   mass         Σ ρ_i Δr_i²,
//   momentum     Σ ρ_i Δr_i² u_i,
//   heat         Σ ρ_i c_p,i Δr_i² T_i,
//   centre of mass Σ ρ_i Δr_i² r_i:
//   split  i → a, b: Δr_a = Δr_b = Δr_i/√2, same velocity and temperature, r_a,b = r_i ± ½Δr_a ê
//          (ê from i toward the middle of its widest gap), so kinetic energy is conserved too;
//   merge  a, b → c: m_c = m_a + m_b (Δr_c² = m_c/ρ_a), u_c and c_p T_c mass-weighted, r_c at the
//          centre of mass. Merging two points of different velocity is inelastic: the kinetic
//          energy ½ m_a m_b/(m_a + m_b) |u_a − u_b|² is lost (not moved into heat).
// Only same-phase fluid pairs merge (ρ and c_p are then those of the phase). A free-surface point
// may merge with a bulk one (phase R, where the flag decides the motion, is over; the merged point
// is flagged free-surface until the detector runs at the next step's r*). Measured (ALE dam break,
// tests/fluid/test_ale_particle_quality.cpp): with both-or-neither, 8957 of the 9206 pair-steps
// closer than 0.5 Δr_t after the population (summed over the steps) were such mixed pairs
// (8802 of them two split children), down to 0.17 Δr_t.
//
// What "the spacing opens" means here: the neighbours of point i are binned into 8 sectors of 45°
// about i (all kinds: walls close a gap too); a point with an empty sector (within the
// neighbour-search radius) borders a surface, not a hole, and is not split. The gap of a sector is
// the diameter of the empty disc about the midpoint m of i and the sector's nearest neighbour
// (twice the distance from m to the nearest point of all, i included), and the point's opening is
// its widest gap. On a square lattice of spacing Δr_t the widest gap is √2 Δr_t (diagonal), so
// insert_spacing_ratio must exceed √2; a missing lattice point leaves a gap of 2 Δr_t beside it.
// The distance to the sector's nearest neighbour alone (the former measure) ignores the side
// neighbours that close the gap: hexagonal packing of the target area has it at √3 a ≈ 1.86 Δr_t
// in at least two sectors of every point, and in the ALE dam break without population (no hole:
// constant count and area) 97–99 % of the enclosed bulk points had it above 1.5 Δr_t from T = 1.25
// on, so that the population split nearly every point (4950 splits of 800 points to T = 3, the
// cloud 87 % half-size children). With the disc measure the same hole-free runs (ALE and Lagrangian, bulk
// points every ΔT = 0.25) reach 1.78 Δr_t at most; the default insert_spacing_ratio 1.9 lies
// between that and the missing point's 2.
// Free-surface points are not split (their empty side is the surface), nor are points whose
// children would come closer than merge_spacing_ratio Δr_t to another point (the child on the far
// side of the gap moves toward the neighbours there; the merge rule would undo the split). At most
// one split per neighbourhood per step (the neighbours of a split point are left alone), the
// widest gaps first; merges take the closest pairs first, each point in one merge at most (a
// point whose closest partner is taken merges with the next closest).
//
// Size bounds (design choice, so that r_e,i = k Δr_i stays within a factor √2 of the target):
// a point splits only if its children are at least Δr_t/√2, and a pair merges only if the merged
// point is at most √2 Δr_t. Hence merge_spacing_ratio must stay below 1/√2, the spacing of two
// children of a target-size point.
//
// Index order: surviving points keep their relative order (a merge keeps the lower index), the
// second children are appended at the end. The solver keeps solid particles ahead of all fluid
// ones in "ale" motion, so solid indices (the coupling's wall map) never change.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "particles/neighbour_search.hpp"

namespace boilcht::fluid {

// new[k] = old[origin[k]] for every k: the array re-indexed after a population change.
template <class Array>
void remap(Array& a, std::span<const std::size_t> origin) {
  Array old(std::move(a));
  a.resize(origin.size());
  for (std::size_t k = 0; k < origin.size(); ++k) a[k] = old[origin[k]];
}

// Every array of the particle set re-indexed by `origin` (see remap).
void remap(ParticleSet& ps, std::span<const std::size_t> origin);

// A point added by a population change (a split, a new vapour particle): a copy of `parent`, at (x, y).
struct AddedPoint {
  std::size_t parent;
  double x, y;
};
// The set after a population change: the first dead.size() points but those marked dead, in
// order, then the added ones; `origin` gets new[k] = old[origin[k]], for the solver's own arrays.
void repopulate(ParticleSet& ps, std::span<const std::uint8_t> dead, std::span<const AddedPoint> added,
                std::vector<std::size_t>& origin);

struct PopulationChange {
  std::size_t inserted = 0;  // splits (one point more each)
  std::size_t merged = 0;    // merges (one point fewer each)
};

class PointPopulation {
 public:
  // Validates insert_spacing_ratio and merge_spacing_ratio (ConfigError naming the key).
  explicit PointPopulation(const FluidConfig& config);

  bool active() const { return insert_ratio_ > 0.0 || merge_ratio_ > 0.0; }

  // Split and merge the fluid points of `ps`; `neighbours` must have been built at the current
  // positions with radii ≥ the kernel radius (the solver's list). Returns the counts; when
  // either is non-zero, origin() maps the new indices to the old ones (for the solver's other
  // per-particle arrays).
  PopulationChange apply(ParticleSet& ps, const NeighbourList& neighbours, const Periodicity& periodicity);
  std::span<const std::size_t> origin() const { return origin_; }

  // Target spacing Δr_t at height y: spacing_m, or the graded field of FluidConfig::spacing_field
  // (rows parallel to the bottom or top wall, so Δr_t depends on the distance from it only).
  double target_spacing(double y) const;

 private:
  struct Merge {
    double closeness;  // r_ab/(merge ratio · Δr_t): smallest first
    std::size_t a, b;
  };
  struct Split {
    double opening;  // widest gap/Δr_t: largest first
    std::size_t i;
    double ex, ey;   // unit direction from i toward the middle of the widest gap
  };

  void find_merges(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per);
  void find_splits(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per);
  bool inside(double x, double y, double margin, bool periodic_x) const;
  bool crowds(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per, const Split& s,
              double half) const;

  double insert_ratio_, merge_ratio_, kernel_ratio_;
  FluidConfig::SpacingField field_;
  double spacing_m_;
  Rect domain_;
  std::vector<double> target_, score_;  // Δr_t; per-point widest gap / Δr_t (find_splits)
  std::vector<double> gx_, gy_;          // per-point split direction (find_splits)
  // Per-point candidate, −1 for none: the widest gap's sector (find_splits), or the first
  // partner found, marking a point whose pairs find_merges then collects.
  std::vector<std::int64_t> choice_;
  std::vector<std::uint8_t> used_, dead_;
  std::vector<Merge> merges_;
  std::vector<Split> splits_;
  std::vector<AddedPoint> appended_;  // the second children of the splits
  std::vector<std::size_t> origin_;
};

}  // namespace boilcht::fluid
