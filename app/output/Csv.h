// app::writeCsv — a run's CSV: the header of app/output/CsvColumns.h, then one row per sample
// from t = 0; numbers with 17 significant digits (round-trip exact, the %.17g form); lp_status as
// the word of lp::toString. The CSV is the interface other tools read (README "CSV columns").
#pragma once

#include <iosfwd>

#include "app/run/Recorder.h"

namespace app {

// Writes header and rows. Throws std::runtime_error if the stream fails.
void writeCsv(std::ostream& out, const Recorder& record);

}  // namespace app
