// MPS-MAFL convection phase; see mafl_convection.hpp for the scheme.
#include "ale/mafl_convection.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace boilcht::fluid {

namespace {

constexpr int kTerms = 5;  // d_x, d_y, d_x²/2, d_x d_y, d_y²/2 (coordinates scaled by Δr_j)

using Vec5 = Eigen::Matrix<double, kTerms, 1>;
using Mat5 = Eigen::Matrix<double, kTerms, kTerms>;

inline Vec5 basis(double dx, double dy) {
  Vec5 p;
  p << dx, dy, 0.5 * dx * dx, dx * dy, 0.5 * dy * dy;
  return p;
}

inline bool same_phase(std::span<const std::int32_t> phase, std::size_t a, std::size_t b) {
  return phase.empty() || phase[a] == phase[b];
}

// Cubic Lagrange weights through s = −2, −1, 0, 1.
inline void cubic_weights(double s, double (&l)[4]) {
  l[0] = -(s + 1.0) * s * (s - 1.0) / 6.0;
  l[1] = (s + 2.0) * s * (s - 1.0) / 2.0;
  l[2] = -(s + 2.0) * (s + 1.0) * (s - 1.0) / 2.0;
  l[3] = (s + 2.0) * (s + 1.0) * s / 6.0;
}

}  // namespace

double mafl_max_courant(std::span<const double> spacing, std::span<const double> ua,
                        std::span<const double> va, double dt) {
  double q = 0.0;
  for (std::size_t i = 0; i < spacing.size(); ++i)
    q = std::max(q, std::hypot(ua[i], va[i]) * std::abs(dt) / spacing[i]);
  return q;
}

double MaflConvection::max_courant() const {
  return courant_.empty() ? 0.0 : *std::max_element(courant_.begin(), courant_.end());
}

// Least-squares fit about particle j over its same-phase neighbours within ratio·r_e: the normal
// matrix M = Σ w p pᵀ of the scaled quadratic basis, kept as its inverse (quadratic fit when well
// posed, else linear, else constant), and w·p per neighbour, so that the fitted derivatives of a
// field are D_j = M⁻¹ Σ_e w_e p_e (f_e − f_j).
void MaflConvection::fit(const Cloud& c, std::span<const std::int32_t> phase, double ratio, std::size_t j) {
  const double h = c.spacing[j];
  const std::size_t b = fit_begin_[j];
  std::size_t k = 0;
  Mat5 m = Mat5::Zero();
  for_each_pair(c, ratio, j, [&](std::size_t o) { return same_phase(phase, j, o); },
                [&](const Pair& pr) {
                  const Vec5 p = basis(pr.dx / h, pr.dy / h);
                  fit_index_[b + k] = static_cast<std::int32_t>(pr.j);
                  Eigen::Map<Vec5> wp(&fit_wp_[(b + k) * kTerms]);
                  wp = pr.w * p;
                  // M += (w p) pᵀ, lower triangle only: LDLT reads no other part.
                  for (int col = 0; col < kTerms; ++col)
                    for (int row = col; row < kTerms; ++row) m(row, col) += wp(row) * p(col);
                  ++k;
                });
  fit_count_[j] = k;
  Eigen::Map<Mat5> inverse(&fit_inverse_[j * kTerms * kTerms]);
  inverse.setZero();
  lopsided_[j] = 1.0;
  if (k == 0) return;
  double sx = 0.0, sy = 0.0, sr = 0.0;
  for (std::size_t e = 0; e < k; ++e) {
    const double* v = &fit_wp_[(b + e) * kTerms];  // v[0], v[1] = w·d
    sx += v[0];
    sy += v[1];
    sr += std::sqrt(v[0] * v[0] + v[1] * v[1]);
  }
  lopsided_[j] = sr > 0.0 ? std::hypot(sx, sy) / sr : 1.0;
  // Well posed: M positive definite with a reciprocal condition number (LDLT's 1-norm estimate,
  // far cheaper than the eigenvalues it stands for) above min_rcond.
  constexpr double min_rcond = 1.0e-8;
  const Eigen::LDLT<Mat5> ldlt(m);
  if (ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.vectorD().minCoeff() > 0.0 &&
      ldlt.rcond() > min_rcond) {
    inverse = ldlt.solve(Mat5::Identity());
    return;
  }
  // Linear fit: the (d_x, d_y) block of M, from its lower triangle.
  const Eigen::Matrix2d m1 = m.topLeftCorner<2, 2>().selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig1(m1, Eigen::EigenvaluesOnly);
  const auto& ev1 = eig1.eigenvalues();
  if (ev1(1) > 0.0 && ev1(0) > min_rcond * ev1(1)) inverse.topLeftCorner<2, 2>() = m1.inverse();
}

