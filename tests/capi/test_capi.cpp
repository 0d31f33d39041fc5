// The C ABI (rtire/rtire.h): bit-identity with the C++ API (the stepping done by C code,
// capi_host.c), the struct layout in C and C++, every misuse giving its status with the tyre
// untouched, the state blob's checks, and independence of tyres across threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "capi/capi_host.h"
#include "capi/capi_layout.h"
#include "capi/library_heap_calls.h"
#include "rtire/builtin_tyres.h"
#include "replay/replay_log.h"
#include "rtire/rtire.h"
#include "rtire/tire.h"
#include "support/alloc_guard.h"
#include "support/capi_convert.h"
#include "support/bits.h"
#include "support/tyres.h"
#include "support/step_record.h"

namespace rtire {

using test_support::ToC;
using test_support::StepRecord;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::Bits;

/// Every double of a C output against the C++ one, bit for bit; "" when equal, else the first
/// differing field.
/// The C tyre's extras are the law's with law_extras, else R_e and R_l of the step (rtire.h).
std::string FirstDifference(const StepRecord& cpp, const rtire_output& c) {
  const auto cmp = [](const char* name, double a, double b) -> std::string {
    return Bits(a) == Bits(b) ? "" : std::string(name) + ": C++ " + std::to_string(a) + ", C " + std::to_string(b);
  };
  std::string d;
  const auto check = [&](const char* name, double a, double b) {
    if (d.empty()) d = cmp(name, a, b);
  };
  check("Fx_N", cpp.contact.Fx_N, c.contact.Fx_N);
  check("Fy_N", cpp.contact.Fy_N, c.contact.Fy_N);
  check("Fz_N", cpp.contact.Fz_N, c.contact.Fz_N);
  check("Mx_Nm", cpp.contact.Mx_Nm, c.contact.Mx_Nm);
  check("My_Nm", cpp.contact.My_Nm, c.contact.My_Nm);
  check("Mz_Nm", cpp.contact.Mz_Nm, c.contact.Mz_Nm);
  const bool law_extras = cpp.extras.Rl_m > 0;  // written only with kDiagLawExtras
  const ModelExtras& e = cpp.extras;  // zero without kDiagLawExtras, as rtire_extras then is
  const rtire_extras& ce = c.contact.extras;
  check("extras.Re_m", law_extras ? e.Re_m : cpp.Re_m, ce.Re_m);
  check("extras.Rl_m", law_extras ? e.Rl_m : cpp.Rl_m, ce.Rl_m);
  check("extras.rho_m", e.rho_m, ce.rho_m);
  check("extras.contact_length_m", e.contact_length_m, ce.contact_length_m);
  check("extras.contact_width_m", e.contact_width_m, ce.contact_width_m);
  check("extras.trail_m", e.trail_m, ce.trail_m);
  check("extras.Mzr_Nm", e.Mzr_Nm, ce.Mzr_Nm);
  check("extras.mu_x", e.mu_x, ce.mu_x);
  check("extras.mu_y", e.mu_y, ce.mu_y);
  check("extras.Cx_Npm", e.Cx_Npm, ce.Cx_Npm);
  check("extras.Cy_Npm", e.Cy_Npm, ce.Cy_Npm);
  check("extras.Cz_Npm", e.Cz_Npm, ce.Cz_Npm);
  check("extras.Kxk_N", e.Kxk_N, ce.Kxk_N);
  check("extras.Kya_Nprad", e.Kya_Nprad, ce.Kya_Nprad);
  check("extras.sigma_x_m", e.sigma_x_m, ce.sigma_x_m);
  check("extras.sigma_y_m", e.sigma_y_m, ce.sigma_y_m);
  check("extras.kappa_sat", e.kappa_sat, ce.kappa_sat);
  check("extras.alpha_sat_rad", e.alpha_sat_rad, ce.alpha_sat_rad);
  for (int i = 0; i < 3; ++i) {
    check("F_E_N", cpp.centre.F_E_N[i], c.F_E_N[i]);
    check("M_E_Nm", cpp.centre.M_E_Nm[i], c.M_E_Nm[i]);
    check("P_E_m", cpp.P_E_m[i], c.P_E_m[i]);
    for (int j = 0; j < 3; ++j) check("R_EW", cpp.R_EW(i, j), c.R_EW[3 * j + i]);  // column-major
  }
  check("rho_m", cpp.rho_m, c.rho_m);
  check("rho_dot_mps", cpp.rho_dot_mps, c.rho_dot_mps);
  check("Rl_m", cpp.Rl_m, c.Rl_m);
  check("Re_m", cpp.Re_m, c.Re_m);
  check("gamma_rad", cpp.gamma_rad, c.gamma_rad);
  check("vx_mps", cpp.vx_mps, c.vx_mps);
  check("vy_mps", cpp.vy_mps, c.vy_mps);
  check("vsx_mps", cpp.vsx_mps, c.vsx_mps);
  check("vsy_mps", cpp.vsy_mps, c.vsy_mps);
  check("kappa", cpp.kappa, c.kappa);
  check("alpha_rad", cpp.alpha_rad, c.alpha_rad);
  check("phit_1pm", cpp.phit_1pm, c.phit_1pm);
  check("kappa_t", cpp.kappa_t, c.kappa_t);
  check("alpha_t_rad", cpp.alpha_t_rad, c.alpha_t_rad);
  check("low_speed_weight", cpp.low_speed_weight, c.low_speed_weight);
  check("k_low_Nspm", cpp.k_low_Nspm, c.k_low_Nspm);
  check("dFx_domega_Nsprad", cpp.dFx_domega_Nsprad, c.dFx_domega_Nsprad);
  if (d.empty() && cpp.health.bits != c.health) d = "health";
  if (d.empty() && cpp.health.bits != c.contact.health) d = "contact.health";
  if (d.empty() && (c.reserved != 0u || c.contact.reserved != 0u)) d = "reserved";
  return d;
}

/// Two C outputs equal in every field (padding excluded), bit for bit.
bool SameOutput(const rtire_output& a, const rtire_output& b) {
  const auto* pa = reinterpret_cast<const unsigned char*>(&a);
  const auto* pb = reinterpret_cast<const unsigned char*>(&b);
  const std::size_t h1 = offsetof(rtire_output, contact) + offsetof(rtire_force_output, health);
  const std::size_t d2 = offsetof(rtire_output, F_E_N);
  const std::size_t h2 = offsetof(rtire_output, health);
  return std::memcmp(pa, pb, h1 + sizeof(std::uint32_t)) == 0 && std::memcmp(pa + d2, pb + d2, h2 - d2) == 0 &&
         a.health == b.health;
}

std::uint64_t Fnv1a(const unsigned char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

std::vector<std::string> BuiltinNames() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < rtire_builtin_count(); ++i) names.emplace_back(rtire_builtin_name(i));
  return names;
}

