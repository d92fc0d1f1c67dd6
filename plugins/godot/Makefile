# The Godot 3.x plug-in: bin/libtransmomo_gd.so (GDNative, C99) linked against a built
# libtransmomo.a, and the bundled demo model beside it. Then, in this folder:
#   godot3-server --no-window --path .      (runs main.tscn: the headless test and demo)
ROOT   ?= $(abspath ../..)
LIBDIR ?= $(ROOT)/target/release
CC     ?= cc
CFLAGS ?= -O2 -g
WARN    = -Wall -Wextra -Werror -std=c99 -pedantic -Wno-overlength-strings

.PHONY: all lib clean test valgrind
all: bin/libtransmomo_gd.so bin/demo_f16.safetensors

lib:
	cd $(ROOT) && cargo build --release -p transmomo-ffi

$(LIBDIR)/libtransmomo.a: lib

# -Bsymbolic and a version script: only the GDNative entry points are exported, and the
# library's own symbols resolve inside the plug-in (two plug-ins each linking a copy cannot
# collide).
bin/libtransmomo_gd.so: src/transmomo_gd.c $(ROOT)/include/transmomo.h $(LIBDIR)/libtransmomo.a exports.map
	$(CC) $(WARN) $(CFLAGS) -fPIC -shared -Igodot_headers -I$(ROOT)/include src/transmomo_gd.c \
	  $(LIBDIR)/libtransmomo.a -Wl,--version-script=exports.map -Wl,-Bsymbolic -lpthread -ldl -lm -o $@

bin/demo_f16.safetensors: $(ROOT)/models/demo_f16.safetensors
	cp $< $@

# The headless test (what tools/test.sh runs): one line "N passed, 0 failed", exit 0.
test: all
	LANG=C.UTF-8 timeout 300 godot3-server --no-window --path . 2>&1 | tee .godot-test.log | grep -E "passed|per frame|FAILED|SCRIPT ERROR" ; \
	  grep -q "^[0-9]* passed, 0 failed$$" .godot-test.log

# The scene under valgrind: no invalid access, nothing definitely lost (Godot keeps some of
# its own allocations to exit; those are reachable or "possibly lost" inside Godot).
valgrind: all
	LANG=C.UTF-8 timeout 1200 valgrind --error-exitcode=1 --leak-check=full --show-leak-kinds=definite,possible \
	  --errors-for-leak-kinds=definite --num-callers=40 --log-file=.godot-valgrind.log \
	  godot3-server --no-window --path . > .godot-test.log 2>&1; s=$$?; \
	  grep -E "ERROR SUMMARY|definitely lost|possibly lost" .godot-valgrind.log; \
	  grep -q "^[0-9]* passed, 0 failed$$" .godot-test.log && exit $$s

clean:
	rm -f bin/libtransmomo_gd.so bin/demo_f16.safetensors .godot-test.log .godot-valgrind.log
