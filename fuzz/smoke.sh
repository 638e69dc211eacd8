#!/usr/bin/env bash
# CI fuzz smoke (≤ 60 s): each harness for 4 s on its committed corpus. Needs the nightly
# toolchain and already-built harnesses (a cold `cargo +nightly fuzz build -s none` builds the whole
# dependency tree again, far over the budget); otherwise prints why and exits 0. The stable
# `cargo test` replay of fuzz/corpus*/ and fuzz/regressions/ runs in CI regardless.
set -uo pipefail
cd "$(dirname "$0")"
if ! rustup run nightly rustc --version >/dev/null 2>&1; then echo "fuzz smoke: skipped: no nightly toolchain"; exit 0; fi
bins=target/x86_64-unknown-linux-gnu/release
targets=$(sed -n 's/^name = "\(.*\)"$/\1/p' Cargo.toml | grep -v seebeseen-fuzz)
for t in $targets; do
  [[ -x $bins/$t ]] || { echo "fuzz smoke (nightly harnesses): skipped: harness $t not built (run: cd fuzz && cargo +nightly fuzz build -s none); the stable mutation smoke ran in cargo test (tests/bad_input_replay.rs)"; exit 0; }
done
fail=0
for t in $targets; do
  mkdir -p "artifacts/$t"
  # -runs bounds the work on a fast machine, -max_total_time on a slow one; new inputs go to a scratch dir.
  scratch=$(mktemp -d)
  if ! "$bins/$t" "$scratch" "corpus/$t" -max_total_time=4 -timeout=5 -rss_limit_mb=1024 -runs=200000 \
      -artifact_prefix="artifacts/$t/" >/dev/null 2>"artifacts/$t/smoke.log"; then
    echo "fuzz smoke: $t FAILED (see fuzz/artifacts/$t/)"; tail -n 5 "artifacts/$t/smoke.log"; fail=1
  fi
  rm -rf "$scratch"
done
[[ $fail == 0 ]] && echo "fuzz smoke: $(wc -w <<<"$targets") targets ok"
exit $fail
