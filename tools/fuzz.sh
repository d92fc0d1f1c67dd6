#!/usr/bin/env bash
# Coverage-guided fuzzing of every target in tests/fuzz_targets/ with AFL++ (cargo-afl, stable
# Rust): SECONDS each (default 60). A crash or hang is copied into fuzz/regressions/TARGET/
# (replayed by `cargo test` from then on) and fails the run. With --update-corpus the
# queue's small new-coverage inputs join fuzz/corpus/TARGET/.
#   tools/fuzz.sh [SECONDS] [--update-corpus]
set -euo pipefail
cd "$(dirname "$0")/.."
secs=60
update=0
for a in "$@"; do
  case "$a" in
    --update-corpus) update=1 ;;
    *) secs="$a" ;;
  esac
done
command -v cargo-afl >/dev/null || { echo "fuzz.sh: cargo-afl is not installed (cargo install cargo-afl)" >&2; exit 2; }
export AFL_NO_UI=1 AFL_SKIP_CPUFREQ=1 AFL_I_DONT_CARE_ABOUT_MISSING_CRASHES=1 AFL_QUIET=1 AFL_NO_AFFINITY=1
(cd fuzz && cargo afl build --release)
out=target/afl
failed=0
for t in ${TRANSMOMO_FUZZ_TARGETS:-safetensors ops cabi npy json}; do
  rm -rf "$out/$t"
  mkdir -p "$out"
  # -t: per-input time limit in ms (a 160-frame op input takes a few ms).
  (cd fuzz && cargo afl fuzz -i "corpus/$t" -o "../$out/$t" -t 2000 -V "$secs" "target/release/fuzz_$t") \
    > "$out/$t.log" 2>&1 || true
  stats="$out/$t/default/fuzzer_stats"
  if [ ! -f "$stats" ]; then
    # A machine where AFL++ cannot run (no fork server, a sandbox) is not a finding: say so;
    # TRANSMOMO_REQUIRE_FUZZ=1 makes it a failure.
    echo "fuzz.sh: WARNING: $t: AFL++ did not start (see $out/$t.log)" >&2
    tail -20 "$out/$t.log" >&2
    [ "${TRANSMOMO_REQUIRE_FUZZ:-0}" = 1 ] && failed=1
    continue
  fi
  val() { awk -F' *: *' -v k="$1" '$1 == k { print $2 }' "$stats"; }
  crashes=$(find "$out/$t/default/crashes" "$out/$t/default/hangs" -type f ! -name README.txt 2>/dev/null | wc -l)
  echo "fuzz $t: $(val execs_done) executions in $(val run_time) s ($(val execs_per_sec)/s), corpus $(val corpus_count), edges $(val edges_found)/$(val total_edges) ($(val bitmap_cvg)), crashes+hangs $crashes"
  if [ "$crashes" -gt 0 ]; then
    mkdir -p "fuzz/regressions/$t"
    for f in "$out/$t/default/crashes"/id* "$out/$t/default/hangs"/id*; do
      [ -f "$f" ] && cp "$f" "fuzz/regressions/$t/$(sha1sum "$f" | cut -c1-16)"
    done
    failed=1
  fi
  if [ "$update" = 1 ]; then
    # The queue's new-coverage inputs under 4 KB, at most 150 (the corpus stays small in
    # git; the large seeds stay as they are).
    n=0
    for f in "$out/$t/default/queue"/id*; do
      # The seeds come back as ",orig:" entries (hard links to the corpus itself): skip them.
      case "$f" in *,orig:*) continue ;; esac
      [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 4096 ] || continue
      cp "$f" "fuzz/corpus/$t/q$(sha1sum "$f" | cut -c1-15)"
      n=$((n + 1))
      [ "$n" -ge 150 ] && break
    done
    echo "fuzz $t: corpus now $(ls "fuzz/corpus/$t" | wc -l) inputs"
  fi
done
exit "$failed"
