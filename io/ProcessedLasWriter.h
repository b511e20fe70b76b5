#pragma once
// The processed survey as LAS 2.0 (io/LasWriter.h): one row per trajectory point, curves
//   DEPT.M  measured depth        INCL.DEG  inclination      AZIM.DEG  true azimuth
//   TVD.M   true vertical depth   NS.M      north (+) / south  EW.M      east (+) / west
//   DLS.DEG/10M  dogleg severity over the interval from the point before (0 at the first)
//   AZSD.DEG     1σ of the azimuth (NULL where not defined: a vertical station)
//   GAZM.DEG     grid azimuth, only with ExportContext::grid
// ~W: STRT/STOP/STEP (STEP 0 unless the MD step is constant), NULL, COMP WELL FLD LOC SRVC DATE
// UWI, LATI/LONG [DEG], ELEV/EKB [M] where known; ~P: the azimuth reference and the method;
// ~O: the software, its version, the source log and the trajectory's tie-on.

#include <string>

#include "ExportContext.h"
#include "core/processing/Processing.h"

namespace apsida::io {

/// The LAS text (written, like every export, with io/AtomicFile.h writeFileAtomically).
std::string processedLas(const core::ProcessedRun& run, const ExportContext& context);

}  // namespace apsida::io
