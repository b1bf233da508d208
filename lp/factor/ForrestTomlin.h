// lp::detail::ForrestTomlinUpdates — the storage of BasisFactor's Forrest–Tomlin (FT) updates of
// the U factor (J. Forrest, J. Tomlin 1972; the scheme of HiGHS's HFactor::updateFT), used in
// place of a product-form eta when a basis column is replaced.
//
// Representation. A fresh factorisation gives B = L·U·Q with the steps ("slots") 0..rank−1 of U
// in pivot order: slot k pivots on row slotRow[k] and basis position slotPos[k]. Replacing the
// column at position r (slot kr) by a_q:
//   1. the row of slot kr is eliminated from U with the rows of the later slots: a row eta
//      R = I − e_t mᵀ in row space (t = slotRow[kr]; m_i = −y_i / y_kr with y = U⁻ᵀ e_kr, one
//      partial transposed solve), applied after L in ftran and before Lᵀ in btran;
//   2. slot kr is retired ("dead") and a new slot is appended at the end of the order, on the
//      same row and on position r, whose column is the spike R·L⁻¹·a_q (entries at the rows of
//      live slots, all earlier in the order: U stays triangular) and whose diagonal is the
//      spike's entry at row t.
// Entries are stored by row (appended columns, row etas) and nothing is ever searched or
// deleted: ftran runs in reverse slot order (appended slots first, then the fresh steps), so an
// entry that points at a row eliminated by a later update is pushed only after that row's new
// slot has read it, and btran runs in slot order (fresh steps push along U's rows, appended slots
// pull their columns), so such a row has not been written yet when an older column pulls it;
// retired slots neither read nor write. That is exactly the elimination the update performed,
// and the fresh part of U is read in place (BasisFactor's column- and row-wise copies, the same
// loops as without updates), so no row copy is ever updated.
//
// Sign records (split-twin exchanges, B ← B·D) are folded into a per-slot sign (a column scale of
// U: ftran negates the slot's output, btran its input), exact as before. Row batches
// (BasisFactor::addLogicalRowChange) stay post-U records; while any post-U record other than a
// sign is held, pivots fall back to product-form etas (the eta file must be a left factor of B⁻¹
// that an FT update can pass through).
//
// Stability: the new diagonal is compared with α_r·u_kr,kr·sign (the same number computed from
// the FTRAN'd column); a relative disagreement above kDiagonalTolerance flags the factor for
// refactorisation (BasisFactor::needsRefactor()).
//
// Measured (issue 20; bench_horizon with LPCTL_BENCH_HORIZON_FT=1 against the product form on
// the same recorded LPs, 2026-12-23, machine shared with other builds, load 6–9 on 2 cores):
// - Update size: mass-offset H = 200 (m = 400, nnz(L+U) ≈ 590): 13.7 row-eta + 20.6 spike
//   entries per FT update against 196 entries per product-form eta, so the density limit is
//   reached after 68.6 updates instead of 15.5: 76 instead of 326 refactorisations per run, and
//   callgrind's factorize instructions fall from 41.9 M to 10.2 M (2000 samples, 1 replay).
// - But the solves do not get cheaper: the MPC basis's B⁻¹ columns are dense, so every solve is a
//   full sweep of L and U (≈ 1000 entries) whatever the update form, and the FT solves here are
//   not hypersparse (they visit every slot). Instructions in Simplex::solveInPlace, FT / product
//   form: mass-offset H = 200 548 M / 507 M (+8 %), arm-offset H = 50 191 M / 157 M (+22 %; its
//   per-sample row batches send most pivots back to product-form etas, 3.0 FT updates per
//   refactorisation), arm-wall H = 50 865 M / 845 M (+2 %; 65 % of its solve instructions are
//   refactorisations the update form does not touch). Per-sample times (µs, median / p99):
//   mass-offset H = 200 3.61 / 108 against 3.31 / 121, arm-offset 3.32 / 42.6 against 2.60 / 40.9,
//   arm-wall 3.89 / 73.7 against 3.40 / 71.6. Hence off by default (SolverOptions::
//   forrestTomlinUpdates); it also changes x at rounding level (u by up to 5e-12 on mass-offset,
//   8e-11 on arm-wall, 3.5e-6 on the ill-conditioned chain-long) and so the pivot sequence of
//   some samples. What would make it win: hypersparse FT solves (a reach over the fresh U graph
//   plus the appended slots) and row batches kept inside U (an entry at the logical's slot).
//
// Memory: reserve() at set-up; the update path and the solves allocate nothing while the update
// counts and entries stay within BasisFactor's refactorisation limits.
#pragma once

#include <vector>

namespace lp::detail {

struct ForrestTomlinUpdates {
  static constexpr double kDiagonalTolerance = 1e-8;

  bool active = false;    // slot arrays initialised from the fresh factor (first update)
  int numUpdates = 0;     // FT column replacements since the factorisation
  int numSlots = 0;       // fresh rank + appended slots
  bool unstable = false;  // a new diagonal disagreed with α_r (refactorise)
  // Per slot (capacity m + maxUpdates): row, basis position, 1/diagonal, ±1 sign, retired flag.
  std::vector<int> slotRow, slotPos;
  std::vector<double> slotInvDiag, slotSign;
  std::vector<char> dead;
  bool anyNegative = false;  // some slot sign was flipped (btran then scales its inputs)
  std::vector<int> posSlot;  // current live slot of each basis position
  // Appended column of slot rank + a: entries colStart[a]..colStart[a+1] (row, value).
  std::vector<int> colStart, colRow;
  std::vector<double> colValue;
  // Row eta e: target row rTarget[e], entries rStart[e]..rStart[e+1] (source row, multiplier).
  std::vector<int> rStart, rTarget, rIndex;
  std::vector<double> rValue;
  // Work (all zero between calls): the appended slots' btran inputs, the row-indexed spike.
  std::vector<double> input, spike;

  // Capacity for m rows, maxUpdates replacements and entryCapacity stored entries.
  void reserve(int m, int maxUpdates, std::size_t entryCapacity);
  // Back to "no update" (after a factorisation); keeps capacity.
  void reset();
  // Stored entries (appended columns and row etas), for the density limit.
  std::size_t entries() const { return colRow.size() + rIndex.size(); }
};

}  // namespace lp::detail
