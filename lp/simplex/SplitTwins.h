// Internal: lp::detail::SplitTwins — split-variable twins: columns j and k with a_k = −a_j, as in
// e = e⁺ − e⁻ for a cost w|e|.
//
// Why: when the sign of many errors changes in one sample (the chain's n/2 states crossing
// their reference at once), each basic e⁺_i goes negative and the plain dual simplex swaps it for
// e⁻_i with one full iteration each (row pricing, ratio test, two ftrans, an LU update), i.e.
// hundreds of pivots for what is a change of sign. This is the breakpoint of a piecewise-linear
// cost w|e| being crossed (Fourer, "A simplex algorithm for piecewise-linear programming I",
// Math. Programming 33, 1985); here it is done for all such rows at once:
//
//   B' = B·D (D diagonal, −1 at the exchanged positions S)  ⇒  B'⁻¹ = D·B⁻¹,  x_B' = D·x_B,
//   y' = y + B⁻ᵀg with g_k = −(c_v + c_t) for k ∈ S,         d' = d − [A −I]ᵀ(y' − y),
//   d'_v = c_v + c_t for the leaving v (at its lower bound 0), d'_t = 0.
//
// One sparse btran and one sparse row pricing for all of S, a sign record in the factor (no LU
// update, no fill), unchanged dual steepest-edge weights (ρ' = ±ρ). The exchange is taken only
// when d' stays dual feasible, so the dual simplex that follows keeps its invariant; otherwise it
// is skipped and the dual simplex pivots as before. When the exchange removed every primal
// infeasibility, the driver does not start the dual simplex at all (it would rebuild its
// infeasibility list over m, find no row and end with the same basis and values).
//
// Cost (issue 20; callgrind of bench/profile_sample, the chain n = 1000 compact, sample 4713 at
// t = 3π/2: 0 pivots, 492 twins exchanged, Δy on 492 of the m = 1000 rows; the solver's
// solveInPlace, in instructions). 252.3 k before, of which the exchange 160.3 k (its own loops
// 85.8 k, the btran 33.2 k, the row pricing 32.9 k, the sign record 8.4 k) and the dual
// simplex's O(m) infeasibility rebuild 26.0 k; a sample without exchange costs ~50 k. Same
// operations in the same order for every value that reaches the solution (every scenario CSV
// byte-identical, bench/profile_sample's hash of all 6284 chain solutions unchanged):
// - Kept: no dual simplex after an exchange that left every basic feasible: −26.0 k.
// - Kept: the loops on raw pointers (VarStatus and the marks are chars, whose stores made the
//   loops reload every vector) and the candidate scan testing x_v < −tolP first (508 of the
//   1000 basics are feasible): the exchange's own loops 88.2 k → 72.2 k.
// - Kept: a dense Δy (≥ kDenseRowFraction·m, where PivotRow prices column-wise over all of A'
//   and n) priced and tested in one pass over Δy's rows (priceAndTestColumnwise: the same sums
//   as the column-wise price, for the columns met only) instead of PivotRow::price plus three
//   passes over its list (test, update, clear): 32.9 k + 20 k of loops → 33.5 k in all.
// - Kept: the factor merges a sign record into the one before it (BasisFactor.h): the chain
//   held 1249 sign entries in 13 records at this sample, applied in every ftran and btran; the
//   sample's sign work 20.4 k → 12.0 k, and a sample without exchange 53.8 k → 49.4 k.
// - Tried and removed: PivotRow::priceMetColumns (gather the non-basic columns met by Δy's
//   rows, then the column-wise sums), kept apart from the test loops: 32.3 k against price's
//   32.9 k, plus 7 k to decide between them.
// After: 185.3 k. What is left: the column-wise test 33.5 k (~68 a row: the row's two basic
// twins skipped, its logical priced and tested), the candidate scan ~24 k (33 a candidate),
// the final basis/x/d update ~20 k, the btran 22.9 k (a dense Uᵀ sweep over m for a diagonal
// U; the hypersparse reach costs as much at this density), the sign records 12 k, the sign
// merge 8.9 k, and the objective of a non-zero-pivot path summed over m (12 k).
//
// Third round (issue 20, 2026-12-24; same measure, same bits: profile_sample's hash
// 994e067f6e81d147 and every scenario CSV unchanged). The chain's compact bases are signed
// permutations (every basic column a unit column e⁺_i, e⁻_i, or u with one entry; L and U have no
// off-diagonal entry; BasisFactor::isSignedPermutation()), so on such a factor:
// - Kept: Δy entry by entry, B⁻ᵀe_k = σ_k e_r(k)/δ_k (BasisFactor::btranSignedPermutation, the
//   operations of btranSparse on each entry), O(|S|) instead of a sweep over m: btran 28.9k →
//   9.9k (7.4k with the fold below). Taken only when the column-wise test follows either way.
// - Kept: the column-wise test reads each Δy row without its one singleton twin pair (that
//   position's v and t, both basic; rowOtherIndex_, built at load): 33.5k → 16.8k.
// - Kept: the first attempt's g and basisPos set in the candidate scan, d'_v = −g, the leaving
//   status from lower_v = 0: −5.9k.
// - Kept (BasisFactor.h): the open sign record of a diagonal-U factor folded into signed
//   reciprocals, so the dense ftran (computePrimal) and the btran do not apply it afterwards;
//   U's empty column loops skipped in the dense ftran; the merged record on a raw array (its
//   emplace_back was out of line). ftran 21.9k → 11.8k (13.9k → 11.8k on a sample without
//   exchange), negateColumns 8.9k → 11.1k here (the fold's negations) but 24.4k → 11.3k at
//   sample 1571.
// - Tried and removed: Δy formed inside the column-wise test (one pass over the candidates),
//   the fixed logicals' d' left to the final loop: 141.9k → 151.7k (the final loop re-derived
//   each row: +10k; the fused pass saved 1.5k). The objective's basic sum formed in the
//   candidate scan (so objectiveValue's O(m) loop is skipped): 135.8k → 138.4k (16k in the scan
//   against the loop's 12k). The merged record resized by every position for both arrays:
//   +3.7k on removal-only exchanges (value-initialisation).
// After: sample 4713 185.3k → 134.8k instructions (computePrimal 39.2k with the ftran 11.8k;
// the exchange 83.4k: the candidate scan ~21k, the column-wise test 15.8k, the final update
// ~15k, negateColumns 11.1k, the btran 7.4k, the d' copy 3k; objectiveValue 12.0k); a sample
// without exchange 45.4k → 39.3k. Left for 0.1× (~95k): computePrimal's O(m) scatter and
// feasibility pass (~21k) and objectiveValue's O(m) sum, which the exchange could only replace
// by an order-preserving O(m) pass of its own, and the O(m) candidate scan (computePrimal
// knows the infeasible positions, but listing them costs every sample).
//
// Fourth round (issue 20, 2026-12-24; same measure, same bits):
// - Kept (BasisFactor.h): the folded record's signed reciprocals and the pivot rows by basis
//   position (posScale_, posRow_, built once per factorisation), so negateColumns and
//   btranSignedPermutation index them without posStep_: 4713 134.8k → 133.8k, 1571 135.5k →
//   134.5k (negateColumns 11.1k → 10.6k, the btran 7.4k → 6.9k), no exchange 39.3k unchanged.
// - Kept (BasisFactor.h): while folded, a merge negates posScale_ and toggles posNegated_ only;
//   the record's entries and slots are relisted from posNegated_ (O(m)) when a sparse solve, an
//   update, a row change or FT reads them. negateColumns 10.6k → 7.4k at 4713 (7.0k at 1571):
//   4713 → 130.7k, 1571 → 130.7k.
// - Kept (BasisFactor.cpp): the folded dense ftran by position (v[posRow_[pos]] · posScale_[pos]
//   into w[pos]): one gather where the step order went through pivotRow_ and pivotPos_ and, by
//   position, read the scale through pivotPos_ (which had made the median 3 % slower on the
//   clock at equal instructions). ftran 11.8k → 10.8k: 4713 → 129.7k, no exchange 39.3k →
//   38.3k.
// - Kept: the column-wise test of a signed-permutation Δy skips the row logical's basis test
//   (row i is pivoted on the exchanged v, so its logical is non-basic): 15.8k → 13.8k, 4713 →
//   127.7k.
// - Tried and removed: computePrimal fused, for a signed-permutation factor, with the candidate
//   scan and objectiveValue's sum (one pass over the positions: rhs_r(pos)·σ/δ, the scatter,
//   computePrimal's test and two sums, the candidate test, and from the first candidate on the
//   one-sum objective as after the exchange, which then skipped objectiveValue's loop; the same
//   bits, hash unchanged). Best of four variants: 4713 134.8k → 128.7k, but a sample without
//   exchange 39.3k → 41.3k. The fused pass costs ~41 instructions a position where
//   computePrimal's three loops cost 38 (rhs 4.8, ftran 11.8, scatter 21.5: each tight and
//   vectorisable), and a candidate listed inside it 62 (register spills; 71 out of line) against
//   the scan's ~25. So fusing the O(m) loops does not save instructions here; the worst sample
//   needs fewer operations per exchanged row, not fewer loops.
//
// Fifth round (issue 20, 2026-12-24; same measure but counted over lp::Simplex::solveInPlace
// alone, where the figures above count the sample's whole instrumented solve, ~5.5k more: 4713
// 122.2k, 1571 122.3k, sample 3000 without exchange 32.8k before; same bits, hash unchanged):
// - Kept: exchangeFoldedRows (a folded signed-permutation factor whose record negateColumns
//   merges into: BasisFactor::foldedNegationApplies): per candidate Δy's entry, its row's
//   logical's d' stored at once (the old d logged for a refusal) and the position negated
//   (BasisFactor::foldedSigns / commitFoldedNegation), in place of btranSignedPermutation,
//   priceAndTestColumnwise's row pass, the pending d' copy and negateColumns (31.1k → 21.8k);
//   the not fixed logicals tested after the loop (checkList_); the structurals gathered only from
//   the rows whose list is not empty (rowsWithOthers_, the chain: one row) when they are fewer
//   than Δy's rows (the loop over 492 rows with empty lists cost 5.4k). A refusal undoes the
//   logicals' d and the negations (exact) and proceeds as before. 4713 122.2k → 112.9k.
// - Kept: the candidate scan and the final basis update out of line (findCandidates,
//   updateBasis): inside exchange() they shared its registers with the attempt loop's and
//   spilled: 112.9k → 111.9k. The scan's three zero tests (lower_v, lower_t, x_t) and its
//   g ≠ 0 count on the bit patterns (a ≠ 0.0 ⇔ bits << 1 ≠ 0), the folded pass's held count
//   from the positions unnegated: scan 29.2k → 25.8k, folded pass 21.8k → 20.3k: 107.0k.
//   1571 122.3k → 107.5k; sample 3000 32.8k unchanged; all 6,284 samples 390.24M → 390.16M;
//   bench/profile_horizon mass-offset H = 50 unchanged (126.76M over all samples, the one-pivot
//   class 86.2k a sample, its failing exchange 15.15k).
// - Tried and removed: the basis, x and d update inside the same pass (with x_t, d_t, d_v
//   logged for an undo): 129.1k (the one loop held ~30 values and spilled: 109 instructions a
//   candidate against 59 + 32 for the two loops); the gather inside the per-candidate loop
//   (59 a candidate; out of it 46 + 11 for a gather over Δy's rows, then 44 with the gather
//   over rowsWithOthers_).
// Left (4713, 107.0k): computePrimal 32.7k (its ftran 10.0k; shared with every sample), the
// scan 25.8k (8 a basic, ~36 a candidate), the folded pass 20.3k (~41 a candidate), the update
// 15.8k (32 a candidate), objectiveValue 12.0k (an O(m) sum in position order).
//
// Sixth round (issue 20, 2026-12-24, helper onestep4; counted over solveInPlace, same bits:
// profile_sample's hash 994e067f6e81d147, the five profile_horizon hashes and every scenario CSV
// unchanged). Before: 4713 107,028, 1571 107,459, sample 1 (the first warm one) 100,075, sample
// 3000 (no exchange) 32,805.
// - Kept (SimplexDriver.cpp): objectiveValue's basic sum without its v < n branch, four
//   positions a round (a logical's term is ±0 and leaves the sum): 12.0k → 7.8k; 4713 → 102,789.
// - Kept: twin_ of size N (−1 for the logicals), so the scan has no v < n test: → 101,799; the
//   rare zero g counted instead of the non-zero ones: → 101,311.
// - Kept (SimplexCore.cpp): computePrimal's final pass lists the infeasible positions
//   (SimplexCore::infeasiblePos; a pair without one costs one test, as the count did in two
//   adds), and the warm dual's exchange, right after it, scans those only (findCandidates<true>;
//   every candidate is infeasible: x_v < −tolP_v = lower_v − tolP_v): the scan 24.3k → 21.2k, the
//   final pass +2.0k at 4713 (100,183), sample 1 96.6k → 90.1k, sample 3000 32.8k → 31.3k.
// - Kept: the listed scan without the basisPos[t] test (status[t] = kAtLower implies t
//   non-basic, findCandidates' comment): the loop's spills went with it, 4713 → 97,721, 1571
//   → 98,193, sample 1 → 88,845.
// - Tried and removed: findCandidates writing through output cursors (+4); exchangeFoldedRows'
//   loop split into a positions' loop and a rows' loop (to stop its 4-5 spills: 101.3k →
//   101.8k); the not-fixed logicals counted in the loop instead of listed (−3); the scatter's
//   list written branch-free under the mask test (+1.5k at 4713); one findCandidates choosing
//   between the list and all positions at run time (+2k against the two instantiations); the
//   listed scan without the x_t = 0 test (x_t = lower_t for t at its lower bound, BasisState):
//   −0.5k, kept for robustness.
// Left (4713, 97.7k): per candidate ~38 (scan) + ~41 (folded pass) + ~31 (update), each loop
// near its loads and stores; computePrimal 33.8k; objectiveValue 7.8k, an O(m) gather in
// position order that only a caller not asking for the objective avoids (TrackingLp passes
// &objective on every sample, which the controllers do not read).
//
// Seventh round (issue 20, 2026-12-24, helper onestep5; counted over solveInPlace with
// LPCTL_PROFILE_OBJECTIVE=0, as the controller solves; same bits: profile_sample's hash
// 994e067f6e81d147, the six profile_horizon hashes and every scenario CSV unchanged). Before:
// sample 1 81,040 (250 twins), 1571 90,395 (496), 4713 89,923 (492), 3000 31,281 (none).
// Sample 1 is the only exchange of the period that follows a factorisation (the cold solve's
// last), and it took the unfolded path: btranSignedPermutation 3.8k, priceAndTestColumnwise
// 9.3k, negateColumns' new record 4.1k with buildPositionArrays' O(m) pass 8.0k, and the
// dense ftran in step order (12.9k, against 10.0k by position).
// - Kept (BasisFactor.h): the position arrays built at every factorisation with U diagonal,
//   the dense ftran by position on them before any record too, and exchangeFoldedRows on an
//   empty eta file (commitFoldedNegation opens the folded record, foldedNegationApplies):
//   sample 1 81,040 -> 62,707; the others unchanged.
// - Kept (SimplexCore.h): no objective sum in computePrimal when solveInPlace is not asked for
//   J* (the controller's solve): every sample −4.5k (3000 31,283 -> 26,793; sample 1 58,216,
//   1571 85,909, 4713 85,437).
// - Kept: prefetchExchange before the listed scan. The exchange's per-variable arrays (twin_,
//   workCost, status, basisPos, d) and its row arrays (Δy, the logicals' d, σ) are touched only
//   by exchanges, and 1,571 samples of other work (the recorded trace alone streams 16 kB a
//   sample through L2) separate the chain's exchange samples: callgrind's cache model with
//   L2 = 1 MB as the last level counts 1,236 L2 misses in 4713's solve (400 in the scan alone)
//   against 403 in sample 1's, which follows the cold solve. Per-phase TSC ticks (2.6 GHz, min
//   of 30 replays, load ~4): the scan 4.8-9.2 k cold against 3.3 k with every array touched
//   first, exchangeFoldedRows 3.9-5.9 k against 3.3 k. With the prefetch (+8.5 k instructions
//   at 4713, +4.3 k at sample 1): 1571 85,909 -> 94,421, 4713 85,437 -> 93,881, sample 1
//   58,216 -> 62,533; time, per-sample minimum over 6 alternated runs of 15 replays at load 5:
//   1571 11.76 -> 9.54 us, 3142 12.14 -> 9.47, 4713 12.42 -> 9.88, sample 1 4.33 -> 4.56.
//   Tried and removed: a sweep over the whole arrays in place of the per-position prefetches
//   (5.4k instructions instead of 8.4k, but 9.9-11.0 us against 8.7-9.5 us in alternated runs);
//   the same prefetches issued by computePrimal's final pass as it lists each infeasible
//   position (so that the fills overlap the pass): 7.15-7.30 us against 6.85-6.93 (prefetcht2),
//   6.92-6.97 against 6.21-6.65 (prefetcht0), load 0.8; the listing branch, taken for half the
//   positions on an exchange sample, grew. Measured with the pass alone (TSC, min of 40, load
//   1.4): prefetchExchange takes 2.2-2.7k ticks at 4713 (~1,200 lines in flight: L3-to-L2 fill
//   bandwidth), the scan after it 3.5-4.0k, exchangeFoldedRows 2.5-3.0k, updateBasis 3.0k,
//   computePrimal 4.6k.
// - Kept: the one-candidate exchange on a folded factor through exchangeFoldedRows (exchange()
//   says why the bits are the row-wise path's). With those samples' pivots at zero, the chain's
//   single crossings (1415, 2450, 4241, 5979, ... : one twin each) became as slow as the mass
//   exchanges once those were prefetched (bench_worst_case at load 2.3: 1415 8.9-10.5 us, 5979
//   11.5 us): solveOneCandidate's btranSparse relisted the stale folded record (O(m), 7.0k) and
//   PivotRow's pricing and negateColumns touched arrays no other sample does. 1415 38,361 ->
//   28,777 instructions (35,858 on main), 5979 37,880 -> 27,533 (42,361).
// Fifth round, the horizon side (helper pivfixed; issue 20, 2026-12-24, the horizon LP's
// pivoting samples, counted over solveInPlace; same bits: every
// profile_horizon and profile_sample hash and scenario CSV unchanged). There every exchange fails
// (mass-offset H = 50, both replay passes: 915 attempts, none taken; 774 with one or two
// candidates; mostly 6+ violations, none at a row logical), and the dual simplex pivots after it.
// With one candidate at position k the exchange is the dual pivot on row k with its twin t
// entering (t's ratio is d_t = −g_k), so it fails iff another column's ratio is smaller: no
// cheaper exact test than Δy itself was found (Δy = g_k ρ_k bit for bit only for a power-of-two
// g_k; not tried).
// - Kept: the column-wise test stops at the violation that decides the failure (one candidate,
//   the last attempt, or every candidate's v meeting a marked row: exchange() returns 0 from the
//   marks so far), and with one or two candidates (or on the last attempt) prices each column as
//   its first row meets it, so that violation stops the gather too (the deciding violation came
//   at the 24th of 82 met columns on average, after the full gather over 55 rows): the test
//   8.35 k -> 3.26 k a call, the exchange 15.1 k -> 10.3 k per one-pivot sample (profile_horizon
//   LPCTL_PROFILE_CLASS=pivot1). Switched off by Simplex::setPivotSampleShortcuts(false).
// Sixth round (helper pivot4, same measure, same bits):
// - Kept: solveOneCandidate. A one-candidate exchange's Δy = B⁻ᵀ(g_k e_k) and the dual
//   simplex's first row ρ_k = B⁻ᵀe_k (the same k when the exchange fails) are one solve when
//   g_k is a power of two (|e| <= 8): the weight-1 errors' g = −2 w colScale. Over the 6,283
//   samples: 59 at mass-offset H = 50 (its weight-10 position errors do not scale), 206 at
//   H = 200, 116 at arm-wall, 145 at arm-offset, 81 at ur5-circle, 25 at chain-long; pivot1
//   (with the reach cache and the residual's zero runs) 64.27 k -> 62.13 k at mass-offset
//   H = 50. An exact test of the failure itself is still missing: for g_k not a power of two
//   the exchange's Δy is not g_k ρ_k bit for bit, and no structural reason makes every horizon
//   exchange fail (it fails because some d_j − g_k α_kj crosses zero, a value question).
//
// Owns the twin pairs (found at load, dropped for good when setCoefficient breaks a negation)
// and the exchange's work arrays; works on the shared SimplexCore. Not part of the public API.
#pragma once

