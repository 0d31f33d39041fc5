/* The C side of the C ABI tests, compiled as C99 (-std=c99 -pedantic -Werror): it builds tyres
 * in its own memory and steps them, and reports the struct layout as the C compiler sees it.
 * The googletest side (test_capi.cpp) gives the inputs and compares with the C++ API. */
#include "capi_host.h"

#include <stdlib.h>
#include <string.h>

#include "capi_layout.h"

/* C99 has no aligned_alloc: over-allocate and align by hand. */
static void* AlignUp(void* p, size_t align) {
  const size_t a = (size_t)p;
  return (void*)(((a + align - 1u) / align) * align);
}

rtire_status capi_replay(const char* tir, size_t tir_len, const rtire_config* config, double dt_s,
                         const rtire_wheel_input* inputs, size_t n, rtire_output* outputs,
                         rtire_step_result* results) {
  const size_t size = rtire_tyre_storage_size();
  const size_t align = rtire_tyre_storage_align();
  const size_t ws_size = rtire_parse_workspace_size();
  unsigned char* raw = (unsigned char*)malloc(size + align);
  unsigned char* workspace = (unsigned char*)malloc(ws_size);
  rtire_tyre* tyre = NULL;
  rtire_error error;
  rtire_status status = RTIRE_OUT_OF_MEMORY;
  size_t i;
  if (raw != NULL && workspace != NULL) {
    status = rtire_tyre_init(AlignUp(raw, align), size, tir, tir_len, config, dt_s, workspace,
                             ws_size, &tyre, &error);
  }
  free(workspace); /* needed only during init */
  if (status == RTIRE_OK) {
    for (i = 0; i < n; ++i) results[i] = rtire_tyre_step(tyre, &inputs[i], &outputs[i]);
  }
  free(raw);
  return status;
}

rtire_status capi_replay_slip(const char* spec, const rtire_config* config, double dt_s,
                              const rtire_slip_level_input* inputs, size_t n,
                              rtire_output* outputs, rtire_step_result* results) {
  rtire_tyre* tyre = NULL;
  const rtire_status status = rtire_tyre_create(spec, config, dt_s, &tyre, NULL);
  size_t i;
  if (status != RTIRE_OK) return status;
  for (i = 0; i < n; ++i) results[i] = rtire_tyre_step_slip(tyre, &inputs[i], &outputs[i]);
  rtire_tyre_destroy(tyre);
  return status;
}

size_t capi_layout(capi_layout_entry* entries, size_t capacity) {
  size_t n = 0;
#define CAPI_STRUCT(s)                                                   \
  if (n < capacity) {                                                    \
    entries[n].name = #s;                                                \
    entries[n].value = sizeof(s);                                        \
  }                                                                      \
  ++n;
#define CAPI_FIELD(s, f)                                                 \
  if (n < capacity) {                                                    \
    entries[n].name = #s "." #f;                                         \
    entries[n].value = offsetof(s, f);                                   \
  }                                                                      \
  ++n;
  RTIRE_CAPI_STRUCTS(CAPI_STRUCT)
  RTIRE_CAPI_FIELDS(CAPI_FIELD)
#undef CAPI_STRUCT
#undef CAPI_FIELD
  return n;
}
