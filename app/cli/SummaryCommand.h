#pragma once
// `apsida-cli summary DIR [--out FILE.csv]` (shared/spec/cli.md, "Commands added by the open
// issues"): every result.json below DIR (the runs of `process`, one output folder each, however
// they were spread over cores or nodes: GNU parallel, a Slurm array) gathered into one CSV, one row
// per run in path order:
//   path,well,run_start,stations_ok,stations_rejected,spans,qc_flags,warnings,td_md_m,
//   ellipse95_major_m,ellipse95_minor_m,tvd95_m
// (the accuracy columns empty where a run states none; qc_flags counts the run's, the stations'
// and the spans' flags). Standard output without --out. A result.json that is not one is an
// io::InputError "FILE: what"; a DIR without any is one too.

#include <iosfwd>
#include <string>

namespace apsida::cli {

int runSummary(const std::string& dir, const std::string& outPath, std::ostream& out,
               std::ostream& err);

}  // namespace apsida::cli
