/* C functions of the C ABI tests (capi_host.c), callable from the C++ tests. */
#ifndef RTIRE_TESTS_CAPI_HOST_H
#define RTIRE_TESTS_CAPI_HOST_H

#include <stddef.h>

#include "rtire/rtire.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Builds a tyre from property text in C-owned memory (rtire_tyre_init) and steps it through
 *  n wheel inputs; outputs[i] and results[i] per step. Returns the init status. */
rtire_status capi_replay(const char* tir, size_t tir_len, const rtire_config* config, double dt_s,
                         const rtire_wheel_input* inputs, size_t n, rtire_output* outputs,
                         rtire_step_result* results);

/** The same at slip level, through rtire_tyre_create(spec). */
rtire_status capi_replay_slip(const char* spec, const rtire_config* config, double dt_s,
                              const rtire_slip_level_input* inputs, size_t n,
                              rtire_output* outputs, rtire_step_result* results);

typedef struct capi_layout_entry {
  const char* name; /**< "struct" (its sizeof) or "struct.field" (its offsetof) */
  size_t value;
} capi_layout_entry;

/** The sizeof and offsetof of every C ABI struct and field as the C compiler lays them out;
 *  returns the count (entries filled up to capacity). */
size_t capi_layout(capi_layout_entry* entries, size_t capacity);

/** Whether the rows of port/capi/abi_fields.h cover every byte of their structs but padding:
 *  in each table, every field starts where the previous one ends (rounded up to its alignment)
 *  and the last one ends the struct. Returns the number of tables that do not, *tables the
 *  number checked, *first_bad the first failing struct's name ("" if none). drop_row >= 0
 *  leaves out that row (counted over all tables in order) to show the check finds a missing
 *  field; -1 checks the tables as they are. */
size_t capi_table_check(long drop_row, size_t* tables, const char** first_bad);

#ifdef __cplusplus
}
#endif

#endif
