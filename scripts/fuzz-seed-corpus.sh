#!/bin/sh
# Assembles the seed corpus of the LAS fuzzer (docs/FUZZING.md) into the directory $1:
# the raw logs of tests/data/rawlog (good and bad) and the small files of the LAS corpus.
set -eu
out=${1:?usage: fuzz-seed-corpus.sh OUTDIR}
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${APSIDA_SHARED_DIR:-$root/../shared}
mkdir -p "$out"
cp "$root"/tests/data/rawlog/good-small.las "$out"/
for f in "$root"/tests/data/rawlog/bad/*.las; do cp "$f" "$out/bad-$(basename "$f")"; done
if [ -d "$shared/reference/las-corpus" ]; then
  find "$shared/reference/las-corpus" -name '*.las' -size -64k | while read -r f; do
    cp "$f" "$out/corpus-$(echo "${f#"$shared"/reference/las-corpus/}" | tr / _)"
  done
fi
echo "$(ls "$out" | wc -l) seed files in $out"
