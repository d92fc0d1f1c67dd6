# C and C++ tests of libtransmomo. `make check` builds the library (cargo), then runs the C99
# and C++17 programs linked statically and dynamically, under AddressSanitizer+UBSan, and
# the C program's single-threaded quick subset under valgrind (no errors, no leaks;
# `check-valgrind-more` adds its threaded and heavy tests, the C++ suite and the boundary
# suite). LIBDIR and FIXTURES can be overridden.
ROOT     ?= $(abspath ..)
LIBDIR   ?= $(ROOT)/target/release
FIXTURES ?= $(ROOT)/fixtures
BUILD    ?= build
CC       ?= cc
CXX      ?= c++
WARN      = -Wall -Wextra -Werror -pedantic
CFLAGS   ?= -O1 -g
CPPFLAGS  = -I$(ROOT)/include -I. -DTM_EXPERIMENTAL
SYSLIBS   = -lpthread -ldl -lm -lrt -lutil
WRAP      = -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=posix_memalign,--wrap=free
SAN       = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
VALGRIND  = valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=definite,indirect,possible --errors-for-leak-kinds=definite,indirect,possible -q

PROGS = $(BUILD)/c_static $(BUILD)/c_shared $(BUILD)/cpp_static $(BUILD)/cpp_shared \
        $(BUILD)/c_asan $(BUILD)/cpp_asan $(BUILD)/example_static $(BUILD)/stream_example \
        $(BUILD)/options_compat $(BUILD)/boundary_asan $(BUILD)/boundary_shared $(BUILD)/abi \
        $(BUILD)/promises_asan

.PHONY: all check check-valgrind-more bench lib clean header-checks bench-groups
all: $(PROGS)

lib:
	cd $(ROOT) && cargo build --release -p transmomo-ffi

$(LIBDIR)/libtransmomo.a $(LIBDIR)/libtransmomo.so: lib

$(BUILD):
	mkdir -p $(BUILD)

$(BUILD)/c_static: test_api.c common.c common.h $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(CPPFLAGS) -DTT_COUNT_ALLOC -pthread test_api.c common.c $(LIBDIR)/libtransmomo.a $(WRAP) $(SYSLIBS) -o $@
$(BUILD)/c_shared: test_api.c common.c common.h $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(CPPFLAGS) -pthread test_api.c common.c -L$(LIBDIR) -ltransmomo -Wl,-rpath,$(LIBDIR) $(SYSLIBS) -o $@
$(BUILD)/cpp_static: test_api.cpp common.c common.h $(ROOT)/include/transmomo.hpp $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(CPPFLAGS) -c common.c -o $(BUILD)/common_cpp.o
	$(CXX) -std=c++17 $(WARN) $(CFLAGS) $(CPPFLAGS) -pthread test_api.cpp $(BUILD)/common_cpp.o $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
$(BUILD)/cpp_shared: test_api.cpp common.c common.h $(ROOT)/include/transmomo.hpp $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(CPPFLAGS) -c common.c -o $(BUILD)/common_cpp.o
	$(CXX) -std=c++17 $(WARN) $(CFLAGS) $(CPPFLAGS) -pthread test_api.cpp $(BUILD)/common_cpp.o -L$(LIBDIR) -ltransmomo -Wl,-rpath,$(LIBDIR) $(SYSLIBS) -o $@
$(BUILD)/c_asan: test_api.c common.c common.h $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(SAN) $(CPPFLAGS) -pthread test_api.c common.c $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
$(BUILD)/cpp_asan: test_api.cpp common.c common.h $(ROOT)/include/transmomo.hpp $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(SAN) $(CPPFLAGS) -c common.c -o $(BUILD)/common_asan.o
	$(CXX) -std=c++17 $(WARN) $(CFLAGS) $(SAN) $(CPPFLAGS) -pthread test_api.cpp $(BUILD)/common_asan.o $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
# A program with its own declarations of the shortest tm_options layout (no header), run
# against today's library: the options contract grows without breaking it.
$(BUILD)/options_compat: test_options_compat.c $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) test_options_compat.c -L$(LIBDIR) -ltransmomo -Wl,-rpath,$(LIBDIR) -lm -o $@
# Every pair of every call's buffers overlapped (test_boundary.c), under ASan+UBSan and shared.
$(BUILD)/boundary_asan: test_boundary.c common.c common.h $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(SAN) $(CPPFLAGS) test_boundary.c common.c $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
$(BUILD)/boundary_shared: test_boundary.c common.c common.h $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(CPPFLAGS) test_boundary.c common.c -L$(LIBDIR) -ltransmomo -Wl,-rpath,$(LIBDIR) $(SYSLIBS) -o $@
# The header's smaller promises (test_promises.c), under ASan+UBSan.
$(BUILD)/promises_asan: test_promises.c common.c common.h $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) $(SAN) $(CPPFLAGS) test_promises.c common.c $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
# Frozen layouts and status values, and the shared library loaded and unloaded repeatedly.
$(BUILD)/abi: test_abi.c common.c common.h $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) $(CFLAGS) -I$(ROOT)/include -I. test_abi.c common.c -ldl -o $@
# The header alone compiles as C++11 (the oldest it promises), and hides the experimental
# calls unless TM_EXPERIMENTAL is defined.
header-checks:
	$(CXX) -std=c++11 $(WARN) -fsyntax-only -x c++ $(ROOT)/include/transmomo.h
	$(CXX) -std=c++11 $(WARN) -fsyntax-only -DTM_EXPERIMENTAL -x c++ $(ROOT)/include/transmomo.h
	for w in $$(seq 1 16); do \
	  $(CC) -std=c99 -Wall -Wextra -Werror -fsyntax-only -DWHICH=$$w -DTM_EXPERIMENTAL -I$(ROOT)/include experimental_hidden.c && \
	  ! $(CC) -std=c99 -Wall -Wextra -Werror -fsyntax-only -DWHICH=$$w -I$(ROOT)/include experimental_hidden.c 2>/dev/null || exit 1; \
	done
