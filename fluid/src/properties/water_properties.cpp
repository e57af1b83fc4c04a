// Water and steam at 1 atm (101325 Pa): the tables behind boilcht/fluid/water_properties.hpp.
// Generated from shared/reference/liquid_water_1atm.csv and steam_1atm_superheated.csv
// (IAPWS-IF97 thermodynamics, IAPWS 2008 viscosity, IAPWS 2011 conductivity, IAPWS surface tension).
#include "boilcht/fluid/water_properties.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace boilcht::fluid::water {

namespace {

// T, ρ, c_p, k, μ (SI).
struct Row {
  double T_K, density_kg_m3, specific_heat_J_kgK, conductivity_W_mK, viscosity_Pa_s;
};

// Compressed liquid, 280–370 K (liquid_water_1atm.csv).
constexpr std::array kLiquid = {
    Row{280.0, 999.910810997611, 4200.96893604151, 0.5719805289505665, 0.0014335702484970453},
    Row{290.0, 998.8024483110896, 4187.305928526692, 0.5922961926553698, 0.0010839741375533692},
    Row{293.15, 998.2060924679477, 4184.794094775543, 0.5980109948505555, 0.00100159685462303},
    Row{298.15, 997.0480319717386, 4181.896233521974, 0.6065165774657686, 0.0008900223669649679},
    Row{300.15, 996.516958272649, 4181.038206710754, 0.6097396362519268, 0.0008509056005156765},
    Row{310.0, 993.3898474501278, 4178.72653251081, 0.6242773223832514, 0.000693330421370244},
    Row{320.0, 989.4380330380527, 4178.993470638825, 0.6370091728674984, 0.0005767309454269755},
    Row{330.0, 984.801087868199, 4181.521103651419, 0.647928324763858, 0.0004891550930279336},
    Row{340.0, 979.5510293720936, 4186.189303001299, 0.6571857928052524, 0.0004216422399632895},
    Row{350.0, 973.7418052832918, 4192.9535297398725, 0.6648900688225416, 0.000368477766517026},
    Row{360.0, 967.4141385274237, 4201.8011042477765, 0.6711269208557246, 0.0003258617212326694},
    Row{370.0, 960.598492848117, 4212.751670198172, 0.6759695144988446, 0.00029117879819649605},
};
// Superheated steam, 373.15–800 K (steam_1atm_superheated.csv).
constexpr std::array kSteam = {
    Row{373.15, 0.597578562374063, 2077.26867380329, 0.024569834193074274, 1.2232255171835558e-05},
    Row{380.0, 0.5859827780779286, 2051.154003261522, 0.02513907845791458, 1.2496764427414447e-05},
    Row{390.0, 0.5699701103364331, 2026.394211817976, 0.025978983935991747, 1.2885320822534022e-05},
    Row{400.0, 0.5549215811909716, 2009.5764970646405, 0.02683027226851198, 1.3276570053653114e-05},
    Row{410.0, 0.5407314980587898, 1997.5055850781239, 0.027693606733895444, 1.3670323449116994e-05},
    Row{420.0, 0.5273141555835712, 1988.833350905794, 0.028569421809043, 1.4066396908921186e-05},
    Row{430.0, 0.5145976316897268, 1982.7875673956758, 0.029457976631850593, 1.4464612670561186e-05},
    Row{440.0, 0.5025204857028592, 1978.8331653266812, 0.030359397262226737, 1.486480012422117e-05},
    Row{450.0, 0.491029586341661, 1976.5666424460728, 0.03127370914086601, 1.5266796170998368e-05},
    Row{460.0, 0.48007853572972536, 1975.673280581813, 0.032200861895605795, 1.5670445318052352e-05},
    Row{470.0, 0.4696264754961648, 1975.9040100880102, 0.033140748318803315, 1.607559961104959e-05},
    Row{480.0, 0.4596371614984282, 1977.0601588400416, 0.03409321891917477, 1.648211846452715e-05},
    Row{490.0, 0.4500782353852792, 1978.9823825773644, 0.0350580931056261, 1.6889868429297306e-05},
    Row{500.0, 0.44092064359772765, 1981.5422965970467, 0.03603516779821919, 1.7298722922804108e-05},
    Row{510.0, 0.4321381684719245, 1984.6360347484379, 0.03702422406595916, 1.7708561939757256e-05},
    Row{520.0, 0.42370704564408035, 1988.1792438544758, 0.038025032245672045, 1.8119271754644677e-05},
    Row{530.0, 0.41560564865496985, 1992.1031679065002, 0.03903735588767812, 1.853074462385802e-05},
    Row{540.0, 0.4078142264464739, 1996.3515680691692, 0.04006095479252797, 1.8942878492529423e-05},
    Row{550.0, 0.4003146829205097, 2000.8782881190305, 0.041095587341672575, 1.935557670937223e-05},
    Row{560.0, 0.39309039028050047, 2005.6453210908867, 0.04214101227842758, 1.9768747751576418e-05},
    Row{570.0, 0.38612602976320237, 2010.6212671039384, 0.04319699006019113, 2.0182304960954856e-05},
    Row{580.0, 0.3794074547792032, 2015.7800979588742, 0.04426328387580966, 2.0596166291948616e-05},
    Row{590.0, 0.3729215725438471, 2021.1001634271954, 0.045339660401207654, 2.1010254071697895e-05},
    Row{600.0, 0.36665624108919037, 2026.563388821654, 0.04642589035038056, 2.1424494772112254e-05},
    Row{610.0, 0.3606001791681038, 2032.1546246221137, 0.04752174886645714, 2.1838818793692495e-05},
    Row{620.0, 0.3547428870416749, 2037.8611175011301, 0.04862701578791508, 2.2253160260738225e-05},
    Row{630.0, 0.3490745765155037, 2043.6720786891422, 0.049741475817537135, 2.266745682750213e-05},
    Row{640.0, 0.343586108884912, 2049.5783307170464, 0.05086491861583539, 2.308164949480949e-05},
    Row{650.0, 0.3382689396824152, 2055.572017530973, 0.05199713883608043, 2.3495682436642015e-05},
    Row{660.0, 0.3331150693071346, 2061.6463660579566, 0.053137936114462346, 2.390950283617962e-05},
    Row{670.0, 0.3281169987657275, 2067.795489714261, 0.054287115026067825, 2.432306073079929e-05},
    Row{680.0, 0.3232676898758697, 2074.0142262435375, 0.05544448501511324, 2.4736308865542942e-05},
    Row{690.0, 0.3185605293824173, 2080.298003766564, 0.056609860306096084, 2.514920255458233e-05},
    Row{700.0, 0.31398929651776, 2086.642730107046, 0.05778305980112119, 2.5561699550229438e-05},
    Row{710.0, 0.3095481336051438, 2093.0447013974845, 0.05896390696753918, 2.59737599190616e-05},
    Row{720.0, 0.3052315193596786, 2099.500526717959, 0.06015222971914775, 2.6385345924752526e-05},
    Row{730.0, 0.30103424458852823, 2106.0070661196896, 0.061347860293498764, 2.6796421917222563e-05},
    Row{740.0, 0.29695139003112764, 2112.5613798660893, 0.06255063512729246, 2.720695422774293e-05},
    Row{750.0, 0.2929783061135364, 2119.160687111266, 0.06376039473139218, 2.7616911069649896e-05},
    Row{760.0, 0.28911059441929243, 2125.8023325488007, 0.06497698356663564, 2.8026262444344796e-05},
    Row{770.0, 0.28534409070325695, 2132.4837598174327, 0.06620024992133594, 2.8434980052275648e-05},
    Row{780.0, 0.2816748492956203, 2139.202490656553, 0.06743004579113902, 2.8843037208613735e-05},
    Row{790.0, 0.27809912876104026, 2145.956108972776, 0.06866622676172558, 2.9250408763356628e-05},
    Row{800.0, 0.2746133786932764, 2152.742249116845, 0.0699086518947033, 2.9657071025604866e-05},
};
// Thermal expansion β, 1/K, of the compressed liquid's rows (liquid_water_1atm.csv, β column).
constexpr std::array<std::pair<double, double>, 12> kExpansion = {{
    {280.0, 4.410764608974279e-05},
    {290.0, 0.00017220910098234184},
    {293.15, 0.0002066101430354132},
    {298.15, 0.00025691120533179586},
    {300.15, 0.00027576672920583904},
    {310.0, 0.00036030516970099967},
    {320.0, 0.00043542136893419994},
    {330.0, 0.0005030249096155224},
    {340.0, 0.0005653006266164927},
    {350.0, 0.000623810187092219},
    {360.0, 0.0006797488300840583},
    {370.0, 0.0007340884046173889},
}};

// vapour_at's table: the saturated vapour (IAPWS-95) at T_sat, then the superheated rows.
constexpr std::array<Row, kSteam.size() + 1> kVapour = [] {
  std::array<Row, kSteam.size() + 1> t{};
  const PhaseProperties& v = kSaturation1atm.vapour;
  t[0] = Row{kSaturation1atm.temperature_K, v.density_kg_m3, v.specific_heat_J_kgK, v.conductivity_W_mK, v.viscosity_Pa_s};
  for (std::size_t k = 0; k < kSteam.size(); ++k) t[k + 1] = kSteam[k];
  return t;
}();
// H = ∫_{T_sat}^{T} c_p dT at kVapour's rows (the trapezoid rule is exact for the linear c_p).
constexpr std::array<double, kVapour.size()> kVapourEnthalpy = [] {
  std::array<double, kVapour.size()> h{};
  for (std::size_t k = 1; k < kVapour.size(); ++k)
    h[k] = h[k - 1] + 0.5 * (kVapour[k - 1].specific_heat_J_kgK + kVapour[k].specific_heat_J_kgK) *
                          (kVapour[k].T_K - kVapour[k - 1].T_K);
  return h;
}();

[[noreturn]] void beyond_vapour_table(double t) {
  throw std::out_of_range("the vapour table of water at 1 atm ends at " + std::to_string(kVapour.back().T_K) +
                          " K (shared/reference/steam_1atm_superheated.csv), not " + std::to_string(t) + " K");
}

// The interval [k, k + 1] of kVapour holding T ≥ T_sat.
std::size_t vapour_interval(double t) {
  if (!(t <= kVapour.back().T_K)) beyond_vapour_table(t);
  const auto hi = std::upper_bound(kVapour.begin() + 1, kVapour.end() - 1, t, [](double v, const Row& r) { return v < r.T_K; });
  return static_cast<std::size_t>(hi - kVapour.begin()) - 1;
}

template <std::size_t N>
PhaseProperties interpolate(const std::array<Row, N>& table, double t, double sound_speed, const char* what) {
  if (!(t >= table.front().T_K && t <= table.back().T_K))
    throw std::out_of_range(std::string(what) + " table of water at 1 atm covers " +
                            std::to_string(table.front().T_K) + "–" + std::to_string(table.back().T_K) +
                            " K, not " + std::to_string(t) + " K");
  const auto hi = std::lower_bound(table.begin(), table.end(), t, [](const Row& r, double v) { return r.T_K < v; });
  if (hi->T_K == t) return {hi->density_kg_m3, hi->viscosity_Pa_s, hi->conductivity_W_mK, hi->specific_heat_J_kgK, sound_speed};
  const Row& a = *(hi - 1);
  const Row& b = *hi;
  const double s = (t - a.T_K) / (b.T_K - a.T_K);
  const auto mix = [s](double p, double q) { return p + s * (q - p); };
  // The liquid's viscosity falls by a factor of 5 over the table, close to exp(B/T): interpolated
  // in log μ (the leave-one-out error at 10 K spacing 0.5 % instead of 3 %, test_water_properties).
  return {mix(a.density_kg_m3, b.density_kg_m3), std::exp(mix(std::log(a.viscosity_Pa_s), std::log(b.viscosity_Pa_s))),
          mix(a.conductivity_W_mK, b.conductivity_W_mK), mix(a.specific_heat_J_kgK, b.specific_heat_J_kgK),
          sound_speed};
}

}  // namespace

