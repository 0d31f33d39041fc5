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
#define CAPI_ROW(s, f, cpp_field) CAPI_FIELD(s, f)
#define CAPI_ZERO_ROW(s, f) CAPI_FIELD(s, f)
#define CAPI_TABLE(table, s) table(CAPI_ROW, CAPI_ZERO_ROW)
  RTIRE_CAPI_STRUCTS(CAPI_STRUCT)
  RTIRE_CAPI_HAND_FIELDS(CAPI_FIELD)
  RTIRE_ABI_TABLES(CAPI_TABLE)
#undef CAPI_STRUCT
#undef CAPI_FIELD
#undef CAPI_ROW
#undef CAPI_ZERO_ROW
#undef CAPI_TABLE
  return n;
}

static size_t RoundUp(size_t n, size_t align) { return (n + align - 1u) / align * align; }

/* The alignment of a field of `size` bytes in the tabled structs (double, arrays of double, bool,
 * uint32_t, structs of doubles): the largest power of two dividing its size, at most 8. */
static size_t FieldAlign(size_t size) {
  size_t a = 1;
  while (a < 8u && size % (2u * a) == 0u) a *= 2u;
  return a;
}

size_t capi_table_check(long drop_row, size_t* tables, const char** first_bad) {
  size_t bad = 0;
  size_t end = 0;
  long row = 0;
  int ok = 1;
  *tables = 0;
  *first_bad = "";
/* Each row's field starts where the previous one ends, rounded up to its alignment. */
#define CHECK_FIELD(s, f)                                                        \
  if (row++ != drop_row) {                                                       \
    if (offsetof(s, f) != RoundUp(end, FieldAlign(sizeof(((s*)0)->f)))) ok = 0;  \
    end = offsetof(s, f) + sizeof(((s*)0)->f);                                   \
  }
#define CHECK_ROW(s, f, cpp_field) CHECK_FIELD(s, f)
#define CHECK_ZERO_ROW(s, f) CHECK_FIELD(s, f)
/* ... and the last one ends the struct but for its tail padding (every tabled struct holds a
 * double: 8-byte aligned). */
#define CHECK_TABLE(table, s)                       \
  end = 0;                                          \
  ok = 1;                                           \
  table(CHECK_ROW, CHECK_ZERO_ROW)                  \
  if (RoundUp(end, 8u) != sizeof(s)) ok = 0;        \
  if (!ok && bad++ == 0) *first_bad = #s;           \
  ++*tables;
  RTIRE_ABI_TABLES(CHECK_TABLE)
#undef CHECK_FIELD
#undef CHECK_ROW
#undef CHECK_ZERO_ROW
#undef CHECK_TABLE
  return bad;
}