# The README's C example, compiled exactly as the README shows it.
$(BUILD)/example_static: example.c $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) -I$(ROOT)/include example.c $(LIBDIR)/libtransmomo.a -lpthread -ldl -lm -o $@

# Latency through the C ABI, static and shared, beside the Rust CLI's figure on the same
# model and input; fails if the library is not on the CPU's best kernels.
BENCH_MODEL ?= $(ROOT)/models/demo_f16.safetensors
BENCH_FRAMES ?= 64
BENCH_ITERS ?= 200
BENCH_THREADS ?= 1
BENCH_PARTS ?= $(BENCH_THREADS)
$(BUILD)/bench_static: bench.c common.c common.h $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) -O2 $(CPPFLAGS) -pthread bench.c common.c $(LIBDIR)/libtransmomo.a $(SYSLIBS) -o $@
$(BUILD)/bench_shared: bench.c common.c common.h $(LIBDIR)/libtransmomo.so | $(BUILD)
	$(CC) -std=c99 $(WARN) -O2 $(CPPFLAGS) -pthread bench.c common.c -L$(LIBDIR) -ltransmomo -Wl,-rpath,$(LIBDIR) $(SYSLIBS) -o $@
bench: lib $(BUILD)/bench_static $(BUILD)/bench_shared
	cd $(ROOT) && cargo build --release --bin transmomo
	$(BUILD)/bench_static c-static $(BENCH_MODEL) $(BENCH_FRAMES) $(BENCH_ITERS) $(BENCH_THREADS) $(BENCH_PARTS)
	$(BUILD)/bench_shared c-shared $(BENCH_MODEL) $(BENCH_FRAMES) $(BENCH_ITERS) $(BENCH_THREADS) $(BENCH_PARTS)
	$(ROOT)/target/release/transmomo bench --model $(BENCH_MODEL) --frames $(BENCH_FRAMES) --iters $(BENCH_ITERS)

# Stream groups of 1, 4, 16, 64 members (independent, shared source), separate streams, two
# threads over 64, one source onto 16 targets: the static library, per member-frame.
bench-groups: lib $(BUILD)/bench_static
	BENCH_GROUPS=1 $(BUILD)/bench_static c-static $(BENCH_MODEL) 64 $(BENCH_ITERS)

# The README's streaming example, compiled as the README shows it.
$(BUILD)/stream_example: stream_example.c $(LIBDIR)/libtransmomo.a | $(BUILD)
	$(CC) -std=c99 $(WARN) -I$(ROOT)/include stream_example.c $(LIBDIR)/libtransmomo.a -lpthread -ldl -lm -o $@

check: lib all header-checks
	$(BUILD)/abi $(FIXTURES) $(LIBDIR)/libtransmomo.so
	$(BUILD)/c_static $(FIXTURES)
	$(BUILD)/options_compat $(FIXTURES)
	$(BUILD)/c_shared $(FIXTURES)
	$(BUILD)/cpp_static $(FIXTURES)
	$(BUILD)/cpp_shared $(FIXTURES)
	ASAN_OPTIONS=detect_leaks=1 $(BUILD)/c_asan $(FIXTURES)
	ASAN_OPTIONS=detect_leaks=1 $(BUILD)/cpp_asan $(FIXTURES)
	ASAN_OPTIONS=detect_leaks=1 $(BUILD)/boundary_asan $(FIXTURES)
	$(BUILD)/boundary_shared $(FIXTURES)
	ASAN_OPTIONS=detect_leaks=1 $(BUILD)/promises_asan $(FIXTURES)
	TT_QUICK=1 TT_SUBSET=light $(VALGRIND) $(BUILD)/c_shared $(FIXTURES)
	cd $(ROOT) && $(abspath $(BUILD))/example_static
	cd $(ROOT) && $(abspath $(BUILD))/stream_example
	cd $(ROOT) && $(VALGRIND) $(abspath $(BUILD))/stream_example > /dev/null
	@echo "ffi-tests: all programs passed"

# Under valgrind too, for tools/test.sh --full: the C program's threaded and heavy tests
# (threads, stress, task chunks, the recommended reading: 6 of its 8 minutes there), the C++
# suite's quick subset and the boundary suite. (The whole C suite without TT_QUICK took over 10
# minutes on the 2-core VM, its 8-thread stress tests serialised; it runs whole natively and
# under ASan+UBSan.)
check-valgrind-more: lib $(BUILD)/c_shared $(BUILD)/cpp_static $(BUILD)/boundary_shared
	TT_QUICK=1 TT_SUBSET=heavy $(VALGRIND) $(BUILD)/c_shared $(FIXTURES)
	TT_QUICK=1 $(VALGRIND) $(BUILD)/cpp_static $(FIXTURES)
	$(VALGRIND) $(BUILD)/boundary_shared $(FIXTURES) > /dev/null

clean:
	rm -rf $(BUILD)