PhaseProperties liquid_at(double temperature_K) {
  return interpolate(kLiquid, temperature_K, kLiquidSoundSpeed_m_s, "the liquid");
}

double liquid_expansion_at(double t) {
  if (!(t >= kExpansion.front().first && t <= kExpansion.back().first))
    throw std::out_of_range("the liquid's expansion table of water at 1 atm covers 280–370 K, not " +
                            std::to_string(t) + " K");
  const auto above = std::upper_bound(kExpansion.begin(), kExpansion.end(), t,
                                      [](double v, const auto& r) { return v < r.first; });
  if (above == kExpansion.end()) return kExpansion.back().second;
  const auto& [t0, b0] = *(above - 1);
  const auto& [t1, b1] = *above;
  return b0 + (t - t0) / (t1 - t0) * (b1 - b0);
}

PhaseProperties steam_at(double temperature_K) {
  return interpolate(kSteam, temperature_K, kSteamSoundSpeed_m_s, "the steam");
}

PhaseProperties vapour_at(double temperature_K) {
  if (temperature_K < kVapour.front().T_K) return kSaturation1atm.vapour;
  if (!(temperature_K <= kVapour.back().T_K)) beyond_vapour_table(temperature_K);
  return interpolate(kVapour, temperature_K, kSteamSoundSpeed_m_s, "the vapour");
}

