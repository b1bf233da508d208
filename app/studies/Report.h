// app::runReport — `lpctl report [--out output/report] [--quick]`: runs the report's experiments
// (shared/method.md) and this project's additions, and writes one self-contained static page
// DIR/index.html (inline CSS, no scripts, no network resources; its images are files in DIR) with,
// per experiment, what the report states beside what was measured here (figure and table), the
// parameters of every run, and the exact command that reproduces it (`--out` under DIR):
//   mass-lqr      LP against LQR on the point mass at u_max 10 and 4.5 N (one `lpctl compare`)
//   chain         the integrator chain n = 400 at u_max 10 and 4 (compare)
//   arm           the two-link arm on the circle, reference at k (the report's) and at k+1 (compare)
//   mass-ref      the point mass with the reference at k and at k+1 (compare)
//   horizon       mass-offset, arm-offset, arm-wall: the receding-horizon scenarios (one figure each)
//   runtime       the runtime study at the report's sizes: orders 50, 100, ..., 1000 (N = 2n + 1 in the
//                 compact form), 10 samples each (the report's mean over 10), simplex, GLPK, CLP,
//                 warm and cold, with its figure
// --quick (the test suite's): every run 0.3 s long, the runtime study at orders 20, 50 with 3
// samples and simplex, GLPK; the page says so at its top. Each experiment's files go to
// DIR/<experiment>/; one progress line per experiment on stderr (no carriage returns).
#pragma once

namespace app {}  // the command: runReportCommand / reportOptions in app/cli/Command.h
