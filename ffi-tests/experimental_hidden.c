/* Must NOT compile: without `#define TM_EXPERIMENTAL` the header declares no experimental
 * call (ffi-tests/Makefile compiles it once per call, WHICH = 1 to 4: each refused without the
 * define, accepted with it). */
#include "transmomo.h"

#if WHICH == 1
void *f(void) { return (void *)&tm_retarget_task_run; }
#elif WHICH == 2
void *f(void) { return (void *)&tm_retarget_task_plan; }
#elif WHICH == 3
void *f(void) { return (void *)&tm_retarget_grouped; }
#else
void *f(void) { return (void *)&tm_retarget_grouped_workspace_size; }
#endif
