// The boiling curve: a heat-transfer law q(T_w, t) at the heater's wetted face for water at 1 atm,
// the cheap fidelity rung of a power-excursion study (issue [wall-model]). The heater integrates
// it implicitly (heater::FaceLaw: q and dq/dT_w in its Jacobian); it knows nothing of regimes.
//
// Water's properties: boilcht::fluid::water (saturation: IAPWS-95 row; liquid and steam tables).
// Regimes, in order of wall temperature (ΔT = T_w − T_sat, ΔT_l = T_w − T_liquid):
//  single phase   q_sp = max(natural convection, transient conduction)
//    natural convection, Lloyd & Moran (1974), heated plate facing up (Incropera eqs. 9.30–9.31):
//      Nu_L = max(0.54 Ra^1/4, 0.15 Ra^1/3), L = A/P = width/2, liquid properties at (T_w + T_l)/2
//    transient conduction into semi-infinite liquid under a surface flux q0 e^{t/τ}
//      (verification.md §5.2): q = k_l ΔT_l / (√(α_l τ) erf √(t/τ)); for any other power shape the
//      constant-flux limit τ → ∞, q = (√π/2) k_l ΔT_l / √(α_l t); bulk-liquid properties
//  onset  where the single-phase curve meets the onset criterion q_ONB(ΔT), which gives the
//      transient onset of verification.md §6 through the thermal layer δ_t = k_l ΔT_l / q_sp:
//    Bergles & Rohsenow (1964): q_ONB = 1082 p^1.156 (1.8 ΔT)^(2.16 / p^0.0234), p in bar
//    Davis & Anderson (1966):   q_ONB = k_l ρ_v h_fg ΔT² / (8 σ T_sat)
//  nucleate  Rohsenow (1952) q_B = μ_l h_fg √(g Δρ/σ) [c_pl ΔT / (C_sf h_fg Pr_l^n)]³, joined to
//      the single-phase curve by the partial-boiling interpolation of Bergles & Rohsenow (1964):
//      q = √(q_sp² + (q_B − q_B,ONB)²), equal to q_sp at onset
//  critical heat flux  C ρ_v h_fg [σ g Δρ / ρ_v²]^1/4, C = π/24 (Zuber 1959) or 0.149 (Lienhard &
//      Dhir 1973), times the subcooling factor of Ivey & Morris (1962),
//      1 + 0.1 (ρ_l/ρ_v)^0.75 c_pl (T_sat − T_l)/h_fg
//  transition  log q linear in log ΔT from the peak (CHF) to the minimum film-boiling point
//  film  Berenson (1961): h = 0.425 [k_v³ ρ_v Δρ g h'_fg / (μ_v ΔT l₀)]^1/4, h'_fg = h_fg + 0.5 c_pv ΔT,
//      l₀ = √(σ/(g Δρ)), vapour properties at (T_w + T_sat)/2 (verification.md §1.1)
//  minimum heat flux  Zuber–Berenson q_min = 0.09 ρ_v h_fg [σ g Δρ / (ρ_l + ρ_v)²]^1/4; the
//      minimum film-boiling point is where Berenson's film curve carries q_min
// When the single-phase flux at onset already exceeds CHF (very rapid ramps) the peak is the onset
// itself and the wall goes straight into transition (or film). Hysteresis: a face that has
// reached film boiling stays on the film branch until it cools below the minimum film-boiling
// point (remember()).
#pragma once

#include <boilcht/fluid/water_properties.hpp>
#include <boilcht/heater/heater.hpp>

#include <limits>
#include <vector>

