// Assembly of a CSC matrix from (row, col, value) triplets, done once per heater.
#include "csc_matrix.hpp"

#include <algorithm>

namespace boilcht::heater {

void CscMatrix::multiply(const double* x, double* y) const {
  std::fill(y, y + n, 0.0);
  for (std::int64_t c = 0; c < n; ++c) {
    const double xc = x[c];
    for (std::int64_t k = col_ptr[c]; k < col_ptr[c + 1]; ++k) y[row_idx[k]] += values[k] * xc;
  }
}

std::int64_t CscMatrix::lower_bandwidth() const {
  std::int64_t b = 0;
  for (std::int64_t c = 0; c < n; ++c)
    for (std::int64_t k = col_ptr[c]; k < col_ptr[c + 1]; ++k) b = std::max(b, row_idx[k] - c);
  return b;
}

std::int64_t CscMatrix::upper_bandwidth() const {
  std::int64_t b = 0;
  for (std::int64_t c = 0; c < n; ++c)
    for (std::int64_t k = col_ptr[c]; k < col_ptr[c + 1]; ++k) b = std::max(b, c - row_idx[k]);
  return b;
}

CscMatrix assemble_csc(std::int64_t n, std::vector<Triplet> triplets) {
  for (std::int64_t i = 0; i < n; ++i) triplets.push_back({i, i, 0.0});
  std::sort(triplets.begin(), triplets.end(), [](const Triplet& a, const Triplet& b) {
    return a.col != b.col ? a.col < b.col : a.row < b.row;
  });
  CscMatrix m;
  m.n = n;
  m.col_ptr.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < triplets.size(); ++k) {
    const Triplet& t = triplets[k];
    if (!m.row_idx.empty() && k > 0 && triplets[k - 1].col == t.col && triplets[k - 1].row == t.row) {
      m.values.back() += t.value;  // duplicate: e.g. the two faces between 2 periodic cells
      continue;
    }
    m.row_idx.push_back(t.row);
    m.values.push_back(t.value);
    ++m.col_ptr[static_cast<std::size_t>(t.col) + 1];
  }
  for (std::int64_t c = 0; c < n; ++c) m.col_ptr[c + 1] += m.col_ptr[c];
  return m;
}

}  // namespace boilcht::heater
