// Internal: the semi-discrete conduction problem dy/dt = f(t, y) of the heater and its Jacobian.
//
// State y (the CVODE vector), laid out so that every Jacobian entry lies within nx of the
// diagonal (the band solver then needs bandwidths nx only):
//   [ E_bottom,i (nx) | theta_c = T_c - T0 (cells) | E_top,i (nx) | E_generated (1) ]
// theta is the rise above the initial temperature: CVODE's rtol then acts on the rise rather
// than on absolute kelvins, and the stored energy sum C_c theta_c loses no digits to T0.
// E_* are the cumulative energies (J/m) through each bottom/top face cell and generated: their
// rates are exact linear functions of theta, so w = (1, C_c, 1, -1) satisfies w^T f = 0 and
// w^T J = 0 identically, and BDF with a direct linear solve keeps the energy invariant
// generated - stored - out to round-off (a linear invariant survives every Newton iteration).
// A face law on the top face (bc = law) keeps this: its flux enters a cell row and its energy row
// with the same value, and its derivative enters both Jacobian rows with the same value.
#pragma once

#include <vector>

#include "boilcht/heater/heater.hpp"
#include "csc_matrix.hpp"

namespace boilcht::heater {

struct StateLayout {
  int nx = 0;
  int cells = 0;
  int bottom_energy(int i) const { return i; }
  int theta(int c) const { return nx + c; }
  int top_energy(int i) const { return nx + cells + i; }
  int generated() const { return 2 * nx + cells; }
  int size() const { return 2 * nx + cells + 1; }
};

// Conductance (W/m K per metre of depth) between two cell centres through a shared face of
// length face_length_m: the two half-cell resistances in series (harmonic mean of k),
// G = L / (d1 / 2k1 + d2 / 2k2).
double series_conductance(double face_length_m, double d1_m, double k1, double d2_m, double k2);

// Face between cells a and b: heat flow a -> b is G (theta_a - theta_b), W/m.
struct InteriorFace {
  int a;
  int b;
  double conductance;
};

// Boundary face of cell `cell`: heat out of the heater = G (theta - theta_ref) + prescribed.
//  temperature Tw : G = dx / (d/2k),           theta_ref = Tw - T0
//  convection h   : G = dx / (1/h + d/2k),     theta_ref = T_inf - T0
//  heat flux q    : G = 0,  prescribed = q dx  (also: coupled, with q per cell)
//  face law       : G = 0,  heat out = q(T_face, t) dx, T_face from T_face + q d/2k = T_c
struct BoundaryFace {
  int cell;
  double conductance;
  double theta_ref;
  double prescribed_W_m;
  double length_m;          // dx
  double half_resistance;   // d / 2k, m^2 K / W: face temperature = T_c - q'' d/2k
};

class ConductionOperator {
 public:
  ConductionOperator(const HeaterConfig& config, const HeaterMesh& mesh);

  const StateLayout& layout() const { return layout_; }

  // ydot = f(t, y) for the power density q''' (W/m^3) at time t. No allocation. False when the
  // face law cannot be evaluated at this state (a recoverable failure for CVODE).
  bool rates(double t, double q_W_m3, const double* y, double* ydot) const;

  // df/dy. Without a face law it is constant (properties do not depend on temperature) and
  // assembled once; with one, refresh_face_law_jacobian rewrites the top cells' entries.
  const CscMatrix& jacobian() const { return jacobian_; }
  bool refresh_face_law_jacobian(double t, const double* y);

  // Coupled top face: heat flux per top cell (W/m^2, positive out of the heater).
  void set_top_prescribed_flux(const std::vector<double>& flux_W_m2);
  // Law top face (bc = law): not owned.
  void set_top_face_law(const FaceLaw& law) { law_ = &law; }
  bool has_face_law() const { return law_ != nullptr; }
  bool face_law_top() const { return law_face_; }  // top.bc == law (with or without a law set yet)

  // Heat flux out through every top face cell at (t, y), W/m^2; the face temperature alongside.
  // Throws SolverFailure when the face law cannot be evaluated there.
  const std::vector<double>& top_flux_out(double t, const double* y) const;
  const std::vector<double>& top_face_temperature(double t, const double* y) const;
  const std::vector<BoundaryFace>& top_faces() const { return top_; }
  const std::vector<BoundaryFace>& bottom_faces() const { return bottom_; }
  const std::vector<InteriorFace>& interior_faces() const { return faces_; }

  const std::vector<double>& capacity() const { return capacity_; }  // rho c A, J/(m K)
  const std::vector<double>& area() const { return area_; }          // m^2 per m
  double total_capacity() const { return total_capacity_; }
  double heated_area() const { return heated_area_; }
  double initial_temperature() const { return t0_; }

 private:
  void add_boundary(std::vector<BoundaryFace>& out, const FaceConfig& face, int row,
                    const HeaterConfig& config, const HeaterMesh& mesh);
  void assemble_jacobian();
  // Face law: solves T_f + R q(T_f, t) = T_c on every top face (Newton, all faces at once) and
  // leaves q, T_f and dq/dT_c = q'/(1 + R q') in the law_* arrays. False when it cannot.
  bool solve_face_law(double t, const double* theta) const;

  StateLayout layout_;
  double t0_ = 0.0;
  std::vector<double> capacity_;
  std::vector<double> inv_capacity_;
  std::vector<double> area_;
  std::vector<double> heated_area_of_cell_;  // A_c for heated cells, 0 otherwise
  double heated_area_ = 0.0;
  double total_capacity_ = 0.0;
  std::vector<InteriorFace> faces_;
  std::vector<BoundaryFace> top_;
  std::vector<BoundaryFace> bottom_;
  CscMatrix jacobian_;
  bool law_face_ = false;                 // top.bc == law
  const FaceLaw* law_ = nullptr;
  std::vector<std::int64_t> law_cell_entry_;    // position of (theta_c, theta_c) per top face
  std::vector<std::int64_t> law_energy_entry_;  // position of (E_top,i, theta_c)
  std::vector<double> law_cell_base_;           // (theta_c, theta_c) without the face
  // Scratch of the face solve (one value per top face), reused so no call allocates.
  mutable std::vector<double> law_face_T_, law_q_, law_dq_dT_, law_dq_dTc_, face_temperature_;
  mutable std::vector<double> face_out_;
};

}  // namespace boilcht::heater
