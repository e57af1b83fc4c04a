#include "particles/setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <string>

#include "particles/kernel.hpp"
#include "particles/spacing_field.hpp"

namespace boilcht::fluid {

// Value-initialised new entries: 0, and the first enumerator (liquid, fluid, none, adiabatic).
void ParticleSet::resize(std::size_t n) {
  for_each_array([n](auto& a) { a.resize(n); });
}

void ParticleSet::set_phase(std::size_t i, Phase p, const PhaseProperties& properties) {
  phase[i] = p;
  density[i] = properties.density_kg_m3;
  mass[i] = density[i] * spacing[i] * spacing[i];
  viscosity[i] = properties.viscosity_Pa_s;
  conductivity[i] = properties.conductivity_W_mK;
  specific_heat[i] = properties.specific_heat_J_kgK;
  sound_speed[i] = properties.sound_speed_m_s;
}

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError("fluid: " + what);
}
bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }
// The key's value must lie in its interval of config_limits.hpp.
void require_in(double v, const Interval& range, const char* key) {
  if (!range.contains(v))
    throw ConfigError("fluid: " + std::string(key) + " must lie in " + range.text() + " (got " + std::to_string(v) + ")");
}
bool graded(const FluidConfig& c) { return c.spacing_field.kind == SpacingLayout::graded; }
GradedSpacing graded_spec(const FluidConfig& c) {
  return {c.spacing_m, c.spacing_field.spacing_max_m, c.spacing_field.growth_ratio};
}
}  // namespace

double film_surface_y(const FluidBlock& film, const Rect& domain, double x) {
  const double phase = std::numbers::pi * (x - domain.x_min) / (domain.x_max - domain.x_min);
  return domain.y_min + film.film_height_m + film.film_amplitude_m * (std::cos(2.0 * phase) + std::sin(phase));
}

double film_area_m2(const FluidBlock& film, const Rect& domain) {
  return (domain.x_max - domain.x_min) * (film.film_height_m + 2.0 * film.film_amplitude_m / std::numbers::pi);
}

bool block_contains(const FluidBlock& b, const Rect& domain, double x, double y) {
  switch (b.shape) {
    case FluidBlock::Shape::circle: return std::hypot(x - b.centre_x_m, y - b.centre_y_m) < b.radius_m;
    case FluidBlock::Shape::film:
      return x > domain.x_min && x < domain.x_max && y > domain.y_min && y < film_surface_y(b, domain, x);
    case FluidBlock::Shape::rectangle: break;
  }
  return x > b.region.x_min && x < b.region.x_max && y > b.region.y_min && y < b.region.y_max;
}

