#!/usr/bin/env bash
# Installs the build into a fresh prefix (cmake --install), builds examples/consumer against it
# as a clean project (find_package(quadcraft CONFIG)), runs it on a mesh and checks the kit.
#   tests/consumer/run_consumer_test.sh BUILD_DIR SOURCE_DIR CXX_FLAGS EXE_LINKER_FLAGS
set -euo pipefail
build="$1"; src="$2"; cxx_flags="$3"; exe_flags="$4"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/include/quadcraft/quadcraft.h"
test -f "$work/prefix/lib/cmake/quadcraft/quadcraftConfig.cmake"
# Only the API header is installed: no pipeline header.
if [ "$(find "$work/prefix/include" -name '*.h' | wc -l)" != 1 ]; then
  echo "consumer test: headers other than quadcraft/quadcraft.h installed" >&2
  exit 1
fi
cmake -S "$src/examples/consumer" -B "$work/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$exe_flags" >/dev/null
cmake --build "$work/consumer" >/dev/null
out="$("$work/consumer/consumer" "$src/examples/cylinder.off" "$work/kit" 2>"$work/stderr")"
echo "$out"
grep -q "6/6 write" "$work/stderr"
for f in report.json pieces.obj page-01.svg patterns.pdf viewer.html; do test -s "$work/kit/$f"; done
python3 - "$work/kit/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
assert len(r["pieces"]) >= 1 and r["pages"] >= 1, r.get("pages")
PY
# A bad input is an Error with the CLI's exit code (3), not a crash.
set +e
"$work/consumer/consumer" "$src/examples/no-such-mesh.obj" "$work/kit2" 2>"$work/stderr2"
rc=$?
set -e
[ "$rc" = 3 ] || { echo "consumer test: a missing mesh gave exit code $rc" >&2; cat "$work/stderr2" >&2; exit 1; }
grep -q "no-such-mesh.obj" "$work/stderr2"
test ! -e "$work/kit2"
echo "consumer test: passed"
