#include "particles/neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace boilcht::fluid {

namespace {
constexpr std::int64_t kReach = 2;  // cells of half the largest search radius each side

// ⌊q⌋ of a finite q: std::floor is a libm call without SSE4.1 (-march=x86-64), twice a particle.
std::int64_t floor_int(double q) {
  const auto t = static_cast<std::int64_t>(q);
  return static_cast<double>(t) > q ? t - 1 : t;
}
}  // namespace

void NeighbourList::build(std::span<const double> x, std::span<const double> y,
                          std::span<const double> search_radius, const Periodicity& periodicity) {
  const std::size_t n = x.size();
  offset_.assign(n + 1, 0);
  end_.assign(n, 0);
  index_.clear();
  if (n == 0) return;

  // Grid: bounding box (x fixed to the period when periodic), cell size h = max s_i / 2: the
  // 5 × 5 cells around a particle's own (6.25 s² of candidates) hold every neighbour, against
  // 9 s² for the 3 × 3 cells of size s (30 % fewer candidates; the lists come out the same,
  // sorted by index whatever the candidate order).
  double h = 0.0, x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (std::size_t i = 0; i < n; ++i) {
    h = std::max(h, 0.5 * search_radius[i]);
    x0 = std::min(x0, x[i]);
    x1 = std::max(x1, x[i]);
    y0 = std::min(y0, y[i]);
    y1 = std::max(y1, y[i]);
  }
  if (!(h > 0.0)) throw std::invalid_argument("neighbour search: non-positive search radius");
  std::int64_t ncx = 0;
  if (periodicity.periodic_x) {
    x0 = periodicity.x_min;
    ncx = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(periodicity.length / h)));
  } else {
    ncx = static_cast<std::int64_t>(std::floor((x1 - x0) / h)) + 1;
  }
  const double hx = periodicity.periodic_x ? periodicity.length / static_cast<double>(ncx) : h;
  const std::int64_t ncy = static_cast<std::int64_t>(std::floor((y1 - y0) / h)) + 1;
  const std::int64_t ncells = ncx * ncy;

  // Bucket sort (stable, serial: O(N)).
  cell_of_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t cx = floor_int((x[i] - x0) / hx);
    cx = std::clamp<std::int64_t>(cx, 0, ncx - 1);
    std::int64_t cy = floor_int((y[i] - y0) / h);
    cy = std::clamp<std::int64_t>(cy, 0, ncy - 1);
    cell_of_[i] = cy * ncx + cx;
  }
  cell_start_.assign(static_cast<std::size_t>(ncells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  for (std::int64_t c = 0; c < ncells; ++c)
    cell_start_[static_cast<std::size_t>(c) + 1] += cell_start_[static_cast<std::size_t>(c)];
  sorted_.resize(n);
  {
    cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);  // kept: no allocation per build
    for (std::size_t i = 0; i < n; ++i)
      sorted_[cell_fill_[static_cast<std::size_t>(cell_of_[i])]++] = static_cast<std::int32_t>(i);
  }
  // The candidates' positions and radii in cell order: a cell's candidates are read contiguously.
  cell_x_.resize(n);
  cell_y_.resize(n);
  cell_s_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto j = static_cast<std::size_t>(sorted_[p]);
    cell_x_[p] = x[j];
    cell_y_[p] = y[j];
    cell_s_[p] = search_radius[j];
  }

  // Candidate ranges of particle i: the 5 × 5 cells around its own, distinct x-cells (a periodic
  // strip of fewer than five cells must not visit a cell twice), the x-cells of one row merged
  // into one range of cell order where they are adjacent (they are consecutive cells).
  struct Range {
    std::size_t from, to;
  };
  auto ranges_of = [&](std::size_t i, Range* out) {
    const std::int64_t cx = cell_of_[i] % ncx, cy = cell_of_[i] / ncx;
    std::int64_t xs[2 * kReach + 1];
    int nxs = 0;
    for (std::int64_t d = -kReach; d <= kReach; ++d) {
      std::int64_t c = cx + d;
      if (periodicity.periodic_x) {
        c = (c % ncx + ncx) % ncx;
      } else if (c < 0 || c >= ncx) {
        continue;
      }
      bool seen = false;
      for (int k = 0; k < nxs; ++k) seen = seen || xs[k] == c;
      if (!seen) xs[nxs++] = c;
    }
    for (int k = 1; k < nxs; ++k)  // at most 5: insertion sort
      for (int m = k; m > 0 && xs[m - 1] > xs[m]; --m) std::swap(xs[m - 1], xs[m]);
    int nr = 0;
    for (std::int64_t ry = std::max<std::int64_t>(0, cy - kReach); ry <= std::min(ncy - 1, cy + kReach); ++ry) {
      for (int k = 0; k < nxs;) {
        int e = k + 1;
        while (e < nxs && xs[e] == xs[e - 1] + 1) ++e;
        const auto c0 = static_cast<std::size_t>(ry * ncx + xs[k]);
        const auto c1 = static_cast<std::size_t>(ry * ncx + xs[e - 1]) + 1;
        out[nr++] = {cell_start_[c0], cell_start_[c1]};
        k = e;
      }
    }
    return nr;
  };

  // The candidates within s of i (j ≠ i), in cell order, appended at out[pos…]; branch-free (a
  // candidate is a neighbour about one time in three, unpredictably), so out must have room for
  // every candidate. Returns the new length.
  const double* const cxs = cell_x_.data();
  const double* const cys = cell_y_.data();
  const double* const css = cell_s_.data();
  const std::int32_t* const ids = sorted_.data();
  auto scan = [&](auto periodic, std::size_t i, const Range* rg, int nr, std::int32_t* out,
                  std::size_t pos) {
    const double xi = x[i], yi = y[i], si = search_radius[i];
    const auto self = static_cast<std::int32_t>(i);
    for (int k = 0; k < nr; ++k)
      for (std::size_t p = rg[k].from; p < rg[k].to; ++p) {
        const double dx = periodic ? periodicity.dx(xi, cxs[p]) : cxs[p] - xi;
        const double dy = cys[p] - yi;
        const double sij = 0.5 * (si + css[p]);
        out[pos] = ids[p];
        pos += static_cast<std::size_t>((dx * dx + dy * dy < sij * sij) & (ids[p] != self));
      }
    return pos;
  };

  // Two passes. (1) Each thread lists its static block of particles into its own buffer (kept
  // between builds), each list in cell order. (2) The relation is symmetric (the criterion is, in
  // floating point too: the displacement only changes sign), so the list of i is the set of j
  // whose list holds i: reading the lists in order of j and appending j to the list of each i it
  // holds gives every list sorted by index, without a sort (which had cost a third of the build).
  // Each thread appends to the lists of its own block.
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  if (chunk_.size() < static_cast<std::size_t>(threads)) chunk_.resize(static_cast<std::size_t>(threads));
  count_.resize(n);
  fill_.resize(n);
