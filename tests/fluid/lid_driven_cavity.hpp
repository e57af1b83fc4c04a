// Test support: the lid-driven cavity at Re = ρUL/μ (Ghia, Ghia & Shin 1982, J. Comput. Phys.
// 48:387; verification.md §4.3b). Square L × L, no-slip walls on all four sides, the top wall
// moving at U in +x, no gravity, no free surface (the compressibility term keeps the pressure
// matrix SPD). Water-like: L = 1 cm, U = 1 cm/s, ρ = 1000 kg/m³, μ = ρUL/Re.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "boilcht/fluid/fluid.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/operators.hpp"

namespace boilcht::fluid::testing {

constexpr double kCavityL = 0.01, kCavityU = 0.01;

inline FluidConfig lid_driven_cavity(int n_per_side, double reynolds, Motion motion) {
  FluidConfig c;
  c.domain = {0.0, 0.0, kCavityL, kCavityL};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.top.tangential_velocity_m_s = kCavityU;
  c.blocks.push_back({c.domain, 293.15, 0.0, 0.0});
  c.spacing_m = kCavityL / n_per_side;
  c.gravity_x_m_s2 = c.gravity_y_m_s2 = 0.0;
  c.liquid.density_kg_m3 = 1000.0;
  c.liquid.viscosity_Pa_s = c.liquid.density_kg_m3 * kCavityU * kCavityL / reynolds;
  c.motion = motion;
  // The pressure scheme the cavity is verified with (20 × 20, Eulerian, measured max error against
  // Ghia u / v): truncated walls (their rows see the mirrored fluid velocity in the divergence) and
  // no number-density source, 1.3 % / 1.8 %. The default resting scheme (neumann walls, γ = 0.2)
  // gives 7.0 % / 9.0 %, γ = 0.2 with truncated walls 5.5 % / 18 %, neumann walls with γ = 0
  // 18.5 % / 29 %: with the points returned to r^n every step, the number-density correction acts on
  // predicted positions that are never kept.
  c.pressure.wall_pressure = WallPressure::truncated;
  c.pressure.source_relaxation = 0.0;
  return c;
}

// Ghia et al. Table I / II: u(y) on x = L/2 and v(x) on y = L/2 (columns y,u,x,v; '#' comments).
struct GhiaProfiles {
  std::vector<double> y, u, x, v;
};
inline GhiaProfiles read_ghia(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot open " + path);
  GhiaProfiles g;
  std::string line;
  bool header = true;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream s(line);
    double a, b, cc, d;
    char comma;
    s >> a >> comma >> b >> comma >> cc >> comma >> d;
    g.y.push_back(a);
    g.u.push_back(b);
    g.x.push_back(cc);
    g.v.push_back(d);
  }
  return g;
}

// Point values of particle fields by the first-order Taylor expansion about the nearest fluid
// particle, f(p) ≈ f_j + ⟨∇f⟩_j·(p − r_j), with the corrected gradient (operators.hpp, exact for
// linear fields on any cloud) over fluid neighbours only (so the wall particles' stored wall
// velocity, which sits Δr/2 behind the wall, does not enter). Error ½|∇²f| d², d ≤ Δr/√2.
class FluidProbe {
 public:
  FluidProbe(const ParticleSet& ps, const Kernel& kernel, double ratio) : kernel_(kernel), ratio_(ratio) {
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.kind[i] == Kind::fluid) {
        x_.push_back(ps.x[i]);
        y_.push_back(ps.y[i]);
        s_.push_back(ps.spacing[i]);
        index_.push_back(i);
      }
    std::vector<double> radius(x_.size());
    for (std::size_t k = 0; k < x_.size(); ++k) radius[k] = ratio * s_[k];
    neighbours_.build(x_, y_, radius, Periodicity{});
  }
  // Gradient of one particle field (full-set indexing) on the fluid cloud.
  void set_field(const std::vector<double>& f) {
    f_.resize(x_.size());
    gx_.resize(x_.size());
    gy_.resize(x_.size());
    for (std::size_t k = 0; k < x_.size(); ++k) f_[k] = f[index_[k]];
    const Cloud c{x_, y_, s_, &neighbours_, Periodicity{}, kernel_};
    corrected_gradient(c, ratio_, f_, gx_, gy_);
  }
  double at(double px, double py) const {
    std::size_t best = 0;
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < x_.size(); ++k) {
      const double e = (x_[k] - px) * (x_[k] - px) + (y_[k] - py) * (y_[k] - py);
      if (e < d2) {
        d2 = e;
        best = k;
      }
    }
    return f_[best] + gx_[best] * (px - x_[best]) + gy_[best] * (py - y_[best]);
  }

 private:
  Kernel kernel_;
  double ratio_;
  std::vector<double> x_, y_, s_, f_, gx_, gy_;
  std::vector<std::size_t> index_;
  NeighbourList neighbours_;
};

// max over the interior reference points (the end points are the wall values, imposed) of
// |u − u_Ghia|/U on x = L/2 and |v − v_Ghia|/U on y = L/2.
struct CavityError {
  double u = 0.0, v = 0.0;
};
inline CavityError cavity_error(const ParticleSet& ps, const GhiaProfiles& g, bool print) {
  FluidProbe probe(ps, Kernel(Kernel::Type::seed), 2.1);
  CavityError e;
  probe.set_field(ps.u);
  for (std::size_t k = 1; k + 1 < g.y.size(); ++k) {
    const double u = probe.at(0.5 * kCavityL, g.y[k] * kCavityL) / kCavityU;
    e.u = std::max(e.u, std::abs(u - g.u[k]));
    if (print) std::printf("  y/L = %.4f  u/U = %+.5f  Ghia %+.5f  diff %+.5f\n", g.y[k], u, g.u[k], u - g.u[k]);
  }
  probe.set_field(ps.v);
  for (std::size_t k = 1; k + 1 < g.x.size(); ++k) {
    const double v = probe.at(g.x[k] * kCavityL, 0.5 * kCavityL) / kCavityU;
    e.v = std::max(e.v, std::abs(v - g.v[k]));
    if (print) std::printf("  x/L = %.4f  v/U = %+.5f  Ghia %+.5f  diff %+.5f\n", g.x[k], v, g.v[k], v - g.v[k]);
  }
  return e;
}

}  // namespace boilcht::fluid::testing