void validate(const FluidConfig& c) {
  const Rect& d = c.domain;
  require(std::isfinite(d.x_min) && std::isfinite(d.x_max) && d.x_max > d.x_min &&
              std::isfinite(d.y_min) && std::isfinite(d.y_max) && d.y_max > d.y_min,
          "domain must be a non-empty rectangle");
  require(positive_finite(c.spacing_m), "spacing_m must be > 0");
  require_in(c.re_number_density, limits::kernel_radius_ratio, "re_number_density");
  require_in(c.re_laplacian, limits::kernel_radius_ratio, "re_laplacian");
  if (c.re_source_density) {
    require_in(*c.re_source_density, limits::kernel_radius_ratio, "re_source_density");
    require(*c.re_source_density <= c.re_number_density, "re_source_density must not exceed re_number_density");
  }
  if (graded(c)) require_in(c.spacing_field.growth_ratio, limits::growth_ratio, "spacing_field.growth_ratio");
  require_in(c.free_surface.beta, limits::surface_beta, "free_surface.beta");
  require_in(c.free_surface.asymmetry, limits::surface_asymmetry, "free_surface.asymmetry");
  require_in(c.free_surface.asymmetry_min, limits::surface_asymmetry_min, "free_surface.asymmetry_min");
  require_in(c.free_surface.beta_isolated, limits::surface_beta_isolated, "free_surface.beta_isolated");
  require(c.free_surface.beta_isolated <= c.free_surface.beta, "free_surface.beta_isolated must not exceed free_surface.beta");
  for (const PhaseProperties* p : {&c.liquid, &c.vapour})
    require(positive_finite(p->density_kg_m3) && positive_finite(p->viscosity_Pa_s) &&
                positive_finite(p->conductivity_W_mK) && positive_finite(p->specific_heat_J_kgK) &&
                positive_finite(p->sound_speed_m_s),
            std::string(p == &c.liquid ? "liquid" : "vapour") + " properties must be > 0");
  require(std::isfinite(c.surface_tension_N_m) && c.surface_tension_N_m >= 0.0,
          "surface_tension_N_m must be >= 0");
  if (c.contact_angle_deg != 0.0) require_in(c.contact_angle_deg, limits::contact_angle_deg, "contact_angle_deg");
  require(std::isfinite(c.gravity_x_m_s2) && std::isfinite(c.gravity_y_m_s2), "gravity must be finite");
  require_in(c.pressure.source_relaxation, limits::source_relaxation, "pressure.source_relaxation");
  require_in(c.pressure.tolerance, limits::pressure_tolerance, "pressure.tolerance");
  require_in(c.pressure.max_iterations, limits::pressure_max_iterations, "pressure.max_iterations");
  require_in(c.pressure.amg_setup_interval, limits::amg_setup_interval, "pressure.amg_setup_interval");
  require_in(c.collision.distance_ratio, limits::collision_distance_ratio, "collision.distance_ratio");
  require_in(c.collision.restitution, limits::collision_restitution, "collision.restitution");
  require_in(c.time_step.courant, limits::courant, "time_step.courant");
  require_in(c.time_step.diffusion_factor, limits::diffusion_factor, "time_step.diffusion_factor");
  require_in(c.time_step.max_s, limits::positive, "time_step.max_s");
  require(c.threads >= 0, "threads must be >= 0");
  double largest = c.spacing_m;  // largest row thickness of the layout
  if (graded(c)) {
    try {
      const std::vector<double> rows = graded_rows(graded_spec(c), d.y_max - d.y_min);
      largest = *std::max_element(rows.begin(), rows.end());
    } catch (const std::invalid_argument& e) {
      throw ConfigError(std::string("fluid: spacing_field (spacing_m = Δr_min): ") + e.what());
    }
  }
  if (c.periodic_x) {
    require(!c.left.present && !c.right.present, "periodic_x excludes left and right walls");
    const double cells = (d.x_max - d.x_min) / c.spacing_m;
    require(std::abs(cells - std::round(cells)) < 1e-6 * std::max(1.0, cells),
            "periodic_x needs a domain width that is a whole number of spacings");
    require(std::round(cells) * c.spacing_m >= 2.0 * std::max(c.re_laplacian, c.re_number_density) * largest + 0.5 * largest,
            "periodic_x needs a domain width of at least two kernel radii (of the coarsest row when graded)");
  }
  require(!c.blocks.empty(), "at least one fluid block is required");
  for (const auto& b : c.blocks) {
    if (b.shape == FluidBlock::Shape::film) {
      // y_s spans [y_c, y_c + 9/8 ε] for ε ≥ 0 and [y_c + 9/8 ε, y_c] for ε < 0.
      const double low = b.film_height_m + std::min(0.0, 1.125 * b.film_amplitude_m);
      const double high = b.film_height_m + std::max(0.0, 1.125 * b.film_amplitude_m);
      require(std::isfinite(low) && std::isfinite(high) && low > 0.0 && d.y_min + high < d.y_max,
              "a film block's surface must lie inside the domain, above its bottom");
    } else if (b.shape == FluidBlock::Shape::circle) {
      require(positive_finite(b.radius_m) && std::isfinite(b.centre_x_m) && std::isfinite(b.centre_y_m),
              "circular fluid blocks need a finite centre and a radius > 0");
      // The domain's edges may cut the disc (a bubble resting on a wall is a disc segment); the
      // centre must lie in the domain, edges included.
      require(b.centre_x_m >= d.x_min - 1e-12 && b.centre_x_m <= d.x_max + 1e-12 &&
                  b.centre_y_m >= d.y_min - 1e-12 && b.centre_y_m <= d.y_max + 1e-12,
              "circular fluid blocks must have their centre inside the domain");
    } else {
      require(b.region.x_max > b.region.x_min && b.region.y_max > b.region.y_min,
              "fluid blocks must be non-empty rectangles");
      require(b.region.x_min >= d.x_min - 1e-12 && b.region.x_max <= d.x_max + 1e-12 &&
                  b.region.y_min >= d.y_min - 1e-12 && b.region.y_max <= d.y_max + 1e-12,
              "fluid blocks must lie inside the domain");
    }
    require(positive_finite(b.temperature_K), "block temperature must be > 0 K");
    const FluidBlock::RadialProfile& q = b.profile;
    if (q.radius_m.empty()) continue;
    require(b.shape == FluidBlock::Shape::circle, "a radial profile needs a circular block (its centre)");
    require(q.radius_m.size() >= 2 && q.temperature_K.size() == q.radius_m.size() &&
                (q.radial_velocity_m_s.empty() || q.radial_velocity_m_s.size() == q.radius_m.size()),
            "a radial profile needs two rows or more, with one value of each column a row");
    for (std::size_t k = 0; k < q.radius_m.size(); ++k) {
      require(q.radius_m[k] >= 0.0 && (k == 0 || q.radius_m[k] > q.radius_m[k - 1]),
              "a radial profile's radii must be >= 0 and rise strictly");
      require(positive_finite(q.temperature_K[k]), "a radial profile's temperatures must be > 0 K");
      require(q.radial_velocity_m_s.empty() || std::isfinite(q.radial_velocity_m_s[k]),
              "a radial profile's velocities must be finite");
    }
  }
  for (const WallSide* s : {&c.bottom, &c.top, &c.left, &c.right})
    require(!s->present || s->thermal == WallThermal::adiabatic || positive_finite(s->temperature_K),
            "wall temperature must be > 0 K");
  // Properties that follow T exist up to the steam table's end; a vapour block or a held wall
  // beyond it would stop the run at its first step.
  if (c.vapour_properties == VapourProperties::iapws) {
    require(c.motion == Motion::lagrangian, "vapour_properties iapws needs motion lagrangian (the convection phase "
                                            "carries temperature but not mass)");
    const double t_max = water::vapour_table_range().max_K;
    for (const auto& b : c.blocks)
      require(b.phase != Phase::vapour || b.temperature_K <= t_max,
              "a vapour block above " + std::to_string(t_max) + " K, the steam table's end (vapour_properties iapws)");
    for (const WallSide* s : {&c.bottom, &c.top, &c.left, &c.right})
      require(!s->present || s->thermal == WallThermal::adiabatic || s->temperature_K <= t_max,
              "a wall above " + std::to_string(t_max) + " K, the steam table's end (vapour_properties iapws)");
  }
}

