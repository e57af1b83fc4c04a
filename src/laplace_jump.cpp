#include "laplace_jump.hpp"

#include <algorithm>
#include <cmath>

namespace boilcht {

std::optional<LaplaceJump> LaplaceJump::for_scene(const fluid::FluidConfig& c, double end_time_s) {
  if (c.gravity_x_m_s2 != 0.0 || c.gravity_y_m_s2 != 0.0 || c.surface_tension_N_m <= 0.0) return std::nullopt;
  const fluid::FluidBlock* disc = nullptr;
  for (const fluid::FluidBlock& b : c.blocks) {
    if (b.phase != fluid::Phase::vapour) continue;
    if (disc || b.shape != fluid::FluidBlock::Shape::circle) return std::nullopt;
    disc = &b;
  }
  if (!disc) return std::nullopt;
  const fluid::Rect& d = c.domain;
  const double r = disc->radius_m;
  if (disc->centre_x_m - r < d.x_min || disc->centre_x_m + r > d.x_max || disc->centre_y_m - r < d.y_min ||
      disc->centre_y_m + r > d.y_max)
    return std::nullopt;
  LaplaceJump j;
  j.cx_ = disc->centre_x_m;
  j.cy_ = disc->centre_y_m;
  j.radius_ = r;
  j.sigma_ = c.surface_tension_N_m;
  j.viscosity_ = c.liquid.viscosity_Pa_s;
  j.half_time_s_ = 0.5 * end_time_s;
  return j;
}

void LaplaceJump::note(double t_s, const fluid::ParticleSet& p) {
  ca_end_ = viscosity_ * fluid::largest_fluid_speed(p) / sigma_;
  if (t_s <= half_time_s_) return;
  ca_max_ = std::max(ca_max_, ca_end_);
  double inside = 0.0, outside = 0.0;
  long n_in = 0, n_out = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != fluid::Kind::fluid) continue;
    const double rc = std::hypot(p.x[i] - cx_, p.y[i] - cy_);
    if (p.phase[i] == fluid::Phase::vapour && rc < 0.5 * radius_) inside += p.pressure[i], ++n_in;
    if (p.phase[i] == fluid::Phase::liquid && rc > 1.5 * radius_ && rc < 1.9 * radius_) outside += p.pressure[i], ++n_out;
  }
  if (n_in == 0 || n_out == 0) return;
  jump_sum_Pa_ += inside / static_cast<double>(n_in) - outside / static_cast<double>(n_out);
  ++samples_;
}

void LaplaceJump::summarise(output::Summary& summary) const {
  const double expected = sigma_ / radius_;
  const double jump = samples_ > 0 ? jump_sum_Pa_ / static_cast<double>(samples_) : std::nan("");
  summary.set("laplace_jump_Pa", jump);
  summary.set("laplace_jump_expected_Pa", expected);
  summary.set("laplace_jump_rel_error", jump / expected - 1.0);
  summary.set("parasitic_capillary_number", ca_end_);
  summary.set("parasitic_capillary_number_max", ca_max_);
}

}  // namespace boilcht
