#!/usr/bin/env bash
# The main job: installs what is needed, builds the release preset and processes the bundled
# sample raw log (a simulated point survey of a deviated well, resources/samples/): the station
# table, the trajectory and the well passport (PDF) come out in build/sample-stations-apsida/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target apsida-cli
cli=build/release/app/cli/apsida-cli
out=build/sample-stations-apsida
echo "== apsida-cli process resources/samples/sample-stations.las --out $out --report $out/passport.pdf"
"$cli" process resources/samples/sample-stations.las --out "$out" --report "$out/passport.pdf"
echo "== $out/stations.csv (first columns) and its truth: resources/samples/sample-stations.truth.csv"
cut -d, -f1,2,4,7-11 "$out/stations.csv"