void MaflConvection::build(const Cloud& c, std::span<const std::int32_t> phase,
                           std::span<const double> ua, std::span<const double> va, double dt,
                           const MaflOptions& opt) {
  const std::size_t n = c.x.size();
  if (c.y.size() != n || c.spacing.size() != n || ua.size() != n || va.size() != n ||
      (!phase.empty() && phase.size() != n) || c.neighbours == nullptr ||
      c.neighbours->size() != n)
    throw std::invalid_argument("mafl: array sizes or neighbour list do not match the cloud");
  if (!(opt.max_courant > 0.0 && opt.max_courant <= 1.0))
    throw std::invalid_argument("mafl: max_courant must be in (0, 1]");
  if (!(dt >= 0.0)) throw std::invalid_argument("mafl: dt must be >= 0");

  courant_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    courant_[i] = std::hypot(ua[i], va[i]) * dt / c.spacing[i];
    if (!(courant_[i] <= opt.max_courant)) {
      std::ostringstream msg;
      msg << "mafl: Courant number q = " << courant_[i] << " > " << opt.max_courant
          << " at point " << i << " (" << c.x[i] << ", " << c.y[i]
          << "); reduce dt or cap the re-configuration displacement";
      throw std::invalid_argument(msg.str());
    }
  }

  fit_begin_.assign(n + 1, 0);
  for (std::size_t j = 0; j < n; ++j) fit_begin_[j + 1] = fit_begin_[j] + c.neighbours->of(j).size();
  fit_count_.resize(n);
  fit_index_.resize(fit_begin_[n]);
  fit_wp_.resize(fit_begin_[n] * kTerms);
  fit_inverse_.resize(n * kTerms * kTerms);
  lopsided_.resize(n);
  const auto nn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t jj = 0; jj < nn; ++jj) fit(c, phase, opt.reconstruction_ratio, static_cast<std::size_t>(jj));

  limiter_ = opt.limiter;
  // Row scratch kept between builds: the inner vectors keep their capacity, so a step of the same
  // cloud allocates nothing per point.
  auto& rows = row_scratch_;
  auto& lims = lim_scratch_;
  rows.resize(n);
  lims.resize(n);
