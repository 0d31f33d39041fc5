// The start-up of an application in its two forms, for the flash, RAM and stack budgets of
// docs/embedded.md: RTIRE_PROBE_TIR parses the compiled-in harty_car.tir into a static
// tir::Document and loads it (LoadModel); otherwise the model comes from the committed model
// blob (LoadModelBlob), and neither the parser nor the Document is linked. Both then configure
// a Tire and step it once. budget_check.cmake reads the ELF sizes and the stack line.
#include <cstddef>
#include <new>

#include "harness.h"
#include "rtire/law_load.h"
#include "rtire/port/baremetal.h"
#include "rtire/tire.h"
#include "step.h"
#if defined(RTIRE_PROBE_TIR)
#include "blobs.h"
#include "rtire/model.h"
#include "rtire/tir.h"
#else
#include "rtire/model_blob.h"
extern "C" {
extern const unsigned char rtire_model_harty_car[];
extern const std::size_t rtire_model_harty_car_size;
}
#endif

namespace rtire::target {
namespace bm = rtire::port::baremetal;
namespace {

#if defined(RTIRE_PROBE_TIR)
constexpr const char* kProbe = "tir";
// The Document constructed at start-up in zeroed storage (.bss): a `tir::Document g_doc;` would
// be constant-initialised and put its 93 KiB image in .data, i.e. in flash too.
alignas(tir::Document) unsigned char g_doc_storage[sizeof(tir::Document)];
#else
constexpr const char* kProbe = "blob";
#endif
Model g_model;
Tire g_tire;
StepOutput g_out;

__attribute__((noinline)) bool LoadAndConfigure() noexcept {
#if defined(RTIRE_PROBE_TIR)
  tir::Document& doc = *::new (static_cast<void*>(g_doc_storage)) tir::Document;
  const Blob* text = FindBlob("harty_car.tir");
  if (text == nullptr || doc.Parse(text->data).status != Status::kOk) return false;
  LoadError err;
  if (LoadModel(doc, g_model, err) != Status::kOk) return false;
#else
  if (LoadModelBlob(rtire_model_harty_car, rtire_model_harty_car_size, g_model) != BlobStatus::kOk)
    return false;
#endif
  return g_tire.Configure(g_model, TireConfig{}, Dt{}) == Status::kOk;
}

}  // namespace

int TargetTest() noexcept {
  const std::uintptr_t sp = bm::StackPointer();
  bm::PaintStack();
  const bool ok = LoadAndConfigure();
  const std::size_t stack = bm::StackUsedBelow(sp);
  TARGET_EXPECT(ok);
  WheelInput in;
  in.carrier.centre_pos_E_m = Vec3(0, 0, Real(0.29));  // in contact: R0 is 0.3 m
  (void)StepTire(g_tire, in, g_out);
  TARGET_EXPECT(g_tire.state().tick == 1);
  Print("budget startup_stack_bytes_");
  Print(kProbe);
  Print("_harty_car ");
  PrintUnsigned(stack);
  Print("\n");
  return Finish(kProbe);
}

}  // namespace rtire::target