#include <vector>

#include "lp/factor/SparseVector.h"
#include "lp/simplex/SimplexCore.h"

namespace lp::detail {

class SplitTwins {
 public:
  explicit SplitTwins(SimplexCore& core) : s_(core) {}

  // Finds the pairs of the loaded (scaled) matrix and sizes the work arrays.
  void find();
  // After entry p of column j changed: drops j's pair when the negation no longer holds.
  void breakIfChanged(int j, int p);
  // Whether structural column j has a twin (breakIfChanged does nothing otherwise): lets the
  // batched coefficient setter skip the call for the columns without one (O(1), inline).
  bool paired(int j) const { return twin_[j] >= 0; }
  // Before a dual simplex from a dual feasible basis: every basic split variable v that is below
  // its lower bound 0 while its twin t sits non-basic at 0 is exchanged for t in one step
  // (B ← B·D, x_t = −x_v), provided the duals stay feasible. Returns the number exchanged (0
  // when the exchange would lose dual feasibility; then nothing changed). enteredInfeasible,
  // when given, receives how many entering twins are primal infeasible (x_t outside its bounds
  // by more than tolP, computePrimal's test; their leaving v were all infeasible before).
  // listedInfeasible ≥ 0: x_B is computePrimal's and SimplexCore::infeasiblePos lists its
  // infeasible positions (that many), which hold every candidate (x_v < lower_v − tolP_v):
  // the scan visits those only.
  int exchange(int* enteredInfeasible = nullptr, int listedInfeasible = -1);
  // For tests (Simplex::setTwinExchangeShortcuts): false prices every Δy through PivotRow and
  // has the driver run the dual simplex after every exchange (the reference paths). Default true.
  void setShortcuts(bool on) { shortcuts_ = on; }
  bool shortcuts() const { return shortcuts_; }

