// Cell-centred finite volumes for rho c dT/dt = div(k grad T) + q''' on the layered rectangle.
// Per cell c (area A_c = dx dy per metre of depth):
//   C_c dtheta_c/dt = q''' A_c [heated] - sum_faces G (theta_c - theta_nb) - boundary heat out
// with series (harmonic) conductances, so the flux is continuous across layer interfaces and
// cells of different sizes (Patankar 1980, sec. 4.2-3).
#include "conduction_operator.hpp"

#include <algorithm>
#include <stdexcept>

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

double ConductionOperator::top_heat_out(int i, const double* y) const {
  const BoundaryFace& b = top_[i];
  return b.conductance * (y[layout_.theta(b.cell)] - b.theta_ref) + b.prescribed_W_m;
}

void ConductionOperator::rates(double q_W_m3, const double* y, double* ydot) const {
  const StateLayout& L = layout_;
  const double* theta = y + L.theta(0);
  double* dtheta = ydot + L.theta(0);
  const int cells = L.cells;
  // Net heat into each cell, W/m; divided by its capacity at the end.
  for (int c = 0; c < cells; ++c) dtheta[c] = q_W_m3 * heated_area_of_cell_[c];
  for (const InteriorFace& f : faces_) {
    const double flow = f.conductance * (theta[f.a] - theta[f.b]);
    dtheta[f.a] -= flow;
    dtheta[f.b] += flow;
  }
  for (int i = 0; i < L.nx; ++i) {
    const BoundaryFace& t = top_[i];
    const double out_t = t.conductance * (theta[t.cell] - t.theta_ref) + t.prescribed_W_m;
    dtheta[t.cell] -= out_t;
    ydot[L.top_energy(i)] = out_t;
    const BoundaryFace& b = bottom_[i];
    const double out_b = b.conductance * (theta[b.cell] - b.theta_ref) + b.prescribed_W_m;
    dtheta[b.cell] -= out_b;
    ydot[L.bottom_energy(i)] = out_b;
  }
  for (int c = 0; c < cells; ++c) dtheta[c] *= inv_capacity_[c];
  ydot[L.generated()] = q_W_m3 * heated_area_;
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
  }
  jacobian_ = assemble_csc(L.size(), std::move(t));
}

}  // namespace boilcht::heater