int wall_layers(double max_ratio) { return static_cast<int>(std::floor(max_ratio - 0.25)) + 1; }

namespace {

// Appends one particle of spacing dr; solids carry the liquid's properties (the wall's own
// thermal properties live in the heater).
std::size_t add_particle(ParticleSet& ps, const FluidConfig& c, double x, double y, Kind kind,
                         Phase phase, double dr, double kmax) {
  const PhaseProperties& p = phase == Phase::vapour ? c.vapour : c.liquid;
  const std::size_t k = ps.size();
  ps.resize(k + 1);
  ps.x[k] = x;
  ps.y[k] = y;
  ps.kind[k] = kind;
  ps.spacing[k] = dr;
  ps.effective_radius[k] = kmax * dr;
  ps.set_phase(k, phase, p);
  return k;
}

// The first block that claims the site (x, y), or nullptr.
const FluidBlock* block_at(const FluidConfig& c, double x, double y) {
  for (const auto& b : c.blocks)
    if (block_contains(b, c.domain, x, y)) return &b;
  return nullptr;
}

void add_fluid(ParticleSet& ps, const FluidConfig& c, double x, double y, double dr, double kmax) {
  const FluidBlock* b = block_at(c, x, y);
  if (!b) return;
  const std::size_t k = add_particle(ps, c, x, y, Kind::fluid, b->phase, dr, kmax);
  ps.temperature[k] = b->temperature_K;
  ps.u[k] = b->velocity_x_m_s;
  ps.v[k] = b->velocity_y_m_s;
  const FluidBlock::RadialProfile& q = b->profile;
  if (q.radius_m.empty()) return;
  const double dx = x - b->centre_x_m, dy = y - b->centre_y_m, r = std::hypot(dx, dy);
  // The row pair [j−1, j] that holds r, clamped to the ends.
  const auto j = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
      std::upper_bound(q.radius_m.begin(), q.radius_m.end(), r) - q.radius_m.begin(), 1,
      static_cast<std::ptrdiff_t>(q.radius_m.size()) - 1));
  const double w = std::clamp((r - q.radius_m[j - 1]) / (q.radius_m[j] - q.radius_m[j - 1]), 0.0, 1.0);
  const auto at = [j, w](const std::vector<double>& v) { return v[j - 1] + w * (v[j] - v[j - 1]); };
  ps.temperature[k] = at(q.temperature_K);
  if (q.radial_velocity_m_s.empty() || r == 0.0) return;
  const double ur = at(q.radial_velocity_m_s);
  ps.u[k] += ur * dx / r;
  ps.v[k] += ur * dy / r;
}