 private:
  // For Δy (dualChange_) at or above PivotRow's row-wise density: d'_j = d_j − Δyᵀ[A' −I]_j for
  // the non-basic j that meet Δy's rows, with α_j summed as PivotRow::price's column-wise loop
  // sums it (the same bits), each d' tested for dual feasibility as it is formed. The d' go to
  // pendingVar_/pendingD_[0..*pendingCount); rows of violating j are marked in rowMark_.
  // Returns the violations. O(entries of Δy's rows + of the columns met) where the row pricing
  // was O(nnz(A') + n) and three more passes over its list.
  // exchangedRowsOnly: Δy's rows are exactly the rows of the exchanged positions, each pivoted
  // on that position's v (a signed-permutation factor); the rows are then read without their
  // one singleton twin pair (rowOtherIndex_), which is that v and its t, both basic.
  // Stops at the violation that decides the exchange fails whatever follows (count = the
  // candidates in positions_: one candidate, lastAttempt, or every candidate's v meeting a marked
  // row, i.e. exchange() returns 0 from the marks so far): then *pendingCount and the count
  // returned are partial (≥ 1), which exchange() does not read beyond "> 0" (issue 20: the
  // horizon LP's exchanges all fail, mostly with one or two candidates and 6+ violations).
  int priceAndTestColumnwise(int* pendingCount, bool exchangedRowsOnly, int count,
                             bool lastAttempt);
  // Δy = B⁻ᵀ(g_k e_k) of one candidate k into dualChange_ (the reference: btranSparse of g_k
  // e_k). When g_k = ±2^e with −8 <= e <= 8 (the horizon's errors of weight 1: g = −2 w colScale
  // with power-of-two column scales, Scaling.h), Δy and ρ_k = B⁻ᵀe_k are each other's copies
  // scaled by 2^±e: the smaller of the two is solved and the other formed from it, and ρ_k is
  // left in SimplexCore::rowEp with stashRowEp(k), so that the dual simplex's first row (k when
  // the exchange fails, as on every horizon LP) is not solved again. Same bits as the two solves:
  // a power-of-two scaling commutes with every rounding of a solve unless a result falls into
  // the subnormal range or overflows. The solved side is checked by the FE flags (underflow,
  // overflow, and overflow of the scaled copy; then it falls back to the two solves); what the
  // flags cannot see is an intermediate of the larger side above DBL_MAX (one of the solved
  // side above DBL_MAX / 2^8 ≈ 7e305), far outside any scaled LP's values.
  void solveOneCandidate();
  // Δy = B⁻ᵀg into dualChange_ (which is clear on entry) for g of the candidates
  // positions_[0..count) held in gScratch_: the reference solve, btranSparse.
  void solveDualChange(int count);
  // The test of the candidates positions_[0..count) with g in gScratch_ on a signed-permutation
  // factor whose folded sign record negateColumns would merge into, or open (an empty eta file:
  // the first exchange after a factorisation; BasisFactor::foldedNegationApplies), with the
  // negation done in the same pass: per candidate
  // Δy's entry (btranSignedPermutation's folded branch, into dualChange_), its row's non-basic
  // structurals gathered and its logical's d' stored and tested (priceAndTestColumnwise
  // (exchangedRowsOnly)'s sums and tests; the old d logged), and the position negated
  // (negateColumns' folded merge); then the gathered structurals priced and tested. Without a
  // violation their d' are stored and commitFoldedNegation ends the negation: the same bits and
  // factor state as btranSignedPermutation, priceAndTestColumnwise, the d' copy and
  // negateColumns. With one, the logicals' d and the negations are undone (the violating rows
  // stay marked in rowMark_: the state priceAndTestColumnwise leaves at a refusal). Returns the
  // violations. O(|S| + entries of the gathered columns).
  int exchangeFoldedRows(int count);
  // Software prefetch of the lines the candidate scan, exchangeFoldedRows and updateBasis will
  // touch for the listed positions (computePrimal's infeasible ones, which hold every
  // candidate): by basic v, its twin_, workCost, status, basisPos and d entries, and on a folded
  // signed-permutation factor by row i = posRow(k), Δy_i, d of i's logical and σ_k. (The twin
  // t's entries are not asked for: t's lines are other basics' v lines when the twins' two
  // column ranges both hold basics, as the chain's e⁺ and e⁻ do.) Changes no value. Why: these
  // arrays are read only by exchanges, so between the chain's exchange samples (1,571 samples
  // apart) they leave L2, and the scan's loads of them wait behind branches and each other (t =
  // twin[v], then status[t]); the prefetches have no dependency and keep many misses in flight.
  // O(listedCount). Issue 20, seventh round: numbers in the header.
  void prefetchExchange(const int* listed, int listedCount);
  // exchange()'s candidate scan over the m basics (the conditions there), or with kListed over
  // the positions listed[0..listedCount) only (computePrimal's infeasible positions, in position
  // order: the same candidates in the same order): positions_, gScratch_ and the entering twins'
  // basisPos set; returns the candidates, *nonzeroG those with g ≠ 0.
  template <bool kListed>
  int findCandidates(const int* listed, int listedCount, int* nonzeroG);
  // exchange()'s basis, x and d update for the accepted candidates positions_[0..count) (v
  // leaves at 0, t enters with x_t = −x_v, d_t = 0, d_v = −g); returns the entering twins
  // above their upper bound by more than tolP.
  int updateBasis(int count);
  // Builds rowOtherIndex_ and the row ranges from the twins and A's row pattern. O(nnz(A)),
  // at load (find()), so that no exchange in a control loop builds or allocates it.
  void buildRowOthers();

