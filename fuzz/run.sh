#!/usr/bin/env bash
# Fuzz one target for a bounded time and fold what it found back into the committed corpus.
#   fuzz/run.sh TARGET SECONDS      (needs `cargo +nightly fuzz build -s none` first)
# New inputs go to fuzz/work/TARGET (ignored by git); crashes to fuzz/artifacts/TARGET/.
# Afterwards the seeds plus the new inputs are minimised (-merge=1) into fuzz/corpus/TARGET.
# The last "#N DONE ... exec/s" line of fuzz/work/TARGET.log gives total execs and exec/s.
set -euo pipefail
cd "$(dirname "$0")"
t=$1; secs=$2
bin=target/x86_64-unknown-linux-gnu/release/$t
[[ -x $bin ]] || { echo "run.sh: $bin missing: run cargo +nightly fuzz build -s none" >&2; exit 1; }
mkdir -p "work/$t" "artifacts/$t" "corpus/$t"
dict=()
[[ -f "dict/$t.dict" ]] && dict=(-dict="dict/$t.dict")
nice -n 19 "$bin" "work/$t" "corpus/$t" "${dict[@]}" -max_total_time="$secs" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -timeout=10 -rss_limit_mb=1024 \
  -malloc_limit_mb=1024 -max_len=65536 -artifact_prefix="artifacts/$t/" -print_final_stats=1 >"work/$t.log" 2>&1 || true
rm -rf "work/$t.min"; mkdir -p "work/$t.min"
nice -n 19 "$bin" -merge=1 "work/$t.min" "corpus/$t" "work/$t" -timeout=10 -rss_limit_mb=1024 >"work/$t.merge.log" 2>&1 || true
if [[ -n "$(ls -A "work/$t.min")" ]]; then rm -rf "corpus/$t"; mv "work/$t.min" "corpus/$t"; fi
grep -E "^#[0-9]+.*DONE|stat::number_of_executed_units|stat::average_exec_per_sec|Test unit written|ERROR|SUMMARY" "work/$t.log" | tail -8
echo "corpus/$t: $(ls "corpus/$t" | wc -l) files, artifacts: $(ls "artifacts/$t" | wc -l)"