// ---- bit identity with the C++ API, every built-in tyre x every replay scenario -------------

struct Case {
  std::string tyre, scenario;
};
std::vector<Case> ReplayCases() {
  std::vector<Case> cases;
  for (const std::string& t : BuiltinNames()) {
    for (const std::string& s : tools::ReplayScenarioNames()) cases.push_back({t, s});
  }
  return cases;
}

class CReplay : public ::testing::TestWithParam<Case> {};

TEST_P(CReplay, CSteppingEqualsTheCppApiBitForBit) {
  const Case& k = GetParam();
  tools::ReplayRecording rec;
  std::string error;
  ASSERT_TRUE(tools::RecordScenario(k.scenario, "builtin:" + k.tyre, Dt{}, rec, error)) << error;
  ASSERT_FALSE(rec.inputs.empty());
  const BuiltinTyre* b = FindBuiltinTyre(k.tyre);
  ASSERT_NE(b, nullptr);

  std::vector<rtire_wheel_input> in;
  for (const WheelInput& w : rec.inputs) in.push_back(ToC(w));
  // Two rejected samples in the middle: the C result says so and the outputs still agree.
  in[in.size() / 2].centre_vel_E_mps[0] = kNaN;
  in[in.size() / 3].omega_radps = 1e30;
  std::vector<rtire_output> out(in.size());
  std::vector<rtire_step_result> results(in.size());
  const rtire_config cfg = ToC(rec.header.config);
  const double dt_s = static_cast<double>(rec.header.dt.ns) * 1e-9;
  ASSERT_EQ(capi_replay(b->text, std::strlen(b->text), &cfg, dt_s, in.data(), in.size(), out.data(),
                        results.data()),
            RTIRE_OK);

  auto loaded = test::LoadTyreText(b->text);
  ASSERT_EQ(loaded->status, Status::kOk);
  Tire tire;
  TireConfig cpp_cfg = rec.header.config;
  cpp_cfg.diagnostics |= kDiagContact | kDiagSlips;  // every rtire_output field
  ASSERT_EQ(tire.Configure(loaded->model, cpp_cfg, rec.header.dt), Status::kOk);
  std::size_t rejected = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    WheelInput w = rec.inputs[i];
    w.carrier.centre_vel_E_mps[0] = in[i].centre_vel_E_mps[0];
    w.omega_radps = in[i].omega_radps;
    StepRecord cpp;
    const StepStatus status = tire.Step(w, cpp, cpp);
    rejected += status == StepStatus::kRejectedHeld ? 1u : 0u;
    ASSERT_EQ(results[i], static_cast<rtire_step_result>(status)) << "step " << i;
    const std::string diff = FirstDifference(cpp, out[i]);
    ASSERT_TRUE(diff.empty()) << k.tyre << " " << k.scenario << " step " << i << ": " << diff;
  }
  EXPECT_GE(rejected, 2u);  // the two above, and any the scenario itself contains
}

INSTANTIATE_TEST_SUITE_P(BuiltinTyres, CReplay, ::testing::ValuesIn(ReplayCases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return i.param.tyre + "_" + i.param.scenario;
                         });

class CSlipLevel : public ::testing::TestWithParam<std::string> {};

TEST_P(CSlipLevel, CSteppingEqualsTheCppApiBitForBit) {
  // A combined-slip sweep through standstill and reverse, with a NaN and an absurd sample.
  std::vector<rtire_slip_level_input> in;
  std::vector<SlipLevelInput> cpp_in;
  for (int i = 0; i < 600; ++i) {
    const double t = i * 1e-3;
    SlipLevelInput s;
    s.Fz_N = 3000 + 1500 * std::sin(7 * t);
    s.kappa = 0.2 * std::sin(11 * t);
    s.alpha_rad = 0.15 * std::sin(5 * t);
    s.gamma_rad = 0.03;
    s.vx_mps = 20 * std::cos(3 * t);
    s.omega_radps = s.vx_mps / 0.3;
    if (i == 100) s.kappa = kNaN;
    if (i == 200) s.Fz_N = 1e12;
    cpp_in.push_back(s);
    in.push_back(ToC(s));
  }
  // Both with the law's extras (every rtire_extras field copied) and without.
  for (const bool law_extras : {false, true}) {
    std::vector<rtire_output> out(in.size());
    std::vector<rtire_step_result> results(in.size());
    rtire_config cfg = rtire_config_default();
    cfg.law_extras = law_extras;
    ASSERT_EQ(capi_replay_slip(("builtin:" + GetParam()).c_str(), &cfg, 1e-3, in.data(), in.size(),
                               out.data(), results.data()),
              RTIRE_OK);
    auto loaded = test::LoadTyreText(FindBuiltinTyre(GetParam())->text);
    TireConfig cpp_cfg;  // every rtire_output field
    cpp_cfg.diagnostics = kDiagContact | kDiagSlips | (law_extras ? kDiagLawExtras : 0u);
    Tire tire;
    ASSERT_EQ(tire.Configure(loaded->model, cpp_cfg, Dt{}), Status::kOk);
    for (std::size_t i = 0; i < in.size(); ++i) {
      StepRecord cpp;
      ASSERT_EQ(static_cast<rtire_step_result>(tire.StepSlip(cpp_in[i], cpp, cpp)), results[i]) << i;
      const std::string diff = FirstDifference(cpp, out[i]);
      ASSERT_TRUE(diff.empty()) << GetParam() << " law_extras " << law_extras << " step " << i << ": " << diff;
    }
    EXPECT_EQ(results[100], RTIRE_STEP_REJECTED_HELD);
    EXPECT_EQ(results[101], RTIRE_STEP_ACCEPTED);
  }
}

INSTANTIATE_TEST_SUITE_P(BuiltinTyres, CSlipLevel, ::testing::ValuesIn(BuiltinNames()));