#pragma omp parallel num_threads(threads)
  {
    int t = 0, nt = 1;
#ifdef _OPENMP
    t = omp_get_thread_num();
    nt = omp_get_num_threads();
#endif
    auto block = [&](int b, std::size_t& lo, std::size_t& hi) {
      lo = n * static_cast<std::size_t>(b) / static_cast<std::size_t>(nt);
      hi = n * static_cast<std::size_t>(b + 1) / static_cast<std::size_t>(nt);
    };
    std::size_t lo = 0, hi = 0;
    block(t, lo, hi);
    std::vector<std::int32_t>& out = chunk_[static_cast<std::size_t>(t)];
    std::size_t len = 0;
    Range rg[(2 * kReach + 1) * (2 * kReach + 1)];
    for (std::size_t i = lo; i < hi; ++i) {
      const int nr = ranges_of(i, rg);
      std::size_t candidates = 0;
      for (int k = 0; k < nr; ++k) candidates += rg[k].to - rg[k].from;
      if (out.size() < len + candidates) out.resize(std::max(2 * out.size(), len + candidates));
      const std::size_t b = len;
      len = periodicity.periodic_x ? scan(std::true_type{}, i, rg, nr, out.data(), len)
                                   : scan(std::false_type{}, i, rg, nr, out.data(), len);
      count_[i] = len - b;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = end_[i] = offset_[i] + count_[i];
      index_.resize(offset_[n]);
    }
    for (std::size_t i = lo; i < hi; ++i) fill_[i] = offset_[i];
    std::int32_t* const dst = index_.data();
    for (int b = 0; b < nt; ++b) {
      std::size_t jlo = 0, jhi = 0;
      block(b, jlo, jhi);
      const std::int32_t* src = chunk_[static_cast<std::size_t>(b)].data();
      for (std::size_t j = jlo; j < jhi; ++j) {
        const auto jj = static_cast<std::int32_t>(j);
        for (const std::int32_t* e = src + count_[j]; src != e; ++src) {
          const auto i = static_cast<std::size_t>(*src);
          if (i >= lo && i < hi) dst[fill_[i]++] = jj;
        }
      }
    }
  }
}

void NeighbourList::start_subset(const NeighbourList& full) {
  offset_ = full.offset_;
  end_.resize(full.end_.size());
  index_.resize(full.index_.size());
}

std::vector<std::vector<std::int32_t>> brute_force_neighbours(std::span<const double> x,
                                                              std::span<const double> y,
                                                              std::span<const double> search_radius,
                                                              const Periodicity& periodicity) {
  const std::size_t n = x.size();
  std::vector<std::vector<std::int32_t>> out(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = periodicity.dx(x[i], x[j]);
      const double dy = y[j] - y[i];
      const double s = 0.5 * (search_radius[i] + search_radius[j]);
      if (dx * dx + dy * dy < s * s) out[i].push_back(static_cast<std::int32_t>(j));
    }
  return out;
}

}  // namespace boilcht::fluid
