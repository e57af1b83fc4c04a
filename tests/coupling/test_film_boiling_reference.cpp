// The film-boiling correlations against verification.md §1: Berenson with IAPWS film-temperature
// properties and h'_fg = h_fg + 0.5 c_p,v ΔT, 40.11 / 57.57 / 75.50 kW/m² at ΔT = 200 / 300 / 400 K,
// Klimenko on l₀ 32.0 / 49.0 / 66.7 kW/m² (laminar branch, Gr₀ 2.6e5 / 1.9e5 / 1.4e5, Ja_v 0.18 /
// 0.26 / 0.36), Berenson to the document's last digit; both against the unrounded values of
// film_boiling_correlations_water_1atm.csv (IAPWS at T_f exactly) within 1e-4, what the steam
// table's 10 K rows, interpolated linearly, leave (the boiling curve's test allows 2e-4); Klimenko's
// 66.7 is that file's 66746.8 W/m² rounded to three figures, and this code's 66750.5 reads 66.75, so
// the three figures are compared through the file. The Nusselt number on l₀ against the file's
// Nu_Ber_on_lamB (15.0174 / 12.534 / 10.8581).
#include <gtest/gtest.h>

#include <boilcht/coupling/film_boiling_reference.hpp>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace {

using boilcht::coupling::film_boiling_reference;

constexpr double g = 9.81;  // verification.md §1.2

struct Row {
  double superheat_K, berenson_kW, klimenko_kW, grashof, jakob, nusselt_berenson, berenson_csv, klimenko_csv;
};
constexpr Row rows[] = {{200.0, 40.11, 32.0, 2.6e5, 0.18, 15.0174, 40105.1, 32009.9},
                        {300.0, 57.57, 49.0, 1.9e5, 0.26, 12.534, 57571.8, 48973.3},
                        {400.0, 75.50, 66.7, 1.4e5, 0.36, 10.8581, 75498.5, 66746.8}};

TEST(FilmBoilingReference, BerensonAndKlimenkoAsVerificationMdSection1) {
  for (const Row& row : rows) {
    const auto r = film_boiling_reference(row.superheat_K, g);
    std::printf("[film boiling] dT = %.0f K: T_f %.3f K, k_v %.5f W/mK, l0 %.5e m, Berenson %.1f W/m2 (csv %.1f), "
                "Klimenko %.1f W/m2 (csv %.1f), Gr0 %.4g, Ja_v %.4f\n",
                row.superheat_K, r.film_temperature_K, r.vapour_conductivity_W_mK, r.berenson_length_m,
                r.berenson_W_m2, row.berenson_csv, r.klimenko_W_m2, row.klimenko_csv, r.klimenko_grashof, r.jakob);
    // Half a unit of the document's last digit.
    EXPECT_NEAR(r.berenson_W_m2 / 1e3, row.berenson_kW, 0.005) << row.superheat_K;
    EXPECT_NEAR(r.berenson_W_m2 / row.berenson_csv, 1.0, 1e-4) << row.superheat_K;
    EXPECT_NEAR(r.klimenko_W_m2 / row.klimenko_csv, 1.0, 1e-4) << row.superheat_K;
    EXPECT_NEAR(row.klimenko_csv / 1e3, row.klimenko_kW, 0.05) << row.superheat_K;  // the document's rounding
    EXPECT_NEAR(r.klimenko_grashof, row.grashof, 0.05e5) << row.superheat_K;
    EXPECT_NEAR(r.jakob, row.jakob, 0.005) << row.superheat_K;
    EXPECT_NEAR(r.berenson_length_m, 2.504e-3, 0.0005e-3);  // verification.md §0
    EXPECT_NEAR(r.nusselt(r.berenson_W_m2), row.nusselt_berenson, 1e-3 * row.nusselt_berenson) << row.superheat_K;
  }
}

// Both correlations rise as ΔT^{3/4} at fixed properties; with film-temperature properties
// Berenson's q between 200 and 400 K rises by 75.50/40.11 = 1.88 (2^{3/4} = 1.68).
TEST(FilmBoilingReference, RisesWithTheSuperheat) {
  double last_berenson = 0.0, last_klimenko = 0.0;
  for (double dT = 100.0; dT <= 800.0; dT += 50.0) {
    const auto r = film_boiling_reference(dT, g);
    EXPECT_GT(r.berenson_W_m2, last_berenson) << dT;
    EXPECT_GT(r.klimenko_W_m2, last_klimenko) << dT;
    last_berenson = r.berenson_W_m2;
    last_klimenko = r.klimenko_W_m2;
  }
}

TEST(FilmBoilingReference, RefusesWhatHasNoFilm) {
  EXPECT_THROW(film_boiling_reference(0.0, g), std::invalid_argument);
  EXPECT_THROW(film_boiling_reference(-5.0, g), std::invalid_argument);
  EXPECT_THROW(film_boiling_reference(300.0, 0.0), std::invalid_argument);
  EXPECT_THROW(film_boiling_reference(NAN, g), std::invalid_argument);
  EXPECT_THROW(film_boiling_reference(900.0, g), std::out_of_range);  // T_f 823 K, beyond the table
}

}  // namespace
