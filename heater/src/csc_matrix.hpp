// Internal: a compressed-sparse-column matrix (the layout SUNDIALS' KLU interface wants).
#pragma once

#include <cstdint>
#include <vector>

namespace boilcht::heater {

struct Triplet {
  std::int64_t row;
  std::int64_t col;
  double value;
};

struct CscMatrix {
  std::int64_t n = 0;                 // square, n x n
  std::vector<std::int64_t> col_ptr;  // n + 1
  std::vector<std::int64_t> row_idx;  // nnz, sorted within each column
  std::vector<double> values;         // nnz
  std::int64_t nnz() const { return static_cast<std::int64_t>(values.size()); }
  // y = A x (no allocation: used in the Jacobian-times-vector of SPGMR).
  void multiply(const double* x, double* y) const;
  // Largest |row - col| over the stored entries below / above the diagonal.
  std::int64_t lower_bandwidth() const;
  std::int64_t upper_bandwidth() const;
};

// Sums duplicate (row, col) entries and stores every diagonal entry, zero or not: CVODE forms
// I - gamma J in place (SUNMatScaleAddI), which would otherwise have to reallocate the pattern.
CscMatrix assemble_csc(std::int64_t n, std::vector<Triplet> triplets);

}  // namespace boilcht::heater
