#!/usr/bin/env bash
# A browser test of monoscan: run.sh <monoscan binary> <work folder> <test: report | label>
# Installs playwright-core (pinned in package-lock.json) with `npm ci` into the work folder
# once, makes a tiny simulated dataset, and runs <test>.test.mjs against the system Chromium.
# Exits 77 (CTest's "skipped") with a message when node, npm or chromium is absent or the npm
# registry cannot be reached. MONOSCAN_SCREENSHOT=<png> keeps the report's screenshot there
# (docs/images/report.png is made so).
set -euo pipefail
bin=$1
work=$2
test=$3
here=$(cd "$(dirname "$0")" && pwd)
chromium=${MONOSCAN_CHROMIUM:-/usr/bin/chromium}

skip() { echo "SKIPPED: $*"; exit 77; }
command -v node >/dev/null || skip "node is not installed (scripts/install-deps)"
command -v npm >/dev/null || skip "npm is not installed (scripts/install-deps)"
[ -x "$chromium" ] || skip "$chromium is not installed (scripts/install-deps)"

mkdir -p "$work/node"
# npm ci once per lock file: the lock's copy in node/ says which one is installed.
if ! cmp -s "$here/package-lock.json" "$work/node/package-lock.json" ||
   [ ! -d "$work/node/node_modules/playwright-core" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$work/node/"
  (cd "$work/node" && npm ci --no-audit --no-fund --loglevel=error >npm.log 2>&1) ||
    skip "npm ci of playwright-core failed (no npm registry?): $(tail -1 "$work/node/npm.log")"
fi
cp "$here"/*.mjs "$work/node/"

run() { "$bin" -q "$@" >"$work/last.log" 2>&1 || { cat "$work/last.log"; exit 1; }; }
case "$test" in
  report)
    data=$work/report/data
    rm -rf "$work/report"
    run sim --world lab --out "$data" --frames 6 --size 320x240 --rate 1 --no-sweep \
      --sheet-frames 0
    run train --dataset "$data" --frames 0:3 --out "$work/report/model.yaml"
    run scan --model "$work/report/model.yaml" --dataset "$data" --columns 16 \
      --out "$work/report/scans"
    run eval --dataset "$data" --scans "$work/report/scans" --model "$work/report/model.yaml" \
      --no-pictures \
      --json "$work/report/metrics.json"
    run report --dataset "$data" --scans "$work/report/scans" --model "$work/report/model.yaml" \
      --out "$work/report/html"
    shot=${MONOSCAN_SCREENSHOT:-$work/report/report.png}
    node "$work/node/report.test.mjs" "$work/report/html" "$work/report/metrics.json" "$shot"
    ;;
  label)
    node "$work/node/label.test.mjs" "$bin" "$work/label"
    ;;
  *) echo "run.sh: unknown test '$test'" >&2; exit 2 ;;
esac