// ---- layout ---------------------------------------------------------------------------------

TEST(CLayout, CAndCppAgreeOnEveryStructAndField) {
  std::vector<capi_layout_entry> c(512);
  const std::size_t n = capi_layout(c.data(), c.size());
  ASSERT_LE(n, c.size());
  std::vector<capi_layout_entry> cpp;
#define CPP_STRUCT(s) cpp.push_back({#s, sizeof(s)});
#define CPP_FIELD(s, f) cpp.push_back({#s "." #f, offsetof(s, f)});
#define CPP_ROW(s, f, cpp_field) CPP_FIELD(s, f)
#define CPP_ZERO_ROW(s, f) CPP_FIELD(s, f)
#define CPP_TABLE(table, s) table(CPP_ROW, CPP_ZERO_ROW)
  RTIRE_CAPI_STRUCTS(CPP_STRUCT)
  RTIRE_CAPI_HAND_FIELDS(CPP_FIELD)
  RTIRE_ABI_TABLES(CPP_TABLE)
#undef CPP_STRUCT
#undef CPP_FIELD
#undef CPP_ROW
#undef CPP_ZERO_ROW
#undef CPP_TABLE
  ASSERT_EQ(n, cpp.size());
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_STREQ(c[i].name, cpp[i].name);
    EXPECT_EQ(c[i].value, cpp[i].value) << cpp[i].name;
  }
}

TEST(CLayout, SizesAreTheAbiOfThisVersion) {
  // RTIRE_ABI_VERSION 6 (rtire.h's structs the ABI's own layout, copied to and from the C++
  // ones; v6: rtire_config's ring mode and structure, rtire_ring_structure). A change here is
  // an ABI change: bump RTIRE_ABI_VERSION with it.
  ASSERT_EQ(RTIRE_ABI_VERSION, 6);
  EXPECT_EQ(rtire_abi_version(), RTIRE_ABI_VERSION);
  const std::map<std::string, std::size_t> expected = {
      {"rtire_error", 272},       {"rtire_slip_limits", 80},       {"rtire_wheel_limits", 56},
      {"rtire_config", 432},      {"rtire_wheel_input", 248},      {"rtire_slip_level_input", 120},
      {"rtire_slip_input", 88},   {"rtire_extras", 144},           {"rtire_force_output", 200},
      {"rtire_output", 488},      {"rtire_geometry", 48},          {"rtire_cams", 56},
      {"rtire_grid", 88},         {"rtire_ring_structure", 128},
  };
  std::vector<capi_layout_entry> c(512);
  const std::size_t n = capi_layout(c.data(), c.size());
  std::size_t structs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = expected.find(c[i].name);
    if (it == expected.end()) continue;
    ++structs;
    EXPECT_EQ(c[i].value, it->second) << c[i].name;
  }
  EXPECT_EQ(structs, expected.size());
  // The objects' memory as docs/embedding.md gives it (64-bit hosts).
  if (sizeof(void*) == 8) {
    EXPECT_EQ(rtire_tyre_storage_size(), 24928u);  // the Tire and its RoadContact (21 kB)
    EXPECT_EQ(rtire_tyre_storage_align(), 8u);
    EXPECT_EQ(rtire_parse_workspace_size(), 132760u);
    EXPECT_EQ(rtire_tyre_state_size(), 320u);
    EXPECT_EQ(sizeof(Tire), 4120u);
    EXPECT_EQ(rtire_road_storage_size(), 384u);
    EXPECT_EQ(sizeof(Model), 2424u);
  }
}

TEST(CLayout, TheCopyTablesCoverEveryFieldOfTheirStructs) {
  // GIVEN the shim's copy tables (port/capi/abi_fields.h, 10 structs) as the C compiler lays out their structs
  std::size_t tables = 0;
  const char* first_bad = "";
  // THEN their rows tile every struct but its padding: no rtire.h field is left uncopied
  EXPECT_EQ(capi_table_check(-1, &tables, &first_bad), 0u) << first_bad;
  EXPECT_EQ(tables, 10u);
  // AND the check finds a missing row: leaving out any field of 8 bytes or more fails it (a
  // bool or uint32_t followed by padding may hide in it; the replay tests cover those).
  std::vector<std::size_t> row_size;
#define SIZE_ROW(s, f, cpp_field) row_size.push_back(sizeof(s::f));
#define SIZE_ZERO_ROW(s, f) row_size.push_back(sizeof(s::f));
#define SIZE_TABLE(table, s) table(SIZE_ROW, SIZE_ZERO_ROW)
  RTIRE_ABI_TABLES(SIZE_TABLE)
#undef SIZE_ROW
#undef SIZE_ZERO_ROW
#undef SIZE_TABLE
  std::size_t sized = 0;
  for (std::size_t r = 0; r < row_size.size(); ++r) {
    if (row_size[r] < 8) continue;
    ++sized;
    EXPECT_EQ(capi_table_check(static_cast<long>(r), &tables, &first_bad), 1u) << "row " << r;
  }
  EXPECT_GT(sized, 80u);
}

// ---- misuse: a status, never a crash, and the tyre untouched ----------------------------------

/// A tyre in test-owned memory.
struct OwnedTyre {
  std::vector<unsigned char> storage = std::vector<unsigned char>(rtire_tyre_storage_size() + 64);
  std::vector<unsigned char> workspace = std::vector<unsigned char>(rtire_parse_workspace_size());
  rtire_tyre* tyre = nullptr;
  void* Aligned() {
    const std::size_t a = rtire_tyre_storage_align();
    auto p = reinterpret_cast<std::uintptr_t>(storage.data());
    return reinterpret_cast<void*>((p + a - 1) / a * a);
  }
  rtire_status Init(const std::string& text, rtire_error* err = nullptr) {
    return rtire_tyre_init(Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), nullptr, 1e-3,
                           workspace.data(), workspace.size(), &tyre, err);
  }
};

/// Rolling at 20 m/s with a lateral sway (capi/library_heap_calls.h).
rtire_wheel_input Rolling(double t) { return test::RollingInput(t); }

std::vector<unsigned char> StateOf(const rtire_tyre* t) {
  std::vector<unsigned char> s(rtire_tyre_state_size());
  EXPECT_EQ(rtire_tyre_get_state(t, s.data(), s.size()), RTIRE_OK);
  return s;
}