#pragma omp parallel
  {
  struct BlendEntry {
    std::size_t m;
    double ox, oy, w;
  };
  std::vector<BlendEntry> blend;
  struct Offset {
    std::size_t m;
    double x, y;
  };
  std::vector<Offset> cand;
  auto plain = [](std::size_t m, double w) { return Term{static_cast<std::int32_t>(m), false, w, {}}; };
  // weight·(expansion about m at the scaled offset (dx, dy)): the fit's basis there.
  auto taylor = [](std::size_t m, double dx, double dy, double w) {
    Term t{static_cast<std::int32_t>(m), true, w, {}};
    Eigen::Map<Vec5>(t.p) = basis(dx, dy);
    return t;
  };
#pragma omp for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    auto& row = rows[i];
    auto& lim = lims[i];
    row.clear();
    lim.clear();
    const double q = courant_[i];
    if (q == 0.0) {
      row.push_back(plain(i, 1.0));
      lim.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    const double h = c.spacing[i];
    const double speed = std::hypot(ua[i], va[i]);
    const double ex = ua[i] / speed, ey = va[i] / speed;
    // Candidate particles: i's same-phase neighbours, as offsets from r_i.
    cand.clear();
    for (const auto mm : c.neighbours->of(i)) {
      const auto m = static_cast<std::size_t>(mm);
      if (same_phase(phase, i, m)) cand.push_back({m, c.periodicity.dx(c.x[i], c.x[m]), c.y[m] - c.y[i]});
    }
    // Inflow boundary: no same-phase particle upstream of the departure point, whose value would
    // be an extrapolation (unstable with quadratics). Such a point keeps its value; its boundary
    // condition is the caller's to set.
    bool upstream = false;
    for (const auto& o : cand)
      if (o.x * ex + o.y * ey <= -(q + opt.inflow_margin) * h) {
        upstream = true;
        break;
      }
    if (!upstream) {
      row.push_back(plain(i, 1.0));
      lim.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    // Boundary fallback: where a fit is one-sided (i or a node's particle near the edge of its
    // phase), the quadratic expansions amplify short waves; use positive (first-order) weights of
    // the particles around the departure point instead.
    bool edge = lopsided_[i] > opt.edge_lopsidedness;
    double l[4];
    cubic_weights(-q, l);
    row.push_back(plain(i, l[2]));  // node 0 is point i itself
    constexpr int node_k[3] = {-2, -1, 1};
    constexpr int node_slot[3] = {0, 1, 3};
    for (int a = 0; a < 3; ++a) {
      const double nx = node_k[a] * h * ex, ny = node_k[a] * h * ey;
      {
        // Kernel-weighted blend of the expansions of the particles within blend_radius·Δr_i of
        // the node (at least the nearest one): continuous in the node position.
        const double rb = opt.blend_radius * h, rb2 = rb * rb;
        blend.clear();
        double wsum = 0.0;
        auto consider = [&](std::size_t m, double ox, double oy) {
          const double ddx = ox - nx, ddy = oy - ny;
          if (ddx * ddx + ddy * ddy >= rb2) return;  // outside the kernel's support
          const double wm = c.kernel(std::hypot(ddx, ddy), rb);
          if (wm <= 0.0) return;
          blend.push_back({m, ox, oy, wm});
          wsum += wm;
        };
        consider(i, 0.0, 0.0);
        for (const auto& o : cand) consider(o.m, o.x, o.y);
        if (wsum > 0.0) {
          for (const auto& e : blend) {
            if (lopsided_[e.m] > opt.edge_lopsidedness) edge = true;
            const double hb = c.spacing[e.m];
            row.push_back(taylor(e.m, (nx - e.ox) / hb, (ny - e.oy) / hb, l[node_slot[a]] * e.w / wsum));
          }
          continue;
        }
      }
      // No particle within the blend radius: the expansion of the particle nearest to the node.
      std::size_t j = i;
      double jx = 0.0, jy = 0.0;
      {
        double best = nx * nx + ny * ny;
        for (const auto& o : cand) {
          const double d2 = (o.x - nx) * (o.x - nx) + (o.y - ny) * (o.y - ny);
          if (d2 < best) {
            best = d2;
            j = o.m;
            jx = o.x;
            jy = o.y;
          }
        }
      }
      if (lopsided_[j] > opt.edge_lopsidedness) edge = true;
      const double hj = c.spacing[j];
      row.push_back(taylor(j, (nx - jx) / hj, (ny - jy) / hj, l[node_slot[a]]));
    }
    if (edge) {
      row.clear();
      const double px = -q * h * ex, py = -q * h * ey;
      const double re = opt.limiter_radius * h;
      double wsum = c.kernel(q * h, re);
      row.push_back(plain(i, wsum));
      for (const auto& o : cand) {
        const double wm = c.kernel(std::hypot(o.x - px, o.y - py), re);
        if (wm <= 0.0) continue;
        row.push_back(plain(o.m, wm));
        wsum += wm;
      }
      for (auto& e : row) e.weight /= wsum;
    }

    if (opt.limiter == MaflOptions::Limiter::departure) {
      const double px = -q * h * ex, py = -q * h * ey;
      const double r2 = opt.limiter_radius * h * opt.limiter_radius * h;
      lim.push_back(static_cast<std::int32_t>(i));
      for (const auto& o : cand)
        if ((o.x - px) * (o.x - px) + (o.y - py) * (o.y - py) <= r2) lim.push_back(static_cast<std::int32_t>(o.m));
    }
  }
  }

  term_row_.assign(n + 1, 0);
  lim_row_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    term_row_[i + 1] = term_row_[i] + rows[i].size();
    lim_row_[i + 1] = lim_row_[i] + lims[i].size();
  }
  terms_.resize(term_row_[n]);
  lim_col_.resize(lim_row_[n]);
  needs_derivative_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::copy(rows[i].begin(), rows[i].end(), terms_.begin() + static_cast<std::ptrdiff_t>(term_row_[i]));
    for (const auto& e : rows[i])
      if (e.taylor) needs_derivative_[static_cast<std::size_t>(e.b)] = 1;
    std::copy(lims[i].begin(), lims[i].end(),
              lim_col_.begin() + static_cast<std::ptrdiff_t>(lim_row_[i]));
  }
  derivative_.resize(n * kTerms);
}

