#!/usr/bin/env bash
# The installed package, as an embedder sees it: `cmake --install` the build into a temporary prefix, build
# examples/embed against it (find_package(shipnav), no shipnav sources), and check that the embedded Engine
# gives the same solution as `shipnav run` on the same recorded voyage; then run it with the initialization on.
#   bash scripts/package_test.sh [BUILD_DIR]     (a ctest test of the Release build: label `package`)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=$(realpath "${1:-build}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S examples/embed -B "$work/embed" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
  > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/embed" > "$work/build.log" || { cat "$work/build.log"; exit 1; }

# One config for the simulation, `shipnav run` and the example (the filter's sensor sigmas come from it).
cat > "$work/c.yaml" <<'YAML'
simulation:
  duration_s: 600
  seed: 21
imu:
  rate_hz: 50
init:
  window:
    length_s: 400
  xy:
    method: none
YAML
shipnav="$work/prefix/bin/shipnav"
"$shipnav" simulate --config "$work/c.yaml" --out "$work/voyage" > /dev/null
"$shipnav" run --config "$work/c.yaml" --voyage "$work/voyage" --out "$work/run" \
  --set output.nav_csv_interval_s=0 > /dev/null
"$work/embed/embed_engine" "$work/c.yaml" "$work/voyage" "$work/embed.csv" | tee "$work/embed.out"

# The example's columns are nav.csv's first ones (nav.csv adds the truth-error columns).
ncol=$(head -1 "$work/embed.csv" | tr ',' '\n' | wc -l)
rows=$(($(wc -l < "$work/embed.csv") - 1))
if ! cut -d, -f1-"$ncol" "$work/run/nav.csv" | diff -q - "$work/embed.csv" > /dev/null; then
  echo "package_test: the embedded engine differs from shipnav run:"
  cut -d, -f1-"$ncol" "$work/run/nav.csv" | diff - "$work/embed.csv" | head -20
  exit 1
fi
echo "package_test: the embedded engine equals shipnav run: $rows solutions, $ncol columns"

"$work/embed/embed_engine" "$work/c.yaml" "$work/voyage" "$work/embed_init.csv" --init | tee "$work/init.out"
grep -q "initialization done: strategy butterworth" "$work/init.out"
grep -q "initialization applied" "$work/init.out"
echo "package_test: passed"
