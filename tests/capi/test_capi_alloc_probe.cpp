// The positive control of the C ABI's allocation check: this executable links
// librtire_alloc_probe.so, librtire built with RTIRE_ALLOC_PROBE (port/capi/rtire_c.cpp), which
// makes one malloc and one free in every rtire_tyre_init and one operator new[](nothrow) and one
// operator delete[] in every rtire_tyre_step. The same measurement as test_capi's
// CNoAllocation.EveryBuiltinInitStepAndStateInsideTheLibrary must count exactly those calls: the
// guard sees a heap call made inside the shared library, through C and through C++.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "capi/library_heap_calls.h"

namespace rtire {
namespace {

TEST(CAllocProbe, TheGuardCountsEveryHeapCallMadeInsideTheLibrary) {
  constexpr int kSteps = 200;
  const std::vector<test::TyreHeapCalls> tyres = test::MeasureLibraryHeapCalls(kSteps);
  EXPECT_EQ(tyres.size(), rtire_builtin_count());
  for (const test::TyreHeapCalls& t : tyres) {
    ASSERT_EQ(t.init_status, RTIRE_OK) << t.name;
    EXPECT_EQ(test::HeapCallList(t.init), "malloc 1, free 1") << t.name << ": rtire_tyre_init";
    EXPECT_EQ(test::HeapCallList(t.run), "operator new[](nothrow) 200, operator delete[] 200")
        << t.name << ": " << kSteps << " steps";
    std::printf("%s (probe): heap calls: rtire_tyre_init %s; %d rounds %s\n", t.name.c_str(),
                test::HeapCallList(t.init).c_str(), kSteps, test::HeapCallList(t.run).c_str());
  }
}

}  // namespace
}  // namespace rtire
