// Point insertion (split) and merging of the re-configuration phase (point_population.hpp,
// method.md §3 step R).
#include "ale/point_population.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "particles/spacing_field.hpp"

namespace boilcht::fluid {

namespace {
constexpr int kSectors = 8;
// Relative slack of the size bounds Δr_t/√2 ≤ Δr ≤ √2 Δr_t: a target-size point splits and two
// target-size points merge despite the round-off of √2.
constexpr double kSizeSlack = 1e-9;

// Sector k of the direction (dx, dy): the nearest of the 8 directions kπ/4 (k = 0: +x,
// counter-clockwise), by comparisons against tan(π/8) = √2 − 1 instead of atan2 (this runs for
// every pair of every step).
int sector_of(double dx, double dy) {
  constexpr double t = std::numbers::sqrt2 - 1.0;
  const double ax = std::abs(dx), ay = std::abs(dy);
  if (ay <= t * ax) return dx > 0.0 ? 0 : 4;
  if (ax <= t * ay) return dy > 0.0 ? 2 : 6;
  if (dy > 0.0) return dx > 0.0 ? 1 : 3;
  return dx > 0.0 ? 7 : 5;
}
}  // namespace

void remap(ParticleSet& ps, std::span<const std::size_t> origin) {
  ps.for_each_array([&](auto& a) { remap(a, origin); });
}

void repopulate(ParticleSet& ps, std::span<const std::uint8_t> dead, std::span<const AddedPoint> added,
                std::vector<std::size_t>& origin) {
  origin.clear();
  for (std::size_t i = 0; i < dead.size(); ++i)
    if (!dead[i]) origin.push_back(i);
  for (const AddedPoint& c : added) origin.push_back(c.parent);
  remap(ps, origin);
  const std::size_t first = origin.size() - added.size();
  for (std::size_t k = 0; k < added.size(); ++k) {
    ps.x[first + k] = added[k].x;
    ps.y[first + k] = added[k].y;
  }
}

PointPopulation::PointPopulation(const FluidConfig& c)
    : insert_ratio_(c.ale.insert_spacing_ratio),
      merge_ratio_(c.ale.merge_spacing_ratio),
      kernel_ratio_(std::max(c.re_number_density, c.re_laplacian)),
      field_(c.spacing_field),
      spacing_m_(c.spacing_m),
      domain_(c.domain) {
  if (!(insert_ratio_ == 0.0 ||
        (limits::insert_spacing_ratio.contains(insert_ratio_) && insert_ratio_ > limits::kInsertSpacingRatioMin)))
    throw ConfigError("fluid: insert_spacing_ratio must be 0 (off) or lie in (√2, 4] (a square lattice "
                      "of the target spacing has diagonal gaps of √2 Δr_t)");
  if (!limits::merge_spacing_ratio.contains(merge_ratio_))
    throw ConfigError("fluid: merge_spacing_ratio must lie in [0, 1/√2) (0 = off; the two halves of a "
                      "split target-size point are Δr_t/√2 apart)");
}

double PointPopulation::target_spacing(double y) const {
  if (field_.kind != SpacingLayout::graded) return spacing_m_;
  const double d = field_.wall == GradedFrom::top ? domain_.y_max - y : y - domain_.y_min;
  return fluid::target_spacing({spacing_m_, field_.spacing_max_m, field_.growth_ratio}, std::max(d, 0.0));
}

// A split that would put a child closer than merge_ratio · Δr_t to another point (the child
// moving away from the gap goes toward the crowded side): the merge rule would undo it next
// step, and until then the pair is closer than the merges allow.
bool PointPopulation::crowds(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per, const Split& s,
                             double half) const {
  const std::size_t i = s.i;
  for (const auto jj : nl.of(i)) {
    const auto j = static_cast<std::size_t>(jj);
    if (ps.kind[j] != Kind::fluid) continue;
    const double lim = merge_ratio_ * 0.5 * (target_[i] + target_[j]);
    const double dx = per.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
    for (const double side : {half, -half}) {
      const double ex = dx - side * s.ex, ey = dy - side * s.ey;
      if (ex * ex + ey * ey < lim * lim) return true;
    }
  }
  return false;
}

bool PointPopulation::inside(double x, double y, double margin, bool periodic_x) const {
  const bool in_y = y > domain_.y_min + margin && y < domain_.y_max - margin;
  return in_y && (periodic_x || (x > domain_.x_min + margin && x < domain_.x_max - margin));
}

// Pairs of same-phase fluid points closer than merge_ratio · Δr_t (pair mean) whose merged point
// stays within √2 Δr_t; then the closest pairs first, each point in one merge at most (a point
// whose closest partner is taken merges with its next one). A surface point may merge with a
// bulk one: phase R is over, and the merged point is flagged free-surface until the detector
// runs again at the next step's r*.
void PointPopulation::find_merges(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per) {
  merges_.clear();
  if (merge_ratio_ <= 0.0) return;
  const std::size_t n = ps.size();
  // closeness r_ab/lim of a candidate pair b > a, or infinity.
  auto closeness = [&](std::size_t a, std::size_t b) {
    constexpr double none = std::numeric_limits<double>::infinity();
    if (b <= a || ps.kind[b] != Kind::fluid || ps.phase[b] != ps.phase[a]) return none;
    const double lim = merge_ratio_ * 0.5 * (target_[a] + target_[b]);
    const double dx = per.dx(ps.x[a], ps.x[b]), dy = ps.y[b] - ps.y[a];
    const double r2 = dx * dx + dy * dy;
    if (r2 >= lim * lim) return none;
    const double area = ps.spacing[a] * ps.spacing[a] + ps.spacing[b] * ps.spacing[b];
    const double cap = std::numbers::sqrt2 * 0.5 * (target_[a] + target_[b]) * (1.0 + kSizeSlack);
    if (area > cap * cap) return none;
    return std::sqrt(r2) / lim;
  };
  // Which points have a candidate partner b > a (choice_ ≥ 0), in parallel (one writer per
  // point); then all their candidate pairs, collected in index order.
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    choice_[a] = -1;
    if (ps.kind[a] != Kind::fluid) continue;
    for (const auto jj : nl.of(a))
      if (std::isfinite(closeness(a, static_cast<std::size_t>(jj)))) {
        choice_[a] = jj;
        break;
      }
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (choice_[a] < 0) continue;
    for (const auto jj : nl.of(a)) {
      const double q = closeness(a, static_cast<std::size_t>(jj));
      if (std::isfinite(q)) merges_.push_back({q, a, static_cast<std::size_t>(jj)});
    }
  }
  std::sort(merges_.begin(), merges_.end(), [](const Merge& p, const Merge& q) {
    return p.closeness < q.closeness || (p.closeness == q.closeness && (p.a < q.a || (p.a == q.a && p.b < q.b)));
  });
  std::size_t kept = 0;
  for (const Merge& m : merges_) {
    if (used_[m.a] || used_[m.b]) continue;
    used_[m.a] = used_[m.b] = 1;
    merges_[kept++] = m;
  }
  merges_.resize(kept);
}