namespace boilcht::coupling {

// Limit of superheat at 1 atm (the water module's, Lienhard 1976).
inline constexpr double kLimitOfSuperheat1atm_K = fluid::water::kLimitOfSuperheat1atm_K;

enum class OnsetCriterion { bergles_rohsenow_1964, davis_anderson_1966 };
enum class CriticalHeatFluxModel { zuber_1959, lienhard_dhir_1973 };
enum class SubcoolingFactor { none, ivey_morris_1962 };
enum class BoilingMode { conduction, natural_convection, nucleate, transition, film };

// The timeseries spelling of a mode (interface.md: boiling_mode).
const char* boiling_mode_name(BoilingMode mode);

struct BoilingCurveConfig {
  double liquid_temperature_K = 300.15;  // bulk liquid, at most T_sat
  double heater_width_m = 0.0;           // the wetted strip; natural-convection length width/2
  // Exponential power period τ (transient conduction); infinity for every other power shape.
  double heating_period_s = std::numeric_limits<double>::infinity();
  OnsetCriterion onset = OnsetCriterion::bergles_rohsenow_1964;
  CriticalHeatFluxModel critical_heat_flux = CriticalHeatFluxModel::zuber_1959;
  SubcoolingFactor subcooling = SubcoolingFactor::ivey_morris_1962;
  double rohsenow_surface_constant = 0.013;  // C_sf, water on platinum (Incropera Table 10.1)
  double rohsenow_prandtl_exponent = 1.0;    // n, water
};

// The curve's corner points at one time (the single-phase part depends on time).
struct CurveAnchors {
  double conduction_htc_W_m2K = 0.0;     // transient conduction k_l / δ
  double onset_K = 0.0;                  // T_ONB (infinite: no onset below 2000 K of superheat)
  double onset_boiling_flux_W_m2 = 0.0;  // q_B(T_ONB), Rohsenow at onset
  double peak_K = 0.0;                   // end of nucleate boiling
  double peak_flux_W_m2 = 0.0;           // CHF, or q_sp at onset when that is larger
  double critical_heat_flux_W_m2 = 0.0;
  double minimum_film_K = 0.0;           // T_MFB
  double minimum_flux_W_m2 = 0.0;        // q_min
  double film_K = 0.0;                   // start of the film branch on heating: max(peak, T_MFB)
};

struct BoilingPoint {
  double flux_W_m2 = 0.0;       // positive from wall to liquid
  double dflux_dT_W_m2K = 0.0;  // d q / d T_w
  BoilingMode mode = BoilingMode::conduction;
};

class BoilingCurve final : public heater::FaceLaw {
 public:
  // faces: number of wetted-face cells (each keeps its own film memory). Throws
  // std::invalid_argument on a configuration outside the model's range.
  BoilingCurve(const BoilingCurveConfig& config, int faces);

  bool evaluate(double t_s, const double* face_temperature_K, int faces, double* flux_W_m2,
                double* dflux_dT_W_m2K) const override;

  // The curve at one wall temperature and time; face >= 0 applies that face's film memory.
  BoilingPoint at(double wall_temperature_K, double t_s, int face = -1) const;
  CurveAnchors anchors(double t_s) const;

  // History, after each accepted advance: faces at or above the film branch enter film memory,
  // faces below the minimum film-boiling point leave it.
  void remember(const std::vector<double>& face_temperature_K, double t_s);
  bool in_film_memory(int face) const { return in_film_[static_cast<std::size_t>(face)] != 0; }

  const BoilingCurveConfig& config() const { return config_; }
  const fluid::water::Saturation& saturation() const { return sat_; }
  double bulk_liquid_conductivity_W_mK() const;  // at liquid_temperature_K (table held at 370 K)

 private:
  template <class S>
  S flux(const S& wall_temperature_K, const CurveAnchors& a, bool film_memory, BoilingMode& mode) const;
  template <class S>
  S single_phase(const S& wall_temperature_K, double conduction_htc, bool& conduction) const;
  template <class S>
  S nucleate_boiling(const S& wall_temperature_K) const;
  template <class S>
  S film_boiling(const S& wall_temperature_K) const;
  double onset_flux(double superheat_K) const;
  double conduction_htc(double t_s) const;

  BoilingCurveConfig config_;
  const fluid::water::Saturation& sat_ = fluid::water::kSaturation1atm;
  double critical_heat_flux_ = 0.0;
  double minimum_flux_ = 0.0;
  double minimum_film_K_ = 0.0;
  std::vector<char> in_film_;
  mutable double cached_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable CurveAnchors cached_;
};

}  // namespace boilcht::coupling
