#include "neighbour_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace boilcht::fluid {

void NeighbourList::build(std::span<const double> x, std::span<const double> y,
                          std::span<const double> search_radius, const Periodicity& periodicity) {
  const std::size_t n = x.size();
  offset_.assign(n + 1, 0);
  index_.clear();
  if (n == 0) return;

  // Grid: bounding box (x fixed to the period when periodic), cell size h = max s_i.
  double h = 0.0, x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (std::size_t i = 0; i < n; ++i) {
    h = std::max(h, search_radius[i]);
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
    std::int64_t cx = static_cast<std::int64_t>(std::floor((x[i] - x0) / hx));
    cx = std::clamp<std::int64_t>(cx, 0, ncx - 1);
    std::int64_t cy = static_cast<std::int64_t>(std::floor((y[i] - y0) / h));
    cy = std::clamp<std::int64_t>(cy, 0, ncy - 1);
    cell_of_[i] = cy * ncx + cx;
  }
  cell_start_.assign(static_cast<std::size_t>(ncells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[static_cast<std::size_t>(cell_of_[i]) + 1];
  for (std::int64_t c = 0; c < ncells; ++c)
    cell_start_[static_cast<std::size_t>(c) + 1] += cell_start_[static_cast<std::size_t>(c)];
  sorted_.resize(n);
  {
    std::vector<std::size_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted_[fill[static_cast<std::size_t>(cell_of_[i])]++] = static_cast<std::int32_t>(i);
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

  // Distinct x-cell offsets (a periodic strip of one or two cells must not visit a cell twice).
  auto visit = [&](std::size_t i, std::vector<std::int32_t>& out) {
    const std::int64_t cx = cell_of_[i] % ncx, cy = cell_of_[i] / ncx;
    std::int64_t xs[3];
    int nxs = 0;
    for (std::int64_t d = -1; d <= 1; ++d) {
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
    const double xi = x[i], yi = y[i], si = search_radius[i];
    for (std::int64_t ry = std::max<std::int64_t>(0, cy - 1); ry <= std::min(ncy - 1, cy + 1); ++ry) {
      for (int k = 0; k < nxs; ++k) {
        const std::size_t c = static_cast<std::size_t>(ry * ncx + xs[k]);
        for (std::size_t p = cell_start_[c]; p < cell_start_[c + 1]; ++p) {
          const double dx = periodicity.dx(xi, cell_x_[p]);
          const double dy = cell_y_[p] - yi;
          const double s = 0.5 * (si + cell_s_[p]);
          if (dx * dx + dy * dy < s * s && static_cast<std::size_t>(sorted_[p]) != i)
            out.push_back(sorted_[p]);
        }
      }
    }
  };

  // One pass: each thread lists its static block of particles into its own buffer (kept between
  // builds), each list sorted; the buffers are then joined in order.
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  if (chunk_.size() < static_cast<std::size_t>(threads)) chunk_.resize(static_cast<std::size_t>(threads));
  count_.assign(n, 0);
#pragma omp parallel num_threads(threads)
  {
    int t = 0, nt = 1;
#ifdef _OPENMP
    t = omp_get_thread_num();
    nt = omp_get_num_threads();
#endif
    const std::size_t lo = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t hi = n * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    std::vector<std::int32_t>& out = chunk_[static_cast<std::size_t>(t)];
    out.clear();
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t b = out.size();
      visit(i, out);
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(b), out.end());
      count_[i] = out.size() - b;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] = offset_[i] + count_[i];
      index_.resize(offset_[n]);
    }
    std::copy(out.begin(), out.end(), index_.begin() + static_cast<std::ptrdiff_t>(offset_[lo]));
  }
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
