// Experimental driver (to be replaced by the test).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "boilcht/fluid/fluid.hpp"

using namespace boilcht::fluid;

namespace {

struct Circle {
  double xc = 0.0, yc = 0.0, r = 0.0;
  std::size_t points = 0;
};

// Kasa algebraic fit: min Σ (x² + y² + D x + E y + F)².
Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  std::array<double, 9> a{};
  std::array<double, 3> b{};
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double v[3] = {x[k], y[k], 1.0}, rhs = -(x[k] * x[k] + y[k] * y[k]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[3 * i + j] += v[i] * v[j];
      b[i] += v[i] * rhs;
    }
  }
  auto det3 = [](const std::array<double, 9>& m) {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
  };
  const double d = det3(a);
  double s[3];
  for (int c = 0; c < 3; ++c) {
    std::array<double, 9> m = a;
    for (int r = 0; r < 3; ++r) m[3 * r + c] = b[r];
    s[c] = det3(m) / d;
  }
  Circle out;
  out.xc = -0.5 * s[0];
  out.yc = -0.5 * s[1];
  out.r = std::sqrt(out.xc * out.xc + out.yc * out.yc - s[2]);
  out.points = x.size();
  return out;
}

// Interface points: midpoints of liquid–vapour fluid pairs closer than 1.5 Δr, above y_min.
Circle interface_circle(const ParticleSet& p, double dr, double y_min) {
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || p.phase[i] != Phase::liquid) continue;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.kind[j] != Kind::fluid || p.phase[j] != Phase::vapour) continue;
      if (std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) >= 1.5 * dr) continue;
      const double mx = 0.5 * (p.x[i] + p.x[j]), my = 0.5 * (p.y[i] + p.y[j]);
      if (my < y_min) continue;
      xs.push_back(mx);
      ys.push_back(my);
    }
  }
  return fit_circle(xs, ys);
}

}  // namespace

TEST(ContactAngle, Explore) {
  const double theta = std::atof(std::getenv("CA_THETA") ? std::getenv("CA_THETA") : "45");
  const int steps = std::atoi(std::getenv("CA_STEPS") ? std::getenv("CA_STEPS") : "2000");
  const double mu_l = std::atof(std::getenv("CA_MU") ? std::getenv("CA_MU") : "2.8165796231786026e-4");
  const double radius = 0.5e-3, dr = radius / 10.0, t_sat = 373.12429603877786;
  const double width = 6.0 * radius, height = 3.0 * radius;
  FluidConfig c;
  c.domain = {0.0, 0.0, width, height};
  c.bottom.present = c.top.present = c.left.present = c.right.present = true;
  c.gravity_y_m_s2 = 0.0;
  c.liquid = {958.3674966784074, mu_l, 0.6772008002788759, 4215.644106850009, 1543.0};
  c.free_surface_detection = false;
  c.spacing_m = dr;
  c.threads = 1;
  c.contact_angle_deg = theta;
  if (std::getenv("CA_RATIO")) c.vapour.density_kg_m3 = c.liquid.density_kg_m3 / std::atof(std::getenv("CA_RATIO"));
  if (std::getenv("CA_SIGMA")) c.surface_tension_N_m = std::atof(std::getenv("CA_SIGMA"));
  if (std::getenv("CA_WALLS")) c.wall_pressure = std::getenv("CA_WALLS");
  if (std::getenv("CA_SLIP")) c.wall_kind = WallKind::free_slip;
  FluidBlock bubble;
  bubble.shape = FluidBlock::Shape::circle;
  bubble.centre_x_m = 0.5 * width;
  bubble.centre_y_m = 0.0;
  bubble.radius_m = radius;
  bubble.phase = Phase::vapour;
  bubble.temperature_K = t_sat;
  FluidBlock pool;
  pool.region = {0.0, 0.0, width, height};
  pool.temperature_K = t_sat;
  c.blocks = {bubble, pool};
  FluidSolver s(c);
  const ParticleSet& p = s.particles();
  for (int k = 0; k <= steps; ++k) {
    if (k >= (std::getenv("CA_FROM") ? std::atoi(std::getenv("CA_FROM")) : 0) && k % (std::getenv("CA_EVERY") ? std::atoi(std::getenv("CA_EVERY")) : 100) == 0) {
      const Circle all = interface_circle(p, dr, 0.0), up = interface_circle(p, dr, 2.1 * dr);
      double umax = 0.0;
      std::size_t imax = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (p.kind[i] == Kind::fluid && std::hypot(p.u[i], p.v[i]) > umax) {
          umax = std::hypot(p.u[i], p.v[i]);
          imax = i;
        }
      std::printf("   umax at %zu ph%d (%.2f, %.2f) dr from contact point, kappa R %.3f P %.2f u %.3e %.3e\n", imax,
                  int(p.phase[imax]), (p.x[imax] - 0.5 * width - radius) / dr, p.y[imax] / dr,
                  p.curvature[imax] * radius, p.pressure[imax], p.u[imax], p.v[imax]);
      std::printf("step %5d t %.4e  all: R %.3f h %.3f th %.2f | y>re: R %.3f h %.3f th %.2f | umax %.3e\n", k,
                  s.time_s(), all.r / radius, all.yc / radius, std::acos(all.yc / all.r) * 180 / std::numbers::pi,
                  up.r / radius, up.yc / radius, std::acos(up.yc / up.r) * 180 / std::numbers::pi, umax);
      std::fflush(stdout);
    }
    if (k < steps) {
      try {
        s.step(s.max_dt());
      } catch (const std::exception& e) {
        std::printf("%s\n", e.what());
        for (std::size_t i = 0; i < p.size(); ++i)
          if (std::abs(p.x[i] - 0.5 * width - radius) < 3.1 * dr && p.y[i] < 3.1 * dr)
            std::printf("%4zu k%d ph%d x %6.2f y %6.2f  kappa*R %9.3f  P %9.2f  u %9.3e v %9.3e\n", i, int(p.kind[i]),
                        int(p.phase[i]), (p.x[i] - 0.5 * width - radius) / dr, p.y[i] / dr, p.curvature[i] * radius,
                        p.pressure[i], p.u[i], p.v[i]);
        FAIL();
      }
    }
  }
}