std::string MfText() { return FindBuiltinTyre("mf61_car")->text; }
std::string HartyText() { return FindBuiltinTyre("harty_car")->text; }

TEST(CMisuse, NullArgumentsGiveAStatus) {
  rtire_error err{};
  rtire_tyre* t = nullptr;
  OwnedTyre o;
  const std::string text = MfText();
  EXPECT_EQ(rtire_tyre_init(nullptr, 1 << 20, text.data(), text.size(), nullptr, 1e-3, o.workspace.data(),
                            o.workspace.size(), &t, &err),
            RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(err.status, RTIRE_NULL_ARGUMENT);
  EXPECT_GT(std::strlen(err.message), 0u);
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), nullptr, 0, nullptr, 1e-3,
                            o.workspace.data(), o.workspace.size(), &t, &err),
            RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), nullptr, 1e-3,
                            nullptr, 0, &t, &err),
            RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), nullptr, 1e-3,
                            o.workspace.data(), o.workspace.size(), nullptr, &err),
            RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_create(nullptr, nullptr, 1e-3, &t, &err), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_create("builtin:mf61_car", nullptr, 1e-3, nullptr, &err), RTIRE_NULL_ARGUMENT);

  ASSERT_EQ(o.Init(text), RTIRE_OK);
  rtire_output out{};
  const rtire_wheel_input in = Rolling(0);
  EXPECT_EQ(rtire_tyre_step(nullptr, &in, &out), RTIRE_STEP_BAD_ARGUMENT);
  EXPECT_EQ(rtire_tyre_step(o.tyre, nullptr, &out), RTIRE_STEP_BAD_ARGUMENT);
  EXPECT_EQ(rtire_tyre_step(o.tyre, &in, nullptr), RTIRE_STEP_BAD_ARGUMENT);
  rtire_slip_level_input sin{};
  EXPECT_EQ(rtire_tyre_step_slip(nullptr, &sin, &out), RTIRE_STEP_BAD_ARGUMENT);
  EXPECT_EQ(rtire_tyre_step_slip(o.tyre, nullptr, &out), RTIRE_STEP_BAD_ARGUMENT);
  rtire_slip_input ev{};
  rtire_force_output fo{};
  EXPECT_EQ(rtire_evaluate(nullptr, &ev, &fo), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_evaluate(o.tyre, nullptr, &fo), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_evaluate(o.tyre, &ev, nullptr), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_get_state(nullptr, out.R_EW, sizeof out), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_get_state(o.tyre, nullptr, 1024), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_set_state(nullptr, out.R_EW, sizeof out), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_set_state(o.tyre, nullptr, 1024), RTIRE_NULL_ARGUMENT);
  EXPECT_EQ(rtire_tyre_reset(nullptr), RTIRE_NULL_ARGUMENT);
  EXPECT_STREQ(rtire_tyre_model_name(nullptr), "none");
  EXPECT_EQ(rtire_tyre_dt(nullptr), 0.0);
  EXPECT_EQ(rtire_tyre_time(nullptr), 0.0);
  rtire_tyre_destroy(nullptr);        // nothing
  rtire_tyre_destroy(o.tyre);         // not from create: nothing
  EXPECT_EQ(rtire_tyre_step(o.tyre, &in, &out), RTIRE_STEP_ACCEPTED);  // still alive
}

TEST(CMisuse, SmallOrMisalignedMemoryGivesAStatus) {
  OwnedTyre o;
  const std::string text = MfText();
  rtire_error err{};
  rtire_tyre* t = nullptr;
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size() - 1, text.data(), text.size(), nullptr,
                            1e-3, o.workspace.data(), o.workspace.size(), &t, &err),
            RTIRE_BUFFER_TOO_SMALL);
  EXPECT_EQ(t, nullptr);
  EXPECT_EQ(rtire_tyre_init(static_cast<char*>(o.Aligned()) + 1, rtire_tyre_storage_size(), text.data(),
                            text.size(), nullptr, 1e-3, o.workspace.data(), o.workspace.size(), &t, &err),
            RTIRE_MISALIGNED);
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), nullptr, 1e-3,
                            o.workspace.data(), 1000, &t, &err),
            RTIRE_BUFFER_TOO_SMALL);
  EXPECT_EQ(err.status, RTIRE_BUFFER_TOO_SMALL);
  ASSERT_EQ(o.Init(text), RTIRE_OK);
  std::vector<unsigned char> small(rtire_tyre_state_size() - 1);
  EXPECT_EQ(rtire_tyre_get_state(o.tyre, small.data(), small.size()), RTIRE_BUFFER_TOO_SMALL);
}

TEST(CMisuse, BadConfigurationIsRejectedWithTheField) {
  OwnedTyre o;
  rtire_error err{};
  rtire_config cfg = rtire_config_default();
  cfg.shape = 7;
  rtire_tyre* t = nullptr;
  const std::string text = MfText();
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), &cfg, 1e-3,
                            o.workspace.data(), o.workspace.size(), &t, &err),
            RTIRE_INVALID_ARGUMENT);
  EXPECT_STREQ(err.key, "shape");
  cfg = rtire_config_default();
  for (double dt : {0.0, -1e-3, 2.0, kNaN, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), &cfg, dt,
                              o.workspace.data(), o.workspace.size(), &t, &err),
              RTIRE_INVALID_ARGUMENT)
        << dt;
    EXPECT_STREQ(err.key, "dt_s");
  }
  cfg.v_eps_mps = -1;  // Configure's domain check
  EXPECT_EQ(rtire_tyre_init(o.Aligned(), rtire_tyre_storage_size(), text.data(), text.size(), &cfg, 1e-3,
                            o.workspace.data(), o.workspace.size(), &t, &err),
            RTIRE_INVALID_ARGUMENT);
  EXPECT_EQ(t, nullptr);
  // The storage holds an unconfigured tyre now: stepping it says so.
  auto* unconfigured = static_cast<rtire_tyre*>(o.Aligned());
  rtire_output out{};
  const rtire_wheel_input in = Rolling(0);
  EXPECT_EQ(rtire_tyre_step(unconfigured, &in, &out), RTIRE_STEP_NOT_CONFIGURED);
  EXPECT_EQ(rtire_tyre_reset(unconfigured), RTIRE_NOT_CONFIGURED);
}