// A solid particle behind `behind` sides; `owner` (first of bottom, top, left, right) gives its
// thermal condition and motion; layer 0 is the wall layer, deeper ones are dummies. A corner
// (behind > 1) has no single normal.
struct SolidSite {
  double x, y, dr;
  long layer;
  int behind;
  const WallSide* owner;
  Side side;
  double normal_x, normal_y, depth;
};

void add_solid(ParticleSet& ps, const FluidConfig& c, const SolidSite& s, double kmax) {
  const bool corner = s.behind > 1;
  const std::size_t k = add_particle(ps, c, s.x, s.y, s.layer == 0 ? Kind::wall : Kind::dummy,
                                     Phase::liquid, s.dr, kmax);
  const WallSide* owner = s.owner;
  ps.side[k] = s.side;
  ps.wall_thermal[k] = owner->thermal;
  ps.temperature[k] =
      owner->thermal == WallThermal::temperature ? owner->temperature_K : c.blocks[0].temperature_K;
  ps.wall_normal_x[k] = corner ? 0.0 : s.normal_x;
  ps.wall_normal_y[k] = corner ? 0.0 : s.normal_y;
  ps.wall_depth[k] = corner ? 0.0 : s.depth;
  const double vt = owner->tangential_velocity_m_s;
  ps.wall_u[k] = (s.side == Side::bottom || s.side == Side::top) && !corner ? vt : 0.0;
  ps.wall_v[k] = (s.side == Side::left || s.side == Side::right) && !corner ? vt : 0.0;
  ps.u[k] = ps.wall_u[k];
  ps.v[k] = ps.wall_v[k];
}

// Uniform lattice x = x_min + (i + 1/2) Δr (same in y); walls are its sites outside the domain.
ParticleSet build_lattice(const FluidConfig& c) {
  const double dr = c.spacing_m;
  const double kmax = std::max(c.re_number_density, c.re_laplacian);
  const int layers = wall_layers(kmax);
  const Rect& d = c.domain;
  const auto nx = static_cast<long>(std::ceil((d.x_max - d.x_min) / dr - 1e-9));
  const auto ny = static_cast<long>(std::ceil((d.y_max - d.y_min) / dr - 1e-9));

  ParticleSet ps;
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i) {
      const double x = d.x_min + (static_cast<double>(i) + 0.5) * dr;
      const double y = d.y_min + (static_cast<double>(j) + 0.5) * dr;
      if (x > d.x_max || y > d.y_max) continue;
      add_fluid(ps, c, x, y, dr, kmax);
    }

  const long lb = c.bottom.present ? layers : 0, lt = c.top.present ? layers : 0;
  const long ll = c.left.present ? layers : 0, lr = c.right.present ? layers : 0;
  for (long j = -lb; j < ny + lt; ++j)
    for (long i = -ll; i < nx + lr; ++i) {
      const bool below = j < 0, above = j >= ny, leftof = i < 0, rightof = i >= nx;
      if (!(below || above || leftof || rightof)) continue;
      SolidSite s{d.x_min + (static_cast<double>(i) + 0.5) * dr, d.y_min + (static_cast<double>(j) + 0.5) * dr,
                  dr, 0, 0, nullptr, Side::none, 0.0, 0.0, 0.0};
      auto consider = [&](bool is_behind, long lay, const WallSide& ws, Side side, double nxs,
                          double nys, double dep) {
        if (!is_behind) return;
        ++s.behind;
        s.layer = std::max(s.layer, lay);
        if (!s.owner) {
          s.owner = &ws;
          s.side = side;
          s.normal_x = nxs;
          s.normal_y = nys;
          s.depth = dep;
        }
      };
      consider(below, -1 - j, c.bottom, Side::bottom, 0.0, 1.0, d.y_min - s.y);
      consider(above, j - ny, c.top, Side::top, 0.0, -1.0, s.y - d.y_max);
      consider(leftof, -1 - i, c.left, Side::left, 1.0, 0.0, d.x_min - s.x);
      consider(rightof, i - nx, c.right, Side::right, -1.0, 0.0, s.x - d.x_max);
      add_solid(ps, c, s, kmax);
    }
  return ps;
}

