// Cell-centred finite volumes for rho c dT/dt = div(k grad T) + q''' on the layered rectangle.
// Per cell c (area A_c = dx dy per metre of depth):
//   C_c dtheta_c/dt = q''' A_c [heated] - sum_faces G (theta_c - theta_nb) - boundary heat out
// with series (harmonic) conductances, so the flux is continuous across layer interfaces and
// cells of different sizes (Patankar 1980, sec. 4.2-3).
#include "conduction_operator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config_checks.hpp"

namespace boilcht::heater {

double series_conductance(double face_length_m, double d1_m, double k1, double d2_m, double k2) {
  return face_length_m / (0.5 * d1_m / k1 + 0.5 * d2_m / k2);
}

ConductionOperator::ConductionOperator(const HeaterConfig& config, const HeaterMesh& mesh) {
  const int nx = mesh.nx;
  const int ny = mesh.ny;
  layout_.nx = nx;
  layout_.cells = mesh.cells();
  t0_ = config.initial_temperature_K;

  const auto n = static_cast<std::size_t>(mesh.cells());
  capacity_.resize(n);
  inv_capacity_.resize(n);
  area_.resize(n);
  heated_area_of_cell_.resize(n);
  for (int j = 0; j < ny; ++j) {
    const Layer& layer = config.layers[mesh.layer_of_row[j]];
    const double dy = mesh.y_faces_m[j + 1] - mesh.y_faces_m[j];
    for (int i = 0; i < nx; ++i) {
      const int c = mesh.cell(i, j);
      const double a = (mesh.x_faces_m[i + 1] - mesh.x_faces_m[i]) * dy;
      area_[c] = a;
      capacity_[c] = layer.density_kg_m3 * layer.specific_heat_J_kgK * a;
      inv_capacity_[c] = 1.0 / capacity_[c];
      heated_area_of_cell_[c] = layer.heated ? a : 0.0;
      heated_area_ += heated_area_of_cell_[c];
      total_capacity_ += capacity_[c];
    }
  }

  // Interior faces: x-direction within a row (same layer), y-direction between rows.
  for (int j = 0; j < ny; ++j) {
    const Layer& lj = config.layers[mesh.layer_of_row[j]];
    const double dy = mesh.y_faces_m[j + 1] - mesh.y_faces_m[j];
    for (int i = 0; i + 1 < nx; ++i) {
      const double dxa = mesh.x_faces_m[i + 1] - mesh.x_faces_m[i];
      const double dxb = mesh.x_faces_m[i + 2] - mesh.x_faces_m[i + 1];
      faces_.push_back({mesh.cell(i, j), mesh.cell(i + 1, j),
                        series_conductance(dy, dxa, lj.conductivity_W_mK, dxb, lj.conductivity_W_mK)});
    }
    if (config.periodic_sides && nx >= 2) {
      // The side faces x = 0 and x = W are one face: cell (nx-1, j) touches cell (0, j).
      const double dxa = mesh.x_faces_m[nx] - mesh.x_faces_m[nx - 1];
      const double dxb = mesh.x_faces_m[1] - mesh.x_faces_m[0];
      faces_.push_back({mesh.cell(nx - 1, j), mesh.cell(0, j),
                        series_conductance(dy, dxa, lj.conductivity_W_mK, dxb, lj.conductivity_W_mK)});
    }
    if (j + 1 < ny) {
      const Layer& lu = config.layers[mesh.layer_of_row[j + 1]];
      const double dyu = mesh.y_faces_m[j + 2] - mesh.y_faces_m[j + 1];
      for (int i = 0; i < nx; ++i) {
        const double dx = mesh.x_faces_m[i + 1] - mesh.x_faces_m[i];
        faces_.push_back({mesh.cell(i, j), mesh.cell(i, j + 1),
                          series_conductance(dx, dy, lj.conductivity_W_mK, dyu, lu.conductivity_W_mK)});
      }
    }
  }
  add_boundary(top_, config.top, ny - 1, config, mesh);
  add_boundary(bottom_, config.bottom, 0, config, mesh);
  law_face_ = config.top.bc == FaceBc::law;
  for (auto* v : {&law_face_T_, &law_q_, &law_dq_dT_, &law_dq_dTc_, &face_temperature_, &face_out_})
    v->assign(static_cast<std::size_t>(nx), 0.0);
  for (int i = 0; i < nx; ++i) law_face_T_[i] = t0_;
  assemble_jacobian();
}

void ConductionOperator::add_boundary(std::vector<BoundaryFace>& out, const FaceConfig& face,
                                      int row, const HeaterConfig& config, const HeaterMesh& mesh) {
  const Layer& layer = config.layers[mesh.layer_of_row[row]];
  const double dy = mesh.y_faces_m[row + 1] - mesh.y_faces_m[row];
  const double half = 0.5 * dy / layer.conductivity_W_mK;
  for (int i = 0; i < mesh.nx; ++i) {
    const double dx = mesh.x_faces_m[i + 1] - mesh.x_faces_m[i];
    BoundaryFace b{mesh.cell(i, row), 0.0, 0.0, 0.0, dx, half};
    switch (face.bc) {
      case FaceBc::adiabatic:
      case FaceBc::coupled:  // flux set later by set_top_prescribed_flux (default zero)
      case FaceBc::law:      // flux from the face law, in rates()
        break;
      case FaceBc::temperature:
        b.conductance = dx / half;
        b.theta_ref = face.temperature_K - t0_;
        break;
      case FaceBc::convection:
        b.conductance = dx / (1.0 / face.htc_W_m2K + half);
        b.theta_ref = face.ambient_K - t0_;
        break;
      case FaceBc::heat_flux:
        b.prescribed_W_m = face.heat_flux_W_m2 * dx;
        break;
    }
    out.push_back(b);
  }
}

void ConductionOperator::set_top_prescribed_flux(const std::vector<double>& flux_W_m2) {
  if (flux_W_m2.size() != top_.size())
    throw std::invalid_argument("top heat flux: expected one value per top cell");
  for (std::size_t i = 0; i < top_.size(); ++i) top_[i].prescribed_W_m = flux_W_m2[i] * top_[i].length_m;
}

namespace {
// Face solve: Newton stops when every face temperature moves by less than this (K), and gives up
// after kFaceIterations (the residual is then reported as a failure, never used).
constexpr double kFaceTolerance_K = 1e-10;
constexpr int kFaceIterations = 50;
}  // namespace

bool ConductionOperator::solve_face_law(double t, const double* theta) const {
  const int nx = layout_.nx;
  if (law_ == nullptr) return false;
  // Start from the last solution (the face moves little between calls) unless it is far off.
  for (int i = 0; i < nx; ++i) {
    const double tc = t0_ + theta[top_[i].cell];
    if (!std::isfinite(tc)) return false;
    if (!std::isfinite(law_face_T_[i]) || std::abs(law_face_T_[i] - tc) > 0.5 * std::abs(tc - t0_) + 1.0)
      law_face_T_[i] = tc;
  }
  for (int it = 0; it < kFaceIterations; ++it) {
    if (!law_->evaluate(t, law_face_T_.data(), nx, law_q_.data(), law_dq_dT_.data())) return false;
    double largest = 0.0;
    for (int i = 0; i < nx; ++i) {
      const double r = top_[i].half_resistance;
      const double tc = t0_ + theta[top_[i].cell];
      const double slope = 1.0 + r * law_dq_dT_[i];
      // T_f + R q(T_f) must increase with T_f, or the face temperature is not unique.
      if (!(slope > 0.0) || !std::isfinite(law_q_[i])) return false;
      const double step = -(law_face_T_[i] + r * law_q_[i] - tc) / slope;
      law_face_T_[i] += step;
      law_q_[i] += law_dq_dT_[i] * step;  // q at the new T_f to first order in the step
      law_dq_dTc_[i] = law_dq_dT_[i] / slope;
      largest = std::max(largest, std::abs(step));
    }
    if (largest <= kFaceTolerance_K * (1.0 + std::abs(t0_))) return true;
  }
  return false;
}

const std::vector<double>& ConductionOperator::top_flux_out(double t, const double* y) const {
  if (law_face_) {
    if (!solve_face_law(t, y + layout_.theta(0)))
      throw SolverFailure("the wetted face's heat-transfer law has no solution at t = " + format_number(t) + " s", t);
    face_out_ = law_q_;
    return face_out_;
  }
  for (std::size_t i = 0; i < top_.size(); ++i) {
    const BoundaryFace& b = top_[i];
    face_out_[i] = (b.conductance * (y[layout_.theta(b.cell)] - b.theta_ref) + b.prescribed_W_m) / b.length_m;
  }
  return face_out_;
}

const std::vector<double>& ConductionOperator::top_face_temperature(double t, const double* y) const {
  const std::vector<double>& q = top_flux_out(t, y);
  if (law_face_) return law_face_T_;
  // T_face = T_c - q'' d/2k: the half-cell conduction resistance below the face.
  for (std::size_t i = 0; i < top_.size(); ++i)
    face_temperature_[i] = t0_ + y[layout_.theta(top_[i].cell)] - q[i] * top_[i].half_resistance;
  return face_temperature_;
}

bool ConductionOperator::rates(double t, double q_W_m3, const double* y, double* ydot) const {
  const StateLayout& L = layout_;
  const double* theta = y + L.theta(0);
  double* dtheta = ydot + L.theta(0);
  const int cells = L.cells;
  if (law_face_ && !solve_face_law(t, theta)) return false;
  // Net heat into each cell, W/m; divided by its capacity at the end.
  for (int c = 0; c < cells; ++c) dtheta[c] = q_W_m3 * heated_area_of_cell_[c];
  for (const InteriorFace& f : faces_) {
    const double flow = f.conductance * (theta[f.a] - theta[f.b]);
    dtheta[f.a] -= flow;
    dtheta[f.b] += flow;
  }
  for (int i = 0; i < L.nx; ++i) {
    const BoundaryFace& t_face = top_[i];
    const double out_t = law_face_ ? law_q_[i] * t_face.length_m
                                   : t_face.conductance * (theta[t_face.cell] - t_face.theta_ref) + t_face.prescribed_W_m;
    dtheta[t_face.cell] -= out_t;
    ydot[L.top_energy(i)] = out_t;
    const BoundaryFace& b = bottom_[i];
    const double out_b = b.conductance * (theta[b.cell] - b.theta_ref) + b.prescribed_W_m;
    dtheta[b.cell] -= out_b;
    ydot[L.bottom_energy(i)] = out_b;
  }
  for (int c = 0; c < cells; ++c) dtheta[c] *= inv_capacity_[c];
  ydot[L.generated()] = q_W_m3 * heated_area_;
  return true;
}

bool ConductionOperator::refresh_face_law_jacobian(double t, const double* y) {
  if (!law_face_) return true;
  if (!solve_face_law(t, y + layout_.theta(0))) return false;
  for (int i = 0; i < layout_.nx; ++i) {
    const double d_out = law_dq_dTc_[i] * top_[i].length_m;  // d(heat out)/d theta_c, W/(m K)
    jacobian_.values[static_cast<std::size_t>(law_cell_entry_[i])] =
        law_cell_base_[i] - d_out * inv_capacity_[top_[i].cell];
    jacobian_.values[static_cast<std::size_t>(law_energy_entry_[i])] = d_out;
  }
  return true;
}

void ConductionOperator::assemble_jacobian() {
  const StateLayout& L = layout_;
  std::vector<Triplet> t;
  t.reserve(4 * faces_.size() + 4 * top_.size());
  for (const InteriorFace& f : faces_) {
    const int a = L.theta(f.a);
    const int b = L.theta(f.b);
    t.push_back({a, a, -f.conductance * inv_capacity_[f.a]});
    t.push_back({a, b, f.conductance * inv_capacity_[f.a]});
    t.push_back({b, b, -f.conductance * inv_capacity_[f.b]});
    t.push_back({b, a, f.conductance * inv_capacity_[f.b]});
  }
  for (int i = 0; i < L.nx; ++i) {
    for (const auto* face : {&top_[i], &bottom_[i]}) {
      if (face->conductance == 0.0) continue;
      const int c = L.theta(face->cell);
      const int e = face == &top_[i] ? L.top_energy(i) : L.bottom_energy(i);
      t.push_back({c, c, -face->conductance * inv_capacity_[face->cell]});
      t.push_back({e, c, face->conductance});  // d(heat out)/d theta: the energy rows
    }
    // A face law's entries change with the state: keep them in the pattern (zero for now).
    if (law_face_) t.push_back({L.top_energy(i), L.theta(top_[i].cell), 0.0});
  }
  jacobian_ = assemble_csc(L.size(), std::move(t));
  if (!law_face_) return;
  const auto entry = [&](std::int64_t row, std::int64_t col) {
    for (auto k = jacobian_.col_ptr[col]; k < jacobian_.col_ptr[col + 1]; ++k)
      if (jacobian_.row_idx[k] == row) return k;
    throw std::logic_error("face law: Jacobian entry missing from the pattern");
  };
  for (int i = 0; i < L.nx; ++i) {
    const int c = L.theta(top_[i].cell);
    law_cell_entry_.push_back(entry(c, c));
    law_energy_entry_.push_back(entry(L.top_energy(i), c));
    law_cell_base_.push_back(jacobian_.values[static_cast<std::size_t>(law_cell_entry_.back())]);
  }
}

}  // namespace boilcht::heater
