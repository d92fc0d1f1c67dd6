/* Must NOT compile: without `#define TM_EXPERIMENTAL` the header declares no experimental
 * call (ffi-tests/Makefile compiles it once per call, WHICH = 1 to 16: each refused without the
 * define, accepted with it). */
#include "transmomo.h"

#if WHICH == 1
void *f(void) { return (void *)&tm_retarget_task_run; }
#elif WHICH == 2
void *f(void) { return (void *)&tm_retarget_task_plan; }
#elif WHICH == 3
void *f(void) { return (void *)&tm_retarget_grouped; }
#elif WHICH == 4
void *f(void) { return (void *)&tm_retarget_grouped_workspace_size; }
#elif WHICH == 5
void *f(void) { return (void *)&tm_stream_group_state_size; }
#elif WHICH == 6
void *f(void) { return (void *)&tm_stream_group_init; }
#elif WHICH == 7
void *f(void) { return (void *)&tm_stream_group_join; }
#elif WHICH == 8
void *f(void) { return (void *)&tm_stream_group_leave; }
#elif WHICH == 9
void *f(void) { return (void *)&tm_stream_group_push; }
#elif WHICH == 10
void *f(void) { return (void *)&tm_stream_group_push_confidence; }
#elif WHICH == 11
void *f(void) { return (void *)&tm_stream_group_provisional_member; }
#elif WHICH == 12
void *f(void) { return (void *)&tm_stream_group_provisional; }
#elif WHICH == 13
void *f(void) { return (void *)&tm_stream_group_flush_member; }
#elif WHICH == 14
void *f(void) { return (void *)&tm_stream_group_flush; }
#elif WHICH == 15
void *f(void) { return (void *)&tm_stream_group_failed; }
#elif WHICH == 16
void *f(void) { return (void *)&tm_target_retarget_many; }
#endif
