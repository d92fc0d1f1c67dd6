/* Must NOT compile: without `#define TM_EXPERIMENTAL` the header declares no experimental
 * call (ffi-tests/Makefile checks that this file is refused, and accepted with the define). */
#include "transmomo.h"

typedef tm_status (*run_fn)(const struct tm_model *, const struct tm_task_plan *, size_t, size_t, const float *,
                            const float *, float *, size_t, void *, size_t);

run_fn task_run(void) { return tm_retarget_task_run; }