TEST(CMisuse, MalformedPropertyTextNamesLineAndKey) {
  OwnedTyre o;
  rtire_error err{};
  // A parse error: an unterminated block name on line 3.
  EXPECT_EQ(o.Init("[MODEL]\nPROPERTY_FILE_FORMAT = 'HARTY'\n[DIMENSION\n", &err), RTIRE_PARSE_ERROR);
  EXPECT_EQ(err.line, 3);
  EXPECT_GT(std::strlen(err.message), 0u);
  // An invalid parameter: the key and its line.
  std::string text = HartyText();
  const std::size_t at = text.find("UNLOADED_RADIUS");
  ASSERT_NE(at, std::string::npos);
  const std::size_t eq = text.find('=', at);
  const std::size_t eol = text.find('\n', eq);
  text.replace(eq + 1, eol - eq - 1, " -0.3");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_EQ(o.Init(text, &err), RTIRE_INVALID_PARAMETER);
  EXPECT_STREQ(err.key, "UNLOADED_RADIUS");
  EXPECT_EQ(err.line, line);
  // A file that is not there; a built-in that does not exist.
  rtire_tyre* t = nullptr;
  EXPECT_EQ(rtire_tyre_create("/nonexistent/x.tir", nullptr, 1e-3, &t, &err), RTIRE_FILE_ERROR);
  EXPECT_STREQ(err.key, "/nonexistent/x.tir");
  EXPECT_EQ(rtire_tyre_create("builtin:nope", nullptr, 1e-3, &t, &err), RTIRE_FILE_ERROR);
  EXPECT_EQ(t, nullptr);
}

TEST(CMisuse, CreateFromAFileEqualsCreateFromTheBuiltin) {
  rtire_tyre* a = nullptr;
  rtire_tyre* b = nullptr;
  ASSERT_EQ(rtire_tyre_create("builtin:harty_car", nullptr, 1e-3, &a, nullptr), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create((std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_car.tir").c_str(), nullptr,
                              1e-3, &b, nullptr),
            RTIRE_OK);
  EXPECT_STREQ(rtire_tyre_model_name(a), "harty");
  EXPECT_DOUBLE_EQ(rtire_tyre_dt(a), 1e-3);
  for (int i = 0; i < 200; ++i) {
    const rtire_wheel_input in = Rolling(i * 1e-3);
    rtire_output oa{}, ob{};
    ASSERT_EQ(rtire_tyre_step(a, &in, &oa), RTIRE_STEP_ACCEPTED);
    ASSERT_EQ(rtire_tyre_step(b, &in, &ob), RTIRE_STEP_ACCEPTED);
    ASSERT_EQ(Bits(oa.contact.Fy_N), Bits(ob.contact.Fy_N));
    ASSERT_EQ(Bits(oa.M_E_Nm[2]), Bits(ob.M_E_Nm[2]));
  }
  // Same text, same law, same dt: the state blobs are interchangeable.
  EXPECT_EQ(rtire_tyre_set_state(b, StateOf(a).data(), rtire_tyre_state_size()), RTIRE_OK);
  EXPECT_NEAR(rtire_tyre_time(a), 0.2, 1e-12);
  rtire_tyre_destroy(a);
  rtire_tyre_destroy(b);
}

TEST(CMisuse, CreateReadsAFileOfAnySizeAndNamesAMissingOne) {
  // GIVEN harty_car.tir with 300 KB of comment lines after it: the file buffer (64 KiB at first)
  // grows twice before the file fits
  const std::string path = ::testing::TempDir() + "capi_large_harty_car.tir";
  std::string text = HartyText();
  while (text.size() < 300'000) text += "$ a comment line that the parser skips, to make the file large\n";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(std::fwrite(text.data(), 1, text.size(), f), text.size());
    std::fclose(f);
  }
  rtire_tyre* a = nullptr;
  rtire_tyre* b = nullptr;
  ASSERT_EQ(rtire_tyre_create("builtin:harty_car", nullptr, 1e-3, &a, nullptr), RTIRE_OK);
  rtire_error err{};
  // WHEN it is created from that file THEN it steps as the built-in, bit for bit
  ASSERT_EQ(rtire_tyre_create(path.c_str(), nullptr, 1e-3, &b, &err), RTIRE_OK) << err.message;
  for (int i = 0; i < 50; ++i) {
    const rtire_wheel_input in = Rolling(i * 1e-3);
    rtire_output oa{}, ob{};
    ASSERT_EQ(rtire_tyre_step(a, &in, &oa), RTIRE_STEP_ACCEPTED);
    ASSERT_EQ(rtire_tyre_step(b, &in, &ob), RTIRE_STEP_ACCEPTED);
    ASSERT_TRUE(SameOutput(oa, ob)) << "step " << i;
  }
  rtire_tyre_destroy(a);
  rtire_tyre_destroy(b);
  std::remove(path.c_str());
  // AND a missing file is a file error naming the path
  rtire_tyre* c = nullptr;
  EXPECT_EQ(rtire_tyre_create(path.c_str(), nullptr, 1e-3, &c, &err), RTIRE_FILE_ERROR);
  EXPECT_EQ(c, nullptr);
  EXPECT_EQ(err.status, RTIRE_FILE_ERROR);
  EXPECT_STREQ(err.key, path.substr(0, sizeof(err.key) - 1).c_str());
  EXPECT_STREQ(err.message, "cannot open file");
}

// ---- state blob ---------------------------------------------------------------------------

/// Steps `n` times from the present state; the last output.
rtire_output RunSteps(rtire_tyre* t, int from, int n) {
  rtire_output out{};
  for (int i = from; i < from + n; ++i) {
    const rtire_wheel_input in = Rolling(i * 1e-3);
    EXPECT_EQ(rtire_tyre_step(t, &in, &out), RTIRE_STEP_ACCEPTED);
  }
  return out;
}

TEST(CState, RestoreReplaysBitForBit) {
  OwnedTyre o;
  ASSERT_EQ(o.Init(MfText()), RTIRE_OK);
  RunSteps(o.tyre, 0, 300);
  const std::vector<unsigned char> mid = StateOf(o.tyre);
  const rtire_output first = RunSteps(o.tyre, 300, 200);
  ASSERT_EQ(rtire_tyre_set_state(o.tyre, mid.data(), mid.size()), RTIRE_OK);
  const rtire_output again = RunSteps(o.tyre, 300, 200);
  EXPECT_TRUE(SameOutput(first, again));
  EXPECT_NE(first.contact.Fy_N, 0.0);
}

TEST(CState, EveryFlippedBitTruncationAndForeignBlobIsRejectedAndTheTyreUntouched) {
  OwnedTyre o, other;
  ASSERT_EQ(o.Init(MfText()), RTIRE_OK);
  ASSERT_EQ(other.Init(HartyText()), RTIRE_OK);
  RunSteps(o.tyre, 0, 100);
  RunSteps(other.tyre, 0, 100);
  const std::vector<unsigned char> good = StateOf(o.tyre);
  RunSteps(o.tyre, 100, 50);
  const std::vector<unsigned char> before = StateOf(o.tyre);

  std::size_t rejected = 0;
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<unsigned char> bad = good;
      bad[byte] = static_cast<unsigned char>(bad[byte] ^ (1u << bit));
      const rtire_status s = rtire_tyre_set_state(o.tyre, bad.data(), bad.size());
      ASSERT_NE(s, RTIRE_OK) << "byte " << byte << " bit " << bit;
      ++rejected;
    }
  }
  EXPECT_EQ(rejected, good.size() * 8);
  EXPECT_EQ(rtire_tyre_set_state(o.tyre, good.data(), good.size() - 1), RTIRE_STATE_CORRUPT);
  EXPECT_EQ(rtire_tyre_set_state(o.tyre, good.data(), 8), RTIRE_STATE_CORRUPT);
  // A blob of another tyre (another law and text).
  EXPECT_EQ(rtire_tyre_set_state(o.tyre, StateOf(other.tyre).data(), good.size()), RTIRE_STATE_MODEL);
  // A blob of another version, its checksum made consistent: refused for its version.
  std::vector<unsigned char> future = good;
  future[4] = static_cast<unsigned char>(future[4] + 1);  // the version field follows the magic
  const std::uint64_t sum = Fnv1a(future.data(), future.size() - 8);
  std::memcpy(future.data() + future.size() - 8, &sum, 8);
  EXPECT_EQ(rtire_tyre_set_state(o.tyre, future.data(), future.size()), RTIRE_STATE_VERSION);
  EXPECT_EQ(StateOf(o.tyre), before) << "no rejected blob changed the tyre";
  // The untouched tyre steps on exactly like a twin that never saw a bad blob.
  OwnedTyre twin;
  ASSERT_EQ(twin.Init(MfText()), RTIRE_OK);
  RunSteps(twin.tyre, 0, 150);
  const rtire_output a = RunSteps(o.tyre, 150, 20);
  const rtire_output b = RunSteps(twin.tyre, 150, 20);
  EXPECT_TRUE(SameOutput(a, b));
}