// Graded layout (spacing_field.hpp) with rows parallel to the graded wall; distances are measured
// from that wall. The graded and the opposite wall continue the first and the last fluid row
// (same cell width and thickness) outward, into the corners of present side walls; a side wall
// continues each fluid row sideways with that row's cells. `layers` of the row's own spacing fill
// the local kernel radius, as on the lattice (wall_layers).
ParticleSet build_graded(const FluidConfig& c) {
  const double kmax = std::max(c.re_number_density, c.re_laplacian);
  const long layers = wall_layers(kmax);
  const Rect& d = c.domain;
  const double width = d.x_max - d.x_min;
  const bool from_top = c.spacing_field.wall == GradedFrom::top;
  const GradedLayout g = lay_out_graded(graded_spec(c), d.x_min, d.x_max, 0.0, d.y_max - d.y_min);
  auto y_at = [&](double distance) { return from_top ? d.y_max - distance : d.y_min + distance; };

  ParticleSet ps;
  for (std::size_t p = 0; p < g.size(); ++p) add_fluid(ps, c, g.x[p], y_at(g.y[p]), g.spacing[p], kmax);

  const std::size_t rows = g.row_thickness.size();
  std::vector<double> centre(rows);  // distance of each row's centre from the graded wall
  for (std::size_t p = 0, k = 0; k < rows; p += g.row_count[k], ++k) centre[k] = g.y[p];
  const long ll = c.left.present ? layers : 0, lr = c.right.present ? layers : 0;

  // Rows behind the graded wall (row 0) or the opposite one (last row). Bottom before top, as on
  // the lattice, so a corner belongs to the bottom or top wall.
  auto end_wall = [&](std::size_t row, bool graded_side) {
    const bool bottom = graded_side != from_top;
    const WallSide& ws = bottom ? c.bottom : c.top;
    if (!ws.present) return;
    const auto n = static_cast<long>(g.row_count[row]);
    const double h = g.row_thickness[row], sx = width / static_cast<double>(n), dr = std::sqrt(sx * h);
    const double edge = graded_side ? 0.0 : d.y_max - d.y_min;
    for (long l = 0; l < layers; ++l) {
      const double depth = (static_cast<double>(l) + 0.5) * h;
      const double y = y_at(graded_side ? -depth : edge + depth);
      for (long i = -ll; i < n + lr; ++i) {
        const long lateral = i < 0 ? -1 - i : (i >= n ? i - n : -1);
        add_solid(ps, c,
                  {d.x_min + (static_cast<double>(i) + 0.5) * sx, y, dr, std::max(l, lateral),
                   lateral >= 0 ? 2 : 1, &ws, bottom ? Side::bottom : Side::top, 0.0,
                   bottom ? 1.0 : -1.0, depth},
                  kmax);
      }
    }
  };
  if (from_top) {  // bottom first
    end_wall(rows - 1, false);
    end_wall(0, true);
  } else {
    end_wall(0, true);
    end_wall(rows - 1, false);
  }
  for (std::size_t k = 0; k < rows; ++k) {
    const double h = g.row_thickness[k], sx = width / static_cast<double>(g.row_count[k]);
    const double dr = std::sqrt(sx * h), y = y_at(centre[k]);
    for (long l = 0; l < layers; ++l) {
      const double depth = (static_cast<double>(l) + 0.5) * sx;
      if (c.left.present)
        add_solid(ps, c, {d.x_min - depth, y, dr, l, 1, &c.left, Side::left, 1.0, 0.0, depth}, kmax);
      if (c.right.present)
        add_solid(ps, c, {d.x_max + depth, y, dr, l, 1, &c.right, Side::right, -1.0, 0.0, depth}, kmax);
    }
  }
  return ps;
}

}  // namespace

ParticleSet build_particles(const FluidConfig& c) { return graded(c) ? build_graded(c) : build_lattice(c); }

}  // namespace boilcht::fluid