  SimplexCore& s_;
  // twin_[j] = k when structural columns j and k are exact negatives of each other in the scaled
  // matrix (a'_k = −a'_j, same pattern), e.g. the e⁺/e⁻ split of an error |e|; −1 otherwise.
  // Size N: the logicals' −1 spare findCandidates a v < n test.
  std::vector<int> twin_;
  bool hasTwins_ = false;
  bool shortcuts_ = true;
  std::vector<int> positions_;  // size m: positions exchanged by the last exchange
  std::vector<char> rowMark_;   // size m: rows of columns an exchange would make dual infeasible
  SparseVector dualChange_;     // size m: Δy = B⁻ᵀg of an exchange
  std::vector<char> colMark_;   // size n: structurals met by Δy's rows (clear between uses)
  std::vector<int> metList_;    // size n: those structurals
  std::vector<int> pendingVar_;     // size N: the j with a d' from priceAndTestColumnwise
  std::vector<double> pendingD_;    // size N: their d'
  // A by rows without each row's singleton twin pair (the two columns of a pair e⁺_i, e⁻_i whose
  // only entry is in row i) when the row holds exactly one such pair; other rows whole. Row i
  // is rowOther_[i]: in rowOtherIndex_, or in lp.arIndex (whole) once
  // breakIfChanged drops the row's pair. Built by find() at every load (the pattern, and so
  // lp.arIndex, stays fixed until the next load).
  std::vector<int> rowOtherIndex_;
  struct RowRange {
    const int* first = nullptr;
    const int* last = nullptr;
  };
  std::vector<RowRange> rowOther_;
  // The rows whose range above is not empty (in the order found; breakIfChanged appends), and a
  // flag by row: exchangeFoldedRows gathers only these when they are fewer than Δy's rows.
  std::vector<int> rowsWithOthers_;
  std::vector<char> rowHasOthers_;
  std::vector<double> gScratch_;    // size m: g of an exchange, by candidate (positions_ order)
  std::vector<double> undoD_;  // size m: exchangeFoldedRows' old d of each Δy row's logical
  std::vector<int> checkList_;  // size m: exchangeFoldedRows' logicals to test (not fixed)
};

}  // namespace lp::detail