TEST(CState, ADifferentStepIsAnotherTyre) {
  rtire_tyre* a = nullptr;
  rtire_tyre* b = nullptr;
  ASSERT_EQ(rtire_tyre_create("builtin:linear_car", nullptr, 1e-3, &a, nullptr), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create("builtin:linear_car", nullptr, 5e-4, &b, nullptr), RTIRE_OK);
  EXPECT_EQ(rtire_tyre_set_state(b, StateOf(a).data(), rtire_tyre_state_size()), RTIRE_STATE_MODEL);
  rtire_tyre_destroy(a);
  rtire_tyre_destroy(b);
}

// ---- evaluate, names, no allocation ---------------------------------------------------------

TEST(CEvaluate, EqualsTheLawWithTheIsoSlipForEveryBuiltin) {
  for (const std::string& name : BuiltinNames()) {
    OwnedTyre o;
    ASSERT_EQ(o.Init(FindBuiltinTyre(name)->text), RTIRE_OK) << name;
    auto loaded = test::LoadTyreText(FindBuiltinTyre(name)->text);
    for (double vx : {15.0, -15.0}) {
      rtire_slip_input in{};
      in.Fz_N = 3000;
      in.kappa = 0.05;
      in.alpha_rad = 0.04;
      in.gamma_rad = 0.01;
      in.vx_mps = vx;
      in.mu_road = 1;
      rtire_force_output out{};
      ASSERT_EQ(rtire_evaluate(o.tyre, &in, &out), RTIRE_OK);
      SlipInput s;
      s.Fz_N = 3000;
      s.kappa = 0.05;
      s.alpha_rad = 0.04;
      s.gamma_rad = 0.01;
      s.vx_mps = vx;
      const ForceOutput f = Evaluate(loaded->model, MakeSteadyState(s), Outputs::kWrench);
      EXPECT_EQ(Bits(out.Fx_N), Bits(f.Fx_N)) << name << " vx " << vx;
      EXPECT_EQ(Bits(out.Fy_N), Bits(f.Fy_N)) << name;
      EXPECT_EQ(Bits(out.Mz_Nm), Bits(f.Mz_Nm)) << name;
      // ISO slip: a positive kappa drives forward in either running direction.
      EXPECT_GT(out.Fx_N, 0.0) << name << " vx " << vx;
    }
    rtire_slip_input bad{};
    bad.Fz_N = kNaN;
    bad.vx_mps = 10;
    rtire_force_output out{};
    ASSERT_EQ(rtire_evaluate(o.tyre, &bad, &out), RTIRE_OK);
    EXPECT_TRUE(std::isfinite(out.Fx_N) && std::isfinite(out.Fy_N) && std::isfinite(out.Mz_Nm));
    EXPECT_NE(out.health & RTIRE_HEALTH_NONFINITE_INPUT, 0u) << name;
  }
}