void MaflConvection::apply(std::span<const double> f_old, std::span<double> f_new) {
  const std::size_t n = size();
  if (f_old.size() != n || f_new.size() != n)
    throw std::invalid_argument("mafl: field size does not match the operator");
  const auto nn = static_cast<std::ptrdiff_t>(n);
  // Fitted derivatives D_b = M_b⁻¹ Σ_e w_e p_e (f_e − f_b) of the expansion centres.
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t jj = 0; jj < nn; ++jj) {
    const auto j = static_cast<std::size_t>(jj);
    if (!needs_derivative_[j]) continue;
    Vec5 rhs = Vec5::Zero();
    for (std::size_t e = fit_begin_[j]; e < fit_begin_[j] + fit_count_[j]; ++e)
      rhs += (f_old[static_cast<std::size_t>(fit_index_[e])] - f_old[j]) * Eigen::Map<const Vec5>(&fit_wp_[e * kTerms]);
    Eigen::Map<Vec5> d(&derivative_[j * kTerms]);
    d = Eigen::Map<const Mat5>(&fit_inverse_[j * kTerms * kTerms]) * rhs;
  }
  const bool limit = limiter_ != MaflOptions::Limiter::none;
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ii = 0; ii < nn; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    double v = 0.0;
    for (std::size_t e = term_row_[i]; e < term_row_[i + 1]; ++e) {
      const Term& t = terms_[e];
      const auto b = static_cast<std::size_t>(t.b);
      double fb = f_old[b];
      if (t.taylor) fb += Eigen::Map<const Vec5>(t.p).dot(Eigen::Map<const Vec5>(&derivative_[b * kTerms]));
      v += t.weight * fb;
    }
    if (limit && lim_row_[i + 1] > lim_row_[i]) {
      double lo = f_old[static_cast<std::size_t>(lim_col_[lim_row_[i]])], hi = lo;
      for (std::size_t e = lim_row_[i] + 1; e < lim_row_[i + 1]; ++e) {
        const double fm = f_old[static_cast<std::size_t>(lim_col_[e])];
        lo = std::min(lo, fm);
        hi = std::max(hi, fm);
      }
      v = std::clamp(v, lo, hi);
    }
    f_new[i] = v;
  }
}

void mafl_convect(const Cloud& cloud, std::span<const std::int32_t> phase,
                  std::span<const double> ua, std::span<const double> va, double dt,
                  std::span<const double> f_old, std::span<double> f_new,
                  const MaflOptions& options) {
  MaflConvection op;
  op.build(cloud, phase, ua, va, dt, options);
  op.apply(f_old, f_new);
}

}  // namespace boilcht::fluid
