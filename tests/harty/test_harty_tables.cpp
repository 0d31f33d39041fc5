// The Harty reference tables (../shared/data/harty, from the original Fortran) reproduced to
// <= 1e-9 relative (scale max(1, |ref|)) on every finite row, both parameter sets, forward and
// reverse. Rows where the original is not finite or runs away are checked against rtire's
// documented behaviour (docs/harty.md) in test_harty_edges.cpp.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "harty_rows.h"
#include "support/csv.h"
#include "support/shared_data.h"

namespace rtire::test {
namespace {

class HartyTable : public ::testing::TestWithParam<const char*> {};

TEST_P(HartyTable, ReproducesEveryRow) {
  RTIRE_REQUIRE_SHARED_DATA();
  const HartySets sets = LoadHartySets();
  ASSERT_TRUE(sets.ok) << "Harty property files failed to load";
  CsvTable t;
  ASSERT_TRUE(ReadCsv(SharedData(std::string("harty/") + GetParam()), t)) << GetParam();
  ASSERT_GT(t.rows.size(), 10u);
  const bool relax = t.Col("kappa_state") >= 0;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    HartyRow row = ReadHartyRow(t, i, relax);
    const harty::Params& p = sets.Get(row.set);
    ApplyLoad(row, p);
    const ForceOutput out = harty::Evaluate(p, row.in);
    const std::string where = std::string(GetParam()) + " row " + std::to_string(i + 2);
    ExpectNearRef(out, row.ref, where);
    if (relax) {
      const harty::LagRates r = harty::LaggedSlipRates(p, row.in);
      const double dk = (row.in.vx_mps < 0 ? -1.0 : 1.0) * t.Num(i, "dkappa_state_dt");  // to ISO
      const double da = -t.Num(i, "dalpha_state_dt");  // SAE -> ISO
      EXPECT_NEAR(r.dkappa_t_ps, dk, 1e-9 * std::max(1.0, std::abs(dk))) << where;
      EXPECT_NEAR(r.dalpha_t_radps, da, 1e-9 * std::max(1.0, std::abs(da))) << where;
    }
    ++compared;
  }
  EXPECT_EQ(compared, t.rows.size());
}

INSTANTIATE_TEST_SUITE_P(AllTables, HartyTable,
                         ::testing::Values("sweep_alpha.csv", "sweep_kappa.csv", "sweep_camber.csv",
                                           "combined_alpha_camber.csv", "combined_drive_alpha.csv",
                                           "vertical.csv", "relaxation.csv"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           std::string n = param_info.param;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace rtire::test
