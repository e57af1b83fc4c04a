// Column (line) preconditioner for SPGMR: see line_preconditioner.hpp.
#include "line_preconditioner.hpp"

namespace boilcht::heater {

LinePreconditioner::LinePreconditioner(const CscMatrix& J, const StateLayout& layout)
    : layout_(layout) {
  const int nx = layout.nx;
  const int cells = layout.cells;
  diag_.assign(cells, 0.0);
  below_.assign(cells, 0.0);
  above_.assign(cells, 0.0);
  c_prime_.assign(cells, 0.0);
  inv_den_.assign(cells, 0.0);
  const int first = layout.theta(0);
  for (std::int64_t col = 0; col < J.n; ++col) {
    for (std::int64_t k = J.col_ptr[col]; k < J.col_ptr[col + 1]; ++k) {
      const auto row = J.row_idx[k];
      const double v = J.values[k];
      const bool row_theta = row >= first && row < first + cells;
      const bool col_theta = col >= first && col < first + cells;
      if (!col_theta) continue;  // only theta columns carry entries besides the zero diagonals
      const int rc = static_cast<int>(row) - first;
      const int cc = static_cast<int>(col) - first;
      if (!row_theta) {
        energy_rows_.push_back({row, col, v});
      } else if (rc == cc) {
        diag_[rc] += v;
      } else if (cc == rc - nx) {
        below_[rc] += v;
      } else if (cc == rc + nx) {
        above_[rc] += v;
      }  // x couplings (same row j) are dropped; with nx = 1 there are none.
    }
  }
}

void LinePreconditioner::setup(double gamma) {
  gamma_ = gamma;
  const int nx = layout_.nx;
  const int ny = layout_.cells / nx;
  for (int i = 0; i < nx; ++i) {
    // Tridiagonal column: a_j x_{j-1} + b_j x_j + c_j x_{j+1}, a = -g J_below, b = 1 - g J_cc.
    double c_prev = 0.0;
    for (int j = 0; j < ny; ++j) {
      const int c = j * nx + i;
      const double a = -gamma * below_[c];
      const double b = 1.0 - gamma * diag_[c];
      const double den = b - a * c_prev;
      inv_den_[c] = 1.0 / den;
      c_prime_[c] = -gamma * above_[c] * inv_den_[c];
      c_prev = c_prime_[c];
    }
  }
}

void LinePreconditioner::solve(const double* r, double* z) const {
  const int nx = layout_.nx;
  const int ny = layout_.cells / nx;
  const int first = layout_.theta(0);
  const double* rt = r + first;
  double* zt = z + first;
  for (int i = 0; i < nx; ++i) {
    double z_prev = 0.0;
    for (int j = 0; j < ny; ++j) {
      const int c = j * nx + i;
      const double a = -gamma_ * below_[c];
      zt[c] = (rt[c] - a * z_prev) * inv_den_[c];
      z_prev = zt[c];
    }
    for (int j = ny - 2; j >= 0; --j) {
      const int c = j * nx + i;
      zt[c] -= c_prime_[c] * zt[c + nx];
    }
  }
  // Energy rows: (I - g J~) z = r  with J~_EE = 0  =>  z_E = r_E + g sum J_Ec z_c.
  for (int i = 0; i < layout_.nx; ++i) {
    z[layout_.bottom_energy(i)] = r[layout_.bottom_energy(i)];
    z[layout_.top_energy(i)] = r[layout_.top_energy(i)];
  }
  z[layout_.generated()] = r[layout_.generated()];
  for (const Triplet& e : energy_rows_) z[e.row] += gamma_ * e.value * z[e.col];
}

}  // namespace boilcht::heater