TEST(CSide, MountingSideMirrorsAHandedFileAndTagsTheState) {
  // builtin:mf61_car is a LEFT file with PEY3, QDZ3, QEZ4 != 0: mounted on the right it is the
  // mirror image, F(right; kappa, alpha, gamma) = (Fx, -Fy, Mz -> -Mz)(left; kappa, -alpha, -gamma).
  const std::string text = MfText();
  rtire_config left_cfg = rtire_config_default(), right_cfg = rtire_config_default();
  left_cfg.side = RTIRE_SIDE_LEFT;
  right_cfg.side = RTIRE_SIDE_RIGHT;
  rtire_tyre *as_file = nullptr, *left = nullptr, *right = nullptr;
  rtire_error err{};
  ASSERT_EQ(rtire_tyre_create("builtin:mf61_car", nullptr, 1e-3, &as_file, &err), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create("builtin:mf61_car", &left_cfg, 1e-3, &left, &err), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create("builtin:mf61_car", &right_cfg, 1e-3, &right, &err), RTIRE_OK);
  rtire_geometry g{};
  ASSERT_EQ(rtire_tyre_geometry(right, &g), RTIRE_OK);
  EXPECT_EQ(g.side, RTIRE_SIDE_RIGHT);
  EXPECT_EQ(g.Fz_nominal_N, 4500.0) << "FNOMIN of mf61_car";
  ASSERT_EQ(rtire_tyre_geometry(as_file, &g), RTIRE_OK);
  EXPECT_EQ(g.side, RTIRE_SIDE_LEFT) << "the file's TYRESIDE";
  EXPECT_GT(g.R0_m, 0.2);
  EXPECT_EQ(rtire_tyre_geometry(nullptr, &g), RTIRE_NULL_ARGUMENT);
  rtire_slip_input in{};
  in.Fz_N = 4000;
  in.kappa = 0.03;
  in.alpha_rad = 0.05;
  in.gamma_rad = 0.02;
  in.vx_mps = 20;
  in.mu_road = 1;
  rtire_slip_input mirrored = in;
  mirrored.alpha_rad = -in.alpha_rad;
  mirrored.gamma_rad = -in.gamma_rad;
  rtire_force_output f_file{}, f_left{}, f_right{};
  ASSERT_EQ(rtire_evaluate(as_file, &in, &f_file), RTIRE_OK);
  ASSERT_EQ(rtire_evaluate(left, &in, &f_left), RTIRE_OK);
  ASSERT_EQ(rtire_evaluate(right, &mirrored, &f_right), RTIRE_OK);
  EXPECT_EQ(Bits(f_left.Fy_N), Bits(f_file.Fy_N)) << "the file's own side is the file";
  EXPECT_NEAR(f_right.Fy_N, -f_left.Fy_N, 1e-9 * std::fabs(f_left.Fy_N));
  EXPECT_NEAR(f_right.Mz_Nm, -f_left.Mz_Nm, 1e-9 * std::fabs(f_left.Mz_Nm));
  EXPECT_NEAR(f_right.Fx_N, f_left.Fx_N, 1e-9 * std::fabs(f_left.Fx_N));
  rtire_force_output f_right_same{};
  ASSERT_EQ(rtire_evaluate(right, &in, &f_right_same), RTIRE_OK);
  EXPECT_GT(std::fabs(f_right_same.Fy_N - f_left.Fy_N), 1.0) << "N: the mirrored law differs";
  // A state is the tyre's: a left tyre's blob does not restore into a right one.
  std::vector<unsigned char> blob(rtire_tyre_state_size());
  ASSERT_EQ(rtire_tyre_get_state(left, blob.data(), blob.size()), RTIRE_OK);
  EXPECT_NE(rtire_tyre_set_state(right, blob.data(), blob.size()), RTIRE_OK);
  EXPECT_EQ(rtire_tyre_set_state(left, blob.data(), blob.size()), RTIRE_OK);
  // A side out of range is rejected with the field.
  rtire_config bad = rtire_config_default();
  bad.side = 3;
  rtire_tyre* none = nullptr;
  EXPECT_EQ(rtire_tyre_create("builtin:mf61_car", &bad, 1e-3, &none, &err), RTIRE_INVALID_ARGUMENT);
  EXPECT_STREQ(err.key, "side");
  EXPECT_EQ(none, nullptr);
  // A law without sidedness is the same on either side.
  rtire_tyre *h_left = nullptr, *h_right = nullptr;
  ASSERT_EQ(rtire_tyre_create("builtin:harty_car", &left_cfg, 1e-3, &h_left, &err), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create("builtin:harty_car", &right_cfg, 1e-3, &h_right, &err), RTIRE_OK);
  rtire_force_output h_l{}, h_r{};
  ASSERT_EQ(rtire_evaluate(h_left, &in, &h_l), RTIRE_OK);
  ASSERT_EQ(rtire_evaluate(h_right, &in, &h_r), RTIRE_OK);
  EXPECT_EQ(Bits(h_l.Fy_N), Bits(h_r.Fy_N));
  ASSERT_EQ(rtire_tyre_geometry(h_right, &g), RTIRE_OK);
  EXPECT_EQ(g.side, RTIRE_SIDE_AS_FILE);
  for (rtire_tyre* t : {as_file, left, right, h_left, h_right}) rtire_tyre_destroy(t);
}

TEST(CGeometry, TheLoadedRadiusOfALoadCarriesItForEveryBuiltin) {
  for (const std::string& name : BuiltinNames()) {
    rtire_tyre* t = nullptr;
    rtire_error err{};
    ASSERT_EQ(rtire_tyre_create(("builtin:" + name).c_str(), nullptr, 1e-3, &t, &err), RTIRE_OK) << name;
    rtire_geometry g{};
    ASSERT_EQ(rtire_tyre_geometry(t, &g), RTIRE_OK);
    EXPECT_GT(g.R0_m, 0.1) << name;
    const double Fz_N = g.Fz_nominal_N > 0 ? g.Fz_nominal_N : 4000.0;
    double Rl_m = 0;
    ASSERT_EQ(rtire_tyre_loaded_radius(t, Fz_N, &Rl_m), RTIRE_OK) << name;
    EXPECT_LT(Rl_m, g.R0_m) << name;
    rtire_slip_level_input in{};
    in.use_penetration = true;
    in.pen_m = g.R0_m - Rl_m;
    in.vx_mps = 10;
    in.omega_radps = 10 / Rl_m;
    in.mu_road = 1;
    rtire_output out{};
    ASSERT_EQ(rtire_tyre_step_slip(t, &in, &out), RTIRE_STEP_ACCEPTED) << name;
    EXPECT_NEAR(out.contact.Fz_N, Fz_N, 1e-6 * Fz_N) << name << ": the step carries the load";
    for (double bad : {-1.0, kNaN, 1e12})
      EXPECT_EQ(rtire_tyre_loaded_radius(t, bad, &Rl_m), RTIRE_INVALID_ARGUMENT) << name << " " << bad;
    EXPECT_EQ(rtire_tyre_loaded_radius(t, Fz_N, nullptr), RTIRE_NULL_ARGUMENT);
    rtire_tyre_destroy(t);
  }
}