// Points (fluid, off the free surface, not merged this step, children ≥ Δr_t/√2) whose widest
// sector gap (empty-disc diameter, point_population.hpp) exceeds insert_ratio · Δr_t; then the
// widest first, one per neighbourhood, none whose children would crowd a neighbour.
void PointPopulation::find_splits(const ParticleSet& ps, const NeighbourList& nl, const Periodicity& per) {
  splits_.clear();
  if (insert_ratio_ <= 0.0) return;
  const std::size_t n = ps.size();
  // Each point's widest gap (score_: gap/Δr_t, choice_: its sector, gx_, gy_: the split
  // direction; −1 for no candidate), in parallel (one writer per point), then collected in index
  // order.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    choice_[i] = -1;
    if (ps.kind[i] != Kind::fluid || ps.free_surface[i] || used_[i]) continue;
    if (ps.spacing[i] < target_[i] * (1.0 - kSizeSlack)) continue;
    double gap2[kSectors];  // squared distance to the sector's nearest neighbour
    double gx[kSectors], gy[kSectors];  // and its offset from i
    std::fill(gap2, gap2 + kSectors, std::numeric_limits<double>::infinity());
    const auto list = nl.of(i);
    for (const auto jj : list) {
      const auto j = static_cast<std::size_t>(jj);
      const double dx = per.dx(ps.x[i], ps.x[j]), dy = ps.y[j] - ps.y[i];
      const int k = sector_of(dx, dy);
      const double r2 = dx * dx + dy * dy;
      if (r2 < gap2[k]) {
        gap2[k] = r2;
        gx[k] = dx;
        gy[k] = dy;
      }
    }
    // An empty sector: i borders a surface the detector did not flag (or a void wider than the
    // search radius), not a hole in the cloud.
    bool enclosed = true;
    for (int k = 0; k < kSectors; ++k) enclosed = enclosed && std::isfinite(gap2[k]);
    if (!enclosed) continue;
    // The gap of a sector: the diameter of the empty disc about the midpoint m of i and the
    // sector's nearest neighbour (twice the distance from m to the nearest point of all). The
    // distance to that neighbour alone also counts the side-neighbours that close the gap
    // (hexagonal packing: √3 a ≈ 1.86 Δr_t in two sectors of every point).
    const double open = insert_ratio_ * target_[i];
    int widest = -1;
    double widest2 = open * open;  // squared gap of the widest sector so far
    for (int k = 0; k < kSectors; ++k) {
      if (gap2[k] <= widest2) continue;  // the disc gap is at most the neighbour distance
      const double mx = 0.5 * gx[k], my = 0.5 * gy[k];
      double c2 = 0.25 * gap2[k];  // i and the sector's neighbour
      for (const auto jj : list) {
        const auto j = static_cast<std::size_t>(jj);
        const double dx = per.dx(ps.x[i], ps.x[j]) - mx, dy = ps.y[j] - ps.y[i] - my;
        c2 = std::min(c2, dx * dx + dy * dy);
      }
      if (4.0 * c2 > widest2) {
        widest2 = 4.0 * c2;
        widest = k;
      }
    }
    if (widest < 0) continue;
    const double e = std::sqrt(gap2[widest]);
    gx_[i] = gx[widest] / e;  // split along i → the gap's midpoint
    gy_[i] = gy[widest] / e;
    score_[i] = std::sqrt(widest2) / target_[i];
    choice_[i] = widest;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (choice_[i] < 0) continue;
    splits_.push_back({score_[i], i, gx_[i], gy_[i]});
  }
  std::sort(splits_.begin(), splits_.end(), [](const Split& p, const Split& q) {
    return p.opening > q.opening || (p.opening == q.opening && p.i < q.i);
  });
  std::size_t kept = 0;
  for (const Split& s : splits_) {
    if (used_[s.i]) continue;
    const double half = 0.5 * ps.spacing[s.i] / std::numbers::sqrt2;  // ½ Δr of a child
    const double x = ps.x[s.i], y = ps.y[s.i];
    if (!inside(x + half * s.ex, y + half * s.ey, half, per.periodic_x) ||
        !inside(x - half * s.ex, y - half * s.ey, half, per.periodic_x))
      continue;
    if (crowds(ps, nl, per, s, half)) continue;
    used_[s.i] = 1;
    for (const auto jj : nl.of(s.i)) used_[static_cast<std::size_t>(jj)] = 1;
    splits_[kept++] = s;
  }
  splits_.resize(kept);
}

