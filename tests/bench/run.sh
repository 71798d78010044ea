#!/usr/bin/env bash
# npm run bench: every benchmark in tests/bench, one after another. They print figures and
# ratios against peers measured in the same process, and assert nothing about time.
set -euo pipefail
cd "$(dirname "$0")/../.."
bash widgets/build/setup.sh --test  # the site benchmark needs Debian chromium
bash widgets/build/build.sh
for b in tests/bench/bench_*.py; do
  printf '\n\033[1m==> %s\033[0m\n' "$b"
  PYTHONPATH=engine/src .venv/bin/python "$b"
done
printf '\n\033[1m==> %s\033[0m\n' tests/bench/bench_site.mjs
node tests/bench/bench_site.mjs
printf '\n\033[1m==> %s\033[0m\n' tests/bench/bench_figures.mjs
node tests/bench/bench_figures.mjs