TEST(CNames, StatusHealthAndResultNames) {
  EXPECT_STREQ(rtire_status_name(RTIRE_OK), "ok");
  EXPECT_STREQ(rtire_status_name(RTIRE_PARSE_ERROR), "parse error");
  EXPECT_STREQ(rtire_status_name(RTIRE_STATE_MODEL), "state of another tyre");
  EXPECT_STREQ(rtire_status_name(12345), "unknown status");
  for (std::uint32_t bit = 1; bit <= RTIRE_HEALTH_REJECTED; bit <<= 1) {
    EXPECT_GT(std::strlen(rtire_health_bit_name(bit)), 0u) << bit;
    char cpp[64];
    FormatHealth(Health{bit}, cpp, sizeof cpp);
    EXPECT_STREQ(rtire_health_bit_name(bit), cpp);
  }
  EXPECT_STREQ(rtire_health_bit_name(3u), "");
  EXPECT_STREQ(rtire_step_result_name(RTIRE_STEP_REJECTED_HELD), "rejected-held");
  EXPECT_STREQ(rtire_version(), "0.1.0");
}

TEST(CNoAllocation, StepsEvaluateAndStateNeverAllocate) {
  OwnedTyre o;
  ASSERT_EQ(o.Init(MfText()), RTIRE_OK);
  std::vector<unsigned char> blob(rtire_tyre_state_size());
  rtire_output out{};
  rtire_force_output fo{};
  rtire_slip_input ev{};
  ev.Fz_N = 3000;
  ev.vx_mps = 10;
  rtire_slip_level_input sl{};
  sl.Fz_N = 3000;
  sl.vx_mps = 10;
  test::AllocGuard guard;
  for (int i = 0; i < 500; ++i) {
    rtire_wheel_input in = Rolling(i * 1e-3);
    if (i % 97 == 0) in.omega_radps = kNaN;
    (void)rtire_tyre_step(o.tyre, &in, &out);
    (void)rtire_tyre_step_slip(o.tyre, &sl, &out);
    (void)rtire_evaluate(o.tyre, &ev, &fo);
    (void)rtire_tyre_get_state(o.tyre, blob.data(), blob.size());
    (void)rtire_tyre_set_state(o.tyre, blob.data(), blob.size());
  }
  EXPECT_EQ(guard.allocations(), 0);
}

// The library's own heap calls, not only this executable's: librtire.so resolves malloc, free and
// operator new/delete to this executable's (support/alloc_guard.cpp), as test_capi_alloc_probe
// shows with a build of the library that allocates. Every built-in tyre: rtire_tyre_init, the
// roads' inits and attaching (the envelope's cams prepared), steps, steps on a grid road and on a
// host road, evaluations, state save and restore.
TEST(CNoAllocation, EveryBuiltinInitStepAndStateInsideTheLibrary) {
  constexpr int kSteps = 1000;
  const std::vector<test::TyreHeapCalls> tyres = test::MeasureLibraryHeapCalls(kSteps);
  EXPECT_EQ(tyres.size(), rtire_builtin_count());
  for (const test::TyreHeapCalls& t : tyres) {
    EXPECT_EQ(t.init_status, RTIRE_OK) << t.name;
    EXPECT_GT(t.steps_accepted, kSteps * 9 / 10) << t.name;
    EXPECT_GT(t.road_steps_accepted, kSteps * 9 / 10) << t.name;
    EXPECT_EQ(test::HeapCallList(t.init), "none") << t.name << ": rtire_tyre_init, road inits, attach";
    EXPECT_EQ(test::HeapCallList(t.run), "none") << t.name << ": " << kSteps << " steps";
    std::printf("%s: heap calls: rtire_tyre_init, road inits, attach %s; %d rounds of step, step_slip, "
                "evaluate, get_state, set_state, step_road %s\n", t.name.c_str(), test::HeapCallList(t.init).c_str(),
                kSteps, test::HeapCallList(t.run).c_str());
  }
}

// ---- threads -----------------------------------------------------------------------------------

/// Runs 8 tyres (every built-in, cycled) for `steps` steps; the outputs of the last step each.
void RunEight(std::vector<rtire_tyre*> tyres, int steps, rtire_output* last) {
  for (std::size_t k = 0; k < tyres.size(); ++k) {
    for (int i = 0; i < steps; ++i) {
      rtire_wheel_input in = Rolling(i * 1e-3);
      in.centre_vel_E_mps[1] += 0.1 * static_cast<double>(k);
      (void)rtire_tyre_step(tyres[k], &in, &last[k]);
    }
  }
}

TEST(CThreads, TwoThreadsOfEightTyresEqualTheSerialRunBitForBit) {
  const std::vector<std::string> names = BuiltinNames();
  const auto make = [&](std::vector<rtire_tyre*>& v) {
    for (int k = 0; k < 8; ++k) {
      rtire_tyre* t = nullptr;
      rtire_config cfg = rtire_config_default();
      if (names[static_cast<std::size_t>(k) % names.size()] == "harty_tg2") cfg.shape = RTIRE_SHAPE_TOROIDAL;
      ASSERT_EQ(rtire_tyre_create(("builtin:" + names[static_cast<std::size_t>(k) % names.size()]).c_str(),
                                  &cfg, 1e-3, &t, nullptr),
                RTIRE_OK);
      v.push_back(t);
    }
  };
  std::vector<rtire_tyre*> serial_a, serial_b, par_a, par_b;
  make(serial_a);
  make(serial_b);
  make(par_a);
  make(par_b);
  constexpr int kSteps = 2000;
  rtire_output s_a[8], s_b[8], p_a[8], p_b[8];
  RunEight(serial_a, kSteps, s_a);
  RunEight(serial_b, kSteps, s_b);
  std::thread ta(RunEight, par_a, kSteps, p_a);
  std::thread tb(RunEight, par_b, kSteps, p_b);
  ta.join();
  tb.join();
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(SameOutput(s_a[k], p_a[k])) << k;
    EXPECT_TRUE(SameOutput(s_b[k], p_b[k])) << k;
    EXPECT_TRUE(std::isfinite(p_a[k].contact.Fy_N));
  }
  for (auto* v : {&serial_a, &serial_b, &par_a, &par_b}) {
    for (rtire_tyre* t : *v) rtire_tyre_destroy(t);
  }
}

}  // namespace
}  // namespace rtire
