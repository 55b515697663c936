#!/usr/bin/env bash
# The viewer's browser test (tests/viewer/viewer_test.mjs) on three kits made here: the pawn (a
# CSG model), the cow (an organic model) and a capsule with vertex colours (a textured kit).
#   tests/viewer/run_viewer_tests.sh QUADCRAFT SOURCE_DIR
# Exits 77 (skipped) when Node.js or Chromium is missing; scripts/setup installs both.
set -euo pipefail
bin="$1"
src="$2"
chromium="${QC_CHROMIUM:-$(command -v chromium || true)}"
if ! command -v node >/dev/null || [ -z "$chromium" ] || [ ! -d "$src/viewer/node_modules/puppeteer-core" ]; then
  echo "viewer test: Node.js, Chromium or viewer/node_modules is missing (scripts/setup installs them)" >&2
  exit 77
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
python3 "$src/scripts/make-colour-set" "$work/models" >/dev/null
"$bin" unfold "$src/examples/pawn.stl" -o "$work/pawn" --quiet
"$bin" unfold "$src/examples/spot.obj" -o "$work/spot" --quiet
"$bin" unfold "$work/models/capsule_rgb.obj" -o "$work/capsule_rgb" --quiet
node "$src/tests/viewer/viewer_test.mjs" "$chromium" "$work/pawn" "$work/spot" "$work/capsule_rgb"