PopulationChange PointPopulation::apply(ParticleSet& ps, const NeighbourList& nl, const Periodicity& per) {
  const std::size_t n = ps.size();
  origin_.clear();
  if (!active()) return {};
  if (target_.size() < n) {  // sized here, outside the particle loops
    target_.resize(n);
    score_.resize(n);
    gx_.resize(n);
    gy_.resize(n);
    choice_.resize(n);
    used_.resize(n);
    dead_.resize(n);
    merges_.reserve(n);
    splits_.reserve(n);
    appended_.reserve(n);
    origin_.reserve(2 * n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    target_[i] = ps.kind[i] == Kind::fluid ? target_spacing(ps.y[i]) : 0.0;
    used_[i] = dead_[i] = 0;
  }
  find_merges(ps, nl, per);
  find_splits(ps, nl, per);
  if (merges_.empty() && splits_.empty()) return {};

  // New states, written in place before the re-indexing (point_population.hpp for the
  // conservation rules): a merge's survivor a from a and b (no point is in two merges, and none is
  // both merged and split); a split's first child in the parent's place, the second appended. The
  // fields with a rule of the registry (ParticleSet::for_each_field) are blended by it.
  appended_.clear();
  for (const Merge& m : merges_) {
    const std::size_t a = m.a, b = m.b;  // a < b: a survives
    const double ma = ps.mass[a], mb = ps.mass[b];
    const double mc = ma + mb, wb = mb / mc, wa = ma / mc;
    const double heat = ma * ps.specific_heat[a] * ps.temperature[a] + mb * ps.specific_heat[b] * ps.temperature[b];
    ps.for_each_field([&](const FieldInfo& f, auto& values) {
      using T = typename std::decay_t<decltype(values)>::value_type;
      if constexpr (std::is_floating_point_v<T>) {
        if (f.blend == Blend::mass_mean) values[a] = wa * values[a] + wb * values[b];
      } else if constexpr (std::is_same_v<T, std::uint8_t>) {
        if (f.blend == Blend::either) values[a] = static_cast<std::uint8_t>(values[a] | values[b]);
      }
    });
    ps.x[a] = per.wrap(ps.x[a] + wb * per.dx(ps.x[a], ps.x[b]));
    ps.y[a] = ps.y[a] + wb * (ps.y[b] - ps.y[a]);
    ps.temperature[a] = heat / (mc * ps.specific_heat[a]);
    ps.spacing[a] = std::sqrt(mc / ps.density[a]);
    ps.effective_radius[a] = kernel_ratio_ * ps.spacing[a];
    ps.mass[a] = mc;
    dead_[b] = 1;
  }
  for (const Split& sp : splits_) {
    const std::size_t i = sp.i;
    const double dr = ps.spacing[i] / std::numbers::sqrt2, half = 0.5 * dr;
    appended_.push_back({i, per.wrap(ps.x[i] - half * sp.ex), ps.y[i] - half * sp.ey});
    ps.x[i] = per.wrap(ps.x[i] + half * sp.ex);
    ps.y[i] = ps.y[i] + half * sp.ey;
    ps.spacing[i] = dr;
    ps.effective_radius[i] = kernel_ratio_ * dr;
    ps.mass[i] = 0.5 * ps.mass[i];
  }

  // Re-index: survivors in order, then the second children (copies of the first, moved).
  repopulate(ps, std::span<const std::uint8_t>(dead_).first(n), appended_, origin_);
  return {splits_.size(), merges_.size()};
}

}  // namespace boilcht::fluid
