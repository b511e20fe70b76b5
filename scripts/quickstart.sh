#!/usr/bin/env bash
# The main job: installs what is needed, builds the release preset and runs apsida-cli on the
# bundled sample (for now the seed paper's dividing-head bench table, with all three estimators).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target apsida-cli
cli=build/release/app/cli/apsida-cli
table=resources/samples/paper-bench-table.csv
for estimator in paper corrected lsq; do
  echo "== apsida-cli bench $table --estimator $estimator"
  "$cli" bench "$table" --estimator "$estimator"
done