double vapour_sensible_enthalpy(double temperature_K) {
  const Row& sat = kVapour.front();
  if (temperature_K < sat.T_K) return sat.specific_heat_J_kgK * (temperature_K - sat.T_K);
  const std::size_t k = vapour_interval(temperature_K);
  const Row &a = kVapour[k], &b = kVapour[k + 1];
  const double s = temperature_K - a.T_K;
  const double slope = (b.specific_heat_J_kgK - a.specific_heat_J_kgK) / (b.T_K - a.T_K);
  return kVapourEnthalpy[k] + s * (a.specific_heat_J_kgK + 0.5 * slope * s);
}

double vapour_temperature_at_enthalpy(double enthalpy_J_kg) {
  const Row& sat = kVapour.front();
  if (enthalpy_J_kg < 0.0) return sat.T_K + enthalpy_J_kg / sat.specific_heat_J_kgK;
  if (!(enthalpy_J_kg <= kVapourEnthalpy.back()))
    throw std::out_of_range("the vapour table of water at 1 atm ends at " + std::to_string(kVapour.back().T_K) +
                            " K, H = " + std::to_string(kVapourEnthalpy.back()) + " J/kg, not H = " +
                            std::to_string(enthalpy_J_kg) + " J/kg");
  const auto hi = std::upper_bound(kVapourEnthalpy.begin() + 1, kVapourEnthalpy.end() - 1, enthalpy_J_kg);
  const auto k = static_cast<std::size_t>(hi - kVapourEnthalpy.begin()) - 1;
  const Row &a = kVapour[k], &b = kVapour[k + 1];
  // ½ c_p' s² + c_p,a s = ΔH, the root that stays finite as c_p' → 0.
  const double dh = enthalpy_J_kg - kVapourEnthalpy[k];
  const double slope = (b.specific_heat_J_kgK - a.specific_heat_J_kgK) / (b.T_K - a.T_K);
  const double cp = a.specific_heat_J_kgK;
  return a.T_K + 2.0 * dh / (cp + std::sqrt(cp * cp + 2.0 * slope * dh));
}

TableRange liquid_table_range() { return {kLiquid.front().T_K, kLiquid.back().T_K}; }
TableRange steam_table_range() { return {kSteam.front().T_K, kSteam.back().T_K}; }
TableRange vapour_table_range() { return {kVapour.front().T_K, kVapour.back().T_K}; }

}  // namespace boilcht::fluid::water
