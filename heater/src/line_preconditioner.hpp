// Internal: preconditioner for SPGMR, P = I - gamma J~, where J~ keeps the diagonal, the
// couplings along each y column (through the thickness) and the energy rows; it drops the
// x couplings. Heater cells are thin in y (aspect ratios up to 1000), so the y couplings carry
// the stiffness; each column is then one tridiagonal solve (Thomas algorithm), O(cells) per
// setup and per solve. The energy rows depend on theta only (block lower-triangular): they
// are back-substituted after the columns.
#pragma once

#include <vector>

#include "conduction_operator.hpp"

namespace boilcht::heater {

class LinePreconditioner {
 public:
  LinePreconditioner(const CscMatrix& jacobian, const StateLayout& layout);
  void setup(double gamma);                       // factor I - gamma J~
  void solve(const double* r, double* z) const;   // z = P^{-1} r; no allocation

 private:
  StateLayout layout_;
  std::vector<double> diag_;   // J_cc
  std::vector<double> below_;  // J_{c, c-nx}
  std::vector<double> above_;  // J_{c, c+nx}
  std::vector<Triplet> energy_rows_;  // (energy row, theta column, J)
  double gamma_ = 0.0;
  std::vector<double> c_prime_;  // Thomas: modified super-diagonal
  std::vector<double> inv_den_;  // Thomas: 1 / modified diagonal
};

}  // namespace boilcht::heater
