// lp::detail::BasisFactor — sparse LU factorisation of a simplex basis matrix B (m × m) with
// product-form (eta) updates between refactorisations.
//
// The constraint matrix seen by the simplex is [A  −I]: variable j < n is column j of A (given in
// compressed sparse columns), variable n + i is the row logical with column −e_i. The basis is given
// as basicVar[0..m-1]: "position" k of B holds the column of variable basicVar[k].
//
// Factorisation: right-looking Markowitz elimination with threshold partial pivoting
// (|pivot| ≥ kMarkowitzThreshold · max |entry in its column|). Singletons (slack columns, triangular
// parts) cost nothing extra: they have Markowitz count 0 and are taken first. A column with no
// acceptable pivot is reported as singular together with a row left unpivoted, so the caller can
// replace that basic variable by the row's logical and refactorise (basis repair). The active
// submatrix lives in flat per-column and per-row blocks (BasisFactorize.cpp, flatEliminate);
// the same elimination on vectors of vectors is kept as the reference (setFlatElimination) and
// as the fallback when fill outgrows the blocks.
//
// Solves (all dense arrays of length m, in place, no heap allocation):
//   ftran:  v (indexed by row) ← B⁻¹ v (indexed by basis position)
//   btran:  v (indexed by basis position) ← B⁻ᵀ v (indexed by row)
// The plain variants are for dense right-hand sides (x_B, duals). ftranSparse/btranSparse also
// return the result's non-zero pattern and, given the input pattern, visit only the reachable
// steps (hypersparse solves), so a pivot's solves cost O(entries touched) on sparse problems.
//
// Update: after a basis change at position r with entering column a_q, pass the FTRAN'd column
// α = B⁻¹ a_q (and the entering variable): U gets a Forrest–Tomlin update (lp/factor/
// ForrestTomlin.h) when the eta file holds nothing but sign records, else an eta matrix is
// appended (product form). The caller refactorises when needsRefactor() says the updates have
// grown long or dense, or an FT update was unstable.
//
// Measured on the horizon LPs (issue 20, 2026-12-24; callgrind on bench_horizon, 1500 samples,
// 1 replay). The MPC bases are nearly triangular: nnz(L + U) off the diagonal is 119 at
// mass-offset H = 50 (m = 100), 568 at H = 200 (m = 400), 478 at arm-offset H = 50 (m = 300),
// while the eta file averages 339, 1174 and 699 entries per ftranSparse (29, 79, 29 per eta) and
// the FTRAN'd columns are 69 %, 60 % and 29 % dense. So the eta sweeps, not L and U, are the
// largest single cost of a pivot's solves (about 20 % of all solve instructions at m = 100).
// - Kept: the solves read the factor through local raw pointers (mark_ is a char array, and a
//   char store may alias the vectors' data pointers, which were reloaded after every mark
//   store). Per call: ftranSparse 8969 → 7729, ftran 7974 → 7338, btranSparse 7594 → 6907
//   (m = 100); Buckets::insert/remove inline: factorize 90.9 k → 85.8 k. Same operations in
//   the same order, so the same bits (every scenario CSV byte-identical).
// - Tried and removed: the eta, L and U loops unrolled by four (distinct positions, so the same
//   arithmetic): more instructions, not fewer (ftranSparse 7729 → 8211, ftran 7338 → 7636; the
//   L and U columns hold 1–2 entries). Dense-stored etas for the dense ftran: at 29 entries per
//   eta of m = 100 a 2-wide sweep over m does not beat the sparse loop.
// - Kept later (issue 20, the horizon LP's zero-pivot sample, callgrind of bench/profile_horizon,
//   800 samples): in the dense ftran only, the eta sweep four entries a round (the etas hold 29
//   entries at mass-offset H = 50: applyEtasDense 2.227 M → 1.904 M) and the U loop four a
//   round when U's columns average ≥ 4 entries (chain-long H = 20: ~15; the ftran's own part
//   21.2 M → 20.3 M); unrolled unconditionally the U loop cost mass-offset's short columns 21 %
//   more (1.81 M → 2.20 M). Solutions hashed bitwise equal on every sample.
// - Not adopted (changes rounding): a tighter density limit. Eta entries > 2·(nnz(LU) + m)
//   instead of 3·: solveInPlace instructions −4.5 % (mass-offset H = 50), −3.4 % (H = 200),
//   −4.1 % (arm-offset H = 50) with 1.4–1.5× the refactorisations; 1·: −1.7 %, +4.1 %, −1.9 %.
//   A cheaper factorize would move the optimum further that way. Skipping the hypersparse reach
//   for results that turn out dense (HiGHS switches on a historical density) also changes the
//   order of the U sweep and of the result's pattern (a different summation order downstream),
//   so it was not taken either; the reach costs 4 % (m = 100) to 6 % (m = 400) of the solves.
// - The zero-pivot sample's eta file (issue 20, fourth round; updateFileSize(), callgrind of
//   bench/profile_horizon over 6,283 samples): mass-offset H = 50 starts its zero-pivot
//   samples with 4.0 pivot etas of 57 entries on average (57 % of m = 100), H = 200 with 3.8 of
//   290 (72 % of m = 400); the dense ftran's sweep is 2,044 of 8,581 instructions (H = 50) and
//   9,010 of 34,507 (H = 200) at ~8.2 instructions an entry. Not tried: dense-stored etas with a
//   mask (a zero entry must leave a −0 in v as it is, so v − (mask & a·x)): on SSE2 about 4–5
//   instructions per position of m, so a gain only above ~60 % density (H = 200: ~−25 % of the
//   sweep, ~−7 % of the sample). SolverOptions::refactorAfterPivots empties the file instead
//   (SimplexDriver.cpp has its numbers; it changes rounding). chain-long H = 20 (m = 200) is
//   different: nnz(L + U) = 3,066 (its 10-state Φ blocks are dense), and of 55,046 instructions
//   U takes 27,850, L 9,189, the etas 11,764, computePrimal 5,540: its median needs a cheaper
//   sweep of L and U themselves (2-4 entries a vector instruction on the contiguous rows of a
//   stage's block), not only a shorter eta file.
// factorize (issue 20, same measurement): per call 85.8k -> 69.6k instructions (mass-offset
// H = 50), 323k -> 251k (H = 200), 247k -> 190k (arm-offset H = 50), 321k -> 250k (arm-wall
// H = 50); the same pivots, L, U and bits (TestBasisFactor compares both paths on 3600 random
// bases; every scenario CSV byte-identical). Per factorisation at H = 50 there are ~64 column
// singletons, ~18 row singletons and ~18 Markowitz steps: the bases are nearly but not quite
// triangular, and the elimination's choices (LIFO bucket order, entry order after swap-removal)
// must be reproduced step by step, so each pivot still costs 200-450 instructions.
// - Kept: the active submatrix in flat blocks instead of vectors of vectors (fill appended,
//   a full block moved to the end), outputs through raw pointers into scratch arrays copied out
//   at the end (78.9k at mass-offset H = 50), shorter steps for column singletons (71.0k) and
//   row singletons (69.6k). What is left at H = 50: the steps ~31k (column singletons 15k,
//   Markowitz steps 12k with the room check, row singletons 4k); flatEliminate's own loop
//   ~27k (loading the flat arrays and the bucket lists, choosing each step, the Markowitz
//   searches and the row-singleton threshold tests); finishFactor (U transposed, step maps)
//   ~9k.
// - Tried and removed: a singleton-only pass with stamped stacks in place of the bucket lists,
//   handing its state (entry orders, bucket orders by stamp) to the vectors at the first
//   Markowitz step: 88 of mass-offset H = 50's 142 factorisations reach one, and the hand-off
//   (~9k instructions) plus the vector-based rest cost more than the pass saved (85.8k -> 92.4k,
//   80.0k once its outputs were written through raw pointers). Sizing the outputs by resize()
//   in each call: value-initialising them cost 20k instructions per call.
//
// Numeric replay (issue 20, arm-wall; BasisReplay.cpp): a refactorisation of the basis factorised
// last (the wall rows change values of basic columns, the basis stays) redoes only the recorded
// elimination's arithmetic and re-checks its value-dependent tests: the same bits as the full
// factorize. Callgrind, `lpctl arm-wall` (defaults, 6,283 samples): 2,179 factorisations, of
// which 1,783 replayed (none fell back), 206 programs built, 396 full; factorize 523.6 M -> 226.1 M
// instructions (240 k per full factorize, 52 k per replay, 178 k per build); the controller
// 308.2 k -> 260.9 k per sample, the whole run 3,374.6 M -> 3,077.7 M. arm-offset 2,460.0 M ->
// 2,458.0 M, mass-offset 1,299.6 M -> 1,299.8 M (the log in flatEliminate and the basis compare).
// Every scenario CSV byte-identical.
//
// Signed-permutation factors (issue 20, third round; lp/simplex/SplitTwins.h has the numbers):
// the chain's compact bases factor with no off-diagonal entry in L or U, and its exchanges add
// only sign records. For those, the dense ftran skips U's empty column loops and, while the one
// record is the open sign batch, multiplies by signed reciprocals (posScale_) instead of
// applying the record after the sweep; btranSignedPermutation solves entry by entry. The same
// bits (TestSplitTwins: FoldedSignRecordsSolveLikeTheRecord against setFoldSignRecords(false)).
//
// Row batches in the dense ftran (issue 20, the horizon LP's zero-pivot sample; callgrind of
// bench/profile_horizon, class "zero", per sample): the row batches were 30 % of arm-wall's
// 34.3 k instructions (~1,060 entries a sample in ~4 batches, 15 instructions an entry, x never
// zero) and 54 % of ur5-circle's 31.7 k (~1,140 entries in ~3.4 batches). ur5's batches are
// blocks (one basic u column against the six consecutive logical positions of a stage's rows),
// arm-wall's mostly pairs and singles. Kept: blocks (applyRowBatchBlocks, v[pos] once a block,
// two entries a round in SSE2 lanes) for batches whose blocks average >= kMinRowBlockLength,
// else the entry loop on local pointers two entries a round; a 24-entry probe decides before a
// batch is blocked. First 800 samples: ur5 row batches 17.1 k -> 10.8 k (+0.8 k building
// blocks), arm-wall 16.0 k -> 12.4 k. Same products and sums in the same order: the same bits
// (TestBasisFactor RowBlocksReproduceTheEntryLoopBitForBit; profile_horizon's hashes).
// - Tried and removed: runs of equal pos without the consecutive-row blocks (v[pos] once a run,
//   the scalar loop inside): ur5 29.4 k -> 28.8 k per sample only, arm-wall 40.2 k -> 48.5 k
//   (runs of 1-2); blocking every batch without the probe: arm-wall's build 1.25 k a sample for
//   batches that then take the entry loop; re-blocking a grown open batch from its old end
//   instead of whole: 1.25 k -> 2.27 k (the batches blocked are new ones, not grown ones).
//
// The dual pivots' solves (issue 20, the horizon LP's p99: its worst samples are pivoting ones;
// callgrind of bench/profile_horizon, class pivot1 = the 193 one-pivot samples of mass-offset
// H = 50, per pivot). The MPC basis inverse is dense, so the "sparse" vectors are ~70 % dense.
// - Kept: ftranValues for the DSE vector τ = B⁻¹ρ_r (read by position only): the dense ftran
//   when ftranSparse would not go hypersparse, 8.72 k -> 5.90 k. reach() with the top step in
//   registers (the same postorder), 4.03 k -> 3.89 k over the pivot's two reaches. The btran's
//   eta rows four products a round (subtractDotFourARound, the same subtraction order) and the
//   sparse solves' counts out of memory (their address went to the row-batch calls): btranSparse
//   11.68 k -> 10.56 k per sample (btranUnitRow 6.31 k -> 5.75 k). update(): the eta entries
//   gathered in scratch and appended by range inserts instead of push_back, 1.81 k -> 1.33 k
//   (H = 200: 8.06 k -> 5.55 k; a resize() first cost 8.44 k there: it value-initialised the
//   doubles one by one). All bitwise (TestBasisFactor
//   FtranValuesMatchFtranSparseBitForBit, SubtractDotFourARoundMatchesThePlainLoopBitForBit; every
//   profile_horizon hash unchanged).
// - Not done: skipping the reach for dense results (see above: the U sweep's and the pattern's
//   order change; the pattern order reaches the eta file and so the btran's sums).
// - Tried and removed: the sparse ftran's eta sweep as the four-a-round subtraction followed by
//   a pass listing the eta's new positions (the same bits and pattern order; the marks skipped
//   once all m are listed): ftranColumn 7.28 k -> 7.87 k (H = 50), 32.3 k -> 34.4 k (H = 200,
//   3,000 samples); the second pass over the entries costs more than the one loop's mark test
//   (3 of its ~13 instructions an entry). Not tried: a fused two-right-hand-side sweep of
//   ftranColumn (hypersparse, marks) and τ (dense): estimated ~1 k a pivot (shared index/value
//   loads of L and the etas only), not attempted in the time.
//
// SSE2 pairs in the dense ftran (issue 20, fifth round: the zero-pivot sample's L, U and eta
// sweeps; callgrind of bench/profile_horizon class "zero", toggle lp::Simplex::solveInPlace*,
// first 1,500 samples, instructions a sample): lp/factor/FactorLoops.h subtractScaledPairs
// gathers two entries' v into one register (movsd + movhpd), multiplies the two values in one
// mulpd and subtracts in one subpd; each lane is the scalar entry's arithmetic, so the same bits
// (TestFactorLoops with ±0, ±inf, NaN and subnormals; TestBasisFactor's
// DenseFtranPairKernelMatchesTheSparseSweepBitForBit; every profile_horizon and profile_sample
// hash and scenario CSV unchanged). Kept: the pivot etas, 4 pairs a round: mass-offset H = 200
// etas 11,650 -> 8,194 (sample 35,477 -> 32,018), H = 50 2,954 -> 2,228 (10,061 -> 9,333),
// chain-long H = 20 16,677 -> 11,971; bench_horizon (load 11-13, in-house only, 5 replays,
// alternated with main's binary): mass-offset H = 200 median 2.91-2.96 -> 2.87-2.90 µs.
// - Measured and removed: the same kernel on U's long columns (2 pairs a round) and on L's
//   columns when they average >= 3 entries: chain-long U 29,271 -> 22,197, L 9,400 -> 8,858
//   instructions (sample 60,591 -> 48,269), but its bench_horizon median rose 2.58-2.63 ->
//   2.68-2.71 µs in three alternated runs (etas alone: 2.56-2.60): the gathered pair is about
//   as many µops as two scalar entries (movhpd load and store are two each), only fewer
//   instructions, and the short columns pay the set-up.
// - chain-long's "dense blocks" are not contiguous in any order the sweep could use, so a
//   vector load of v needs that gather. Of U's ~2,460 entries (median factor) the rows of a
//   column form runs of consecutive rows for 8 % in storage order and 46 % sorted (greedy pairs
//   of adjacent rows: 1,963 for 2,462 entries); in pivot-step order 27 %; consecutive steps with
//   the same row set (supernodes) hold 6 %. Its 3x cheaper L/U sweep needs another ordering of
//   the factor (stage blocks kept together), not a vectorised loop over this one.
// - Tried and removed (instructions): pairs for L unconditionally (L 9,400 -> 9,612), pairs
//   only for columns of >= 4 entries (a per-column test: U 24,238 -> 24,943, L -> 10,615), one
//   pair a round for the etas (mass-offset H = 200 etas 8,816 -> 9,473); U's sweep over the
//   non-empty columns only with one pass over all steps for w afterwards (exact: a step's row
//   is final once the sweep reaches it; mass-offset H = 50 ftran 2,619 -> 3,034, H = 200
//   11,665 -> 12,147).
// - Not tried: dense-stored pivot etas with a mask (v − (mask & a·x); at H = 200, 72 % dense,
//   ~3.75 instructions a position against ~6 an entry now: ~−1.5 k a sample, ~−4.5 %), at the
//   cost of an O(m) store per pivot. (Sixth round: the pair kernel now takes ~5 instructions an
//   entry, 40 per round of 8, so the mask's ~3.5 a position breaks even only at ~70 % density:
//   H = 200's 72 % would gain nothing measurable.)
//
// The dense ftran's U sweep (issue 20, sixth round; callgrind of bench/profile_horizon class
// "zero", toggle lp::Simplex::solveInPlace*, instructions a sample). At mass-offset H = 50 the
// column loop costs ~15 instructions a step (pivotRow_, v, the zero test, invDiag_, ucStart_ twice,
// pivotPos_, the w store, the loop) plus 10 an entry (91 of 100 columns non-empty, 1.37 entries
// each; x is never zero there): ftran's own part 2,980 of the sample's 7,525. That is close to
// what a loop over any per-step data needs, so the rest of the sample's -38 % cannot come from
// reorganising this loop. Tried and removed (the same bits, profile_horizon's hash unchanged):
// - A flat per-factor program in the sweep's order, the step's four ints {pivot row, pivot
//   position, first row, further count} and its doubles {1/δ, first value, further values} in
//   two streams walked forward (an empty column as a dummy entry v[pivot row] −= 0·x on the row
//   just read): ftran 2,980 -> 3,154 (all 5,953 samples); the same with one 32-byte record a step
//   and the further entries in separate streams: 2,716 -> 2,869 (first 2,000 samples). The
//   records' loads and the pointer advances cost what ucStart_'s two loads did, and the empty
//   columns' dummy entries (9-50 % of the steps in mass-offset's factors) ~9 instructions each.
// - The w store moved before the column's loop (no shared tail after it): 2,716 -> 2,745.
#pragma once

#include <cstdint>
#include <vector>

#include "lp/factor/ForrestTomlin.h"
#include "lp/factor/SparseVector.h"

namespace lp::detail {

// Read-only view of the structural columns (A, compressed sparse columns) of [A  −I].
struct ColumnView {
  int numRows = 0;
  int numCols = 0;
  const int* colStart = nullptr;
  const int* rowIndex = nullptr;
  const double* value = nullptr;
  // Pattern stamp: equal non-zero stamps promise the same colStart/rowIndex (values may differ;
  // an explicit zero is a value). 0: unknown (every use checks the pattern). ScaledLp::load draws
  // a fresh one (nextPatternStamp, BasisReplay.cpp); the replay then skips its per-entry row check.
  std::uint64_t patternStamp = 0;
};
// A process-wide fresh non-zero pattern stamp (thread-safe).
std::uint64_t nextPatternStamp();

class BasisFactor {
 public:
  // Pivot acceptance threshold relative to the largest entry of the pivot's column.
  static constexpr double kMarkowitzThreshold = 0.1;
  // Entries below this (absolute, on the scaled matrix) are treated as zero when choosing pivots.
  static constexpr double kSingularTolerance = 1e-11;
  // Refactorise after this many eta updates.
  static constexpr int kMaxUpdates = 100;
  // Columns examined in the Markowitz search before taking the best found.
  static constexpr int kSearchColumns = 4;

  // Allocates work space for m rows. Must be called before factorize(). The active-submatrix
  // vectors of every position and row get capacity for columns of up to maxColumnLength entries
  // and rows of up to maxRowLength entries (each capped at kReserveCap, plus kReserveSlack for
  // fill-in), so that refactorising a basis of a different column mix does not allocate.
  void setup(int numRows, int maxColumnLength = 0, int maxRowLength = 0);
  static constexpr int kReserveCap = 64;
  // Room for fill-in beyond a column's or row's length (8 let mass-offset H = 50 reallocate
  // inside a control sample).
  static constexpr int kReserveSlack = 32;
  // Up to this many rows (every control LP so far: at most 400) the reserve is the worst case
  // instead (setup()), so no factorisation allocates: 40 m^2 bytes, 6.4 MB at 400 rows.
  static constexpr int kWorstCaseRows = 512;

  // Factorises the basis. Returns the rank found. When rank < m, singularPositions() and
  // unpivotedRows() (equal lengths, m − rank) name the dependent positions and free rows.
  int factorize(const ColumnView& A, const int* basicVar);
  // For tests: false makes factorize() eliminate on the vectors of colRows_/rowPositions_ (the
  // reference that the flat elimination reproduces bit for bit). Default true.
  void setFlatElimination(bool on) { flatElimination_ = on; }
  // For tests: false gives every negateColumns() call a sign record of its own (the reference
  // that merging into the open sign batch reproduces bit for bit). Default true.
  void setMergeSignRecords(bool on) { mergeSignRecords_ = on; }
  // For tests: false keeps every sign record unfolded (the dense ftran and
  // btranSignedPermutation then apply it as the record: the reference the fold reproduces bit
  // for bit; signFolded_ below). Default true.
  void setFoldSignRecords(bool on) { foldSignRecords_ = on; }
  // For tests: true makes the hypersparse solves' reach run the stack-only loop it replaced
  // (reachReference: the reference its postorder, hence every sparse solve's bits and pattern
  // order, reproduce). Default false.
  void setReachReference(bool on) { reachReference_ = on; }
  // For tests: false makes every hypersparse btran run its reach (the reference that the cached
  // postorder of btranReach reproduces). Default true.
  void setReachCache(bool on) { reachCache_ = on; }
  // For tests: the hypersparse btrans whose reach came from the cache (since setup()).
  long long reachCacheHits() const { return reachCacheHits_; }
  // For tests: false makes the dense ftran apply row batches entry by entry (applyRowBatchFtran,
  // the reference that the block loop reproduces bit for bit). Default true.
  void setRowBlocks(bool on) { rowBlocks_ = on; }
  const std::vector<int>& singularPositions() const { return singularPos_; }
  const std::vector<int>& unpivotedRows() const { return unpivotedRows_; }
  // The pivot sequence of the last factorisation: step k pivoted on row pivotRows()[k] and basis
  // position pivotPositions()[k].
  const std::vector<int>& pivotRows() const { return pivotRow_; }
  const std::vector<int>& pivotPositions() const { return pivotPos_; }
  // Markowitz steps (pivots that are neither column nor row singletons) of the last factorize().
  int markowitzSteps() const { return markowitzSteps_; }
  // Factorisations since setup() whose fill outgrew the flat arrays (run again on the vectors).
  int flatFallbacks() const { return flatFallbacks_; }
  // Numeric replay (BasisReplay.cpp): when factorize() is called again on the basis it factorised
  // last (the same basicVar) and a replay program for that factor exists, it redoes only the
  // arithmetic of the recorded elimination on the new values of A (the same operations in the
  // same order, so the same bits as the full factorize), checking every value-dependent choice
  // the full elimination made (explicit zeros, singleton and threshold tests, the Markowitz
  // candidates' threshold sets, zero U entries that skip an update); the first difference falls
  // back to the full factorize. The program is built from the factor held when factorize() is
  // called on its basis again (a full factorize of full rank on the flat path, m <=
  // kWorstCaseRows, whose log of the tests is complete), then replayed. For tests:
  // false switches the replay off (every factorize is full). Default true.
  void setReplay(bool on) {
    replayEnabled_ = on;
    replayValid_ = logForFactor_ = false;
  }
  int replays() const { return replays_; }                // factorize() calls done by replay
  int replayFallbacks() const { return replayFallbacks_; }  // replays that failed a check
  int replayBuilds() const { return replayBuilds_; }        // programs built

  void ftran(double* v);
  void btran(double* v);
  // Same results; also list the non-zero entries of the result (ftran: basis positions, btran:
  // rows) in index[0..count) and return count. The O(m) dense copy of the plain variants is
  // avoided: only non-zeros are moved, so sparse results cost O(m) index work + O(their entries).
  // When inCount ≥ 0, index[0..inCount) holds on entry the non-zero pattern of v (ftran: rows,
  // btran: positions); with fewer than kHyperDensity·m entries the triangular solves then visit
  // only the steps reachable from that pattern (depth-first search, Gilbert–Peierls), so a sparse
  // right-hand side costs O(reach) instead of O(m).
  int ftranSparse(double* v, int* index, int inCount = -1);
  int btranSparse(double* v, int* index, int inCount = -1);
  static constexpr double kHyperDensity = 0.1;
  // The same on a SparseVector: its pattern is the input pattern (count = kUnknownPattern: not
  // known, the dense solve), and afterwards it holds the result with the result's pattern.
  void ftranSparse(SparseVector& v) { v.count = ftranSparse(v.value.data(), v.index.data(), v.count); }
  // The values of ftranSparse(v) without its pattern (afterwards v.count = kUnknownPattern,
  // v.index unspecified): for a consumer that reads the result by position only (the dual
  // simplex's DSE vector τ = B⁻¹ρ_r). When ftranSparse would not take the hypersparse path (the
  // pattern unknown or at least kHyperDensity·m entries) and the factor has full rank, this is
  // the dense ftran: the same L loop, U in the same descending step order with the same
  // products, the same etas, sign records and row batches (applyRowBatchDense reproduces
  // applyRowBatchFtran), without the pattern's marks and lists, the copy back by list, and with
  // the eta sweep four entries a round. The values are bitwise ftranSparse's except that a zero
  // may carry the other sign (ftranSparse leaves a row's leftover ±0 at an unlisted position, the
  // dense U sweep the position's own ±0); a signed zero changes no sum or product a non-zero
  // enters (TestBasisFactor: FtranValuesMatchFtranSparseBitForBit). Otherwise ftranSparse(v).
  // Issue 20, callgrind of bench/profile_horizon (class pivot1, mass-offset H = 50): the τ solve
  // 8.7 k -> 5.9 k instructions a pivot.
  void ftranValues(SparseVector& v);
  void btranSparse(SparseVector& v) { v.count = btranSparse(v.value.data(), v.index.data(), v.count); }

  // Basis change at position pivotPos to variable enteringVar of [A  −I] (its column a_q read from
  // A); alpha = B⁻¹ a_q with the old B, with its pattern. A Forrest–Tomlin update of U when
  // possible (header), otherwise a product-form eta as update(alpha, pivotPos).
  void update(const ColumnView& A, int enteringVar, const SparseVector& alpha, int pivotPos);
  // Forrest–Tomlin updates since the last factorisation (counted in numUpdates() too).
  int forrestTomlinUpdates() const { return ft_.numUpdates; }
  // Appends an eta for a basis change at position pivotPos; alpha = B⁻¹ a_q (old B), length m.
  void update(const double* alpha, int pivotPos);
  // Same, with the non-zero positions of alpha given (count entries of index).
  void update(const double* alpha, const int* index, int count, int pivotPos);
  // Same, alpha with a known pattern (count ≥ 0).
  void update(const SparseVector& alpha, int pivotPos) {
    update(alpha.value.data(), alpha.index.data(), alpha.count, pivotPos);
  }
  // Basis columns at positions[0..count) were replaced by their negatives (B ← B·D with D
  // diagonal, −1 at those positions, e.g. a split variable exchanged for its twin): appended as
  // one sign record, so B⁻¹ ← D·B⁻¹ costs O(count) per later solve and adds no fill. Sign
  // records do not count towards kMaxUpdates (they cannot lose accuracy). When the last record
  // is a sign record, the positions are toggled in it instead (O(count), through signSlot_): a
  // position negated twice drops out, so consecutive exchanges cost at most m negations per
  // solve. Merging is exact (the same bits: negations commute with each other and are exact);
  // the 3·(nnz(LU) + m) density limit and numUpdates() still count every call and position.
  void negateColumns(const int* positions, int count);
  // negateColumns split for a caller that negates the positions inside a loop of its own
  // (SplitTwins::exchange: Δy, the basis update and the negation in one pass over the exchanged
  // positions, issue 20's fifth round). Valid while foldedNegationApplies(): the factor is a
  // signed permutation whose one record is the folded open sign batch, so negateColumns would
  // take its folded merge, or whose eta file is still empty (U diagonal, the position arrays
  // built at the factorisation, folding on), so negateColumns would open that record and fold
  // it. The caller reads B⁻ᵀe_pos's row and σ/δ from foldedSigns() before it
  // negates (btranSignedPermutation's folded branch: y[posRow[pos]] = g · signedInv[pos]), then
  // per position does negateColumns' two operations: signedInv[pos] = −signedInv[pos] and
  // negated[pos] ^= 1 (held changes by −1 where negated[pos] was set, +1 otherwise); both are
  // undone exactly by doing them again (a refused exchange). commitFoldedNegation(count, held)
  // then does the rest of negateColumns (the counts the refactorisation schedule reads, the
  // stale record, and with an empty eta file the record itself), so the factor ends in the
  // state negateColumns(positions, count) leaves (its record's entries listed in position
  // order when read, where negateColumns lists them in the given order: a record's order does
  // not matter, each entry negates its own position exactly).
  // Issue 20, seventh round (helper onestep5): the first exchange after a factorisation (the
  // chain's sample 1, 250 twins) took btranSignedPermutation, priceAndTestColumnwise and
  // negateColumns' new record with its O(m) array build; see SplitTwins.h for the numbers.
  bool foldedNegationApplies() const {
    if (ft_.active) return false;
    if (etaPivotPos_.empty()) return positionArrays_;  // (built only with folding on, U diagonal)
    return signFolded_ && mergeSignRecords_ && openSignBatch_ >= 0;
  }
  struct FoldedSigns {
    const int* posRow;  // size m: the row pivoted at each basis position
    double* signedInv;  // size m: σ_pos/δ
    char* negated;      // size m: σ_pos = −1
    int held;           // positions with σ = −1 (signHeld_)
  };
  FoldedSigns foldedSigns() {
    return {posRow_.data(), posScale_.data(), posNegated_.data(), signHeld_};
  }
  void commitFoldedNegation(int count, int held);
  // Whether B⁻¹ is a signed, scaled permutation: full rank, L and U without off-diagonal
  // entries, no Forrest–Tomlin update, and the eta file empty or one open sign record (the
  // chain's compact tracking LP: every basic column is a unit column e⁺_i, e⁻_i or a singleton
  // u, and exchanges add sign records only). Then B⁻ᵀe_pos = σ_pos e_r(pos) / δ_pos, with r(pos)
  // the row pivoted at pos, δ its pivot and σ = −1 where the sign record holds pos. O(1).
  bool isSignedPermutation() const {
    return rank_ == m_ && lRow_.empty() && ucRow_.empty() && !ft_.active &&
           (etaPivotPos_.empty() ||
            (etaPivotPos_.size() == 1 && openSignBatch_ == 0 && etaPivotPos_[0] == kSignBatch));
  }
  // btranSparse of a vector g given by its entries g[t] at basis positions positions[t]
  // (t < count, distinct), for a factor with isSignedPermutation(): y[r(pos)] = (σ g)·(1/δ) for
  // every non-zero σ g, its row listed in index (in the order of `positions`; the result's
  // pattern order is the only difference from btranSparse, whose dense sweep lists the rows in
  // pivot-step order). The same operations on each entry as btranSparse's (the sign record's
  // negation, then the multiplication by the stored reciprocal), so the same bits. y must be
  // zero at the rows written. O(count), where btranSparse sweeps all m steps and the record.
  // Returns the rows listed.
  int btranSignedPermutation(const int* positions, const double* g, int count, double* y,
                             int* index) const;
  // The basic column at position pos gained delta (scaled) in a row whose logical is basic at
  // position logicalPos (its column is −e_row, so B⁻¹ e_row = −e_logicalPos): by Sherman–Morrison
  // B'⁻¹ = (I + delta e_logicalPos e_posᵀ) B⁻¹ exactly, recorded in a row batch (ftran:
  // v[logicalPos] += delta·v[pos]; btran: v[pos] += delta·v[logicalPos]). Calls with no update()
  // or sign record in between share one batch and merge entries of the same (pos, logicalPos)
  // (the entries of a batch commute: no pos is a logicalPos). Row batches divide by nothing and
  // do not count towards kMaxUpdates; their entries count towards the density limit.
  // The lookup first tries the entry after the one the previous call found or appended (the
  // horizon LP sends its changes in the same order every sample, so the open batch repeats that
  // order): O(1) and inline, with the hash of addLogicalRowChangeLookup otherwise. Which entry
  // takes delta does not depend on how it is found ((pos, logicalPos) is unique in the batch), so
  // the records hold the same values either way. Measured (callgrind, arm-offset 1 s, ~200 calls
  // a sample): see BasisFactor.cpp's addLogicalRowChangeLookup.
  void addLogicalRowChange(int pos, int logicalPos, double delta) {
    const int t = rowBatchCursor_;
    if (delta != 0.0 && openRowBatch_ >= 0 && t < static_cast<int>(etaIndex_.size()) &&
        etaIndex_[t] == logicalPos && rowBatchPos_[t + rowBatchPosOffset_] == pos) {
      etaValue_[t] += delta;
      rowBatchCursor_ = t + 1;
      return;
    }
    addLogicalRowChangeLookup(pos, logicalPos, delta);
  }
  // Eta records (pivot updates, sign and row records) and FT updates since the last factorisation.
  // A sign record merged into the one before it counts as a record of its own here.
  int numUpdates() const {
    return static_cast<int>(etaPivotPos_.size()) + mergedSignBatches_ + ft_.numUpdates;
  }
  bool needsRefactor() const;
  // Entries of the update file (eta, sign and row records, FT's row etas and column slots), as
  // needsRefactor()'s density limit counts them, and that limit's unit nnz(L + U) + m. O(1).
  // While a folded sign record is stale (signStale_), its signHeld_ entries stand for the eta
  // file's, as they would be relisted.
  long long updateEntries() const {
    return static_cast<long long>(listedEntries() + ft_.entries()) + signEntryOffset_;
  }
  int densityUnit() const { return luNonzeros_ + m_; }
  // Records in the update file (pivot etas, sign and row records; FT's updates not included).
  int numRecords() const { return static_cast<int>(etaPivotPos_.size()); }
  // Whether ftran(v) is: L, U, then every record in file order (no Forrest–Tomlin U, no folded
  // sign record). While it holds and nothing but appended records changes the factor, ftran of
  // the same v equals ftranRecordsFrom(k, w) on w = the earlier ftran's result with k records,
  // bit for bit (the same operations in the same order). O(1).
  bool ftranSweepsRecords() const { return !ft_.active && !(ucRow_.empty() && signFolded_); }
  // ftran's record sweep from record `first` on (v already through L, U and records < first).
  void ftranRecordsFrom(int first, double* v) { applyEtasDense(v, first); }
  // Nonzeros of L and U (without the diagonal), for statistics.
  int factorNonzeros() const { return static_cast<int>(lRow_.size() + ucRow_.size()); }
  // The update file since the last factorisation, for statistics (benches, diagnostics):
  // product-form pivot etas and their entries, every record (pivot etas, sign and row records)
  // and every record's entries. O(records).
  struct UpdateFileSize {
    int pivotEtas = 0, pivotEtaEntries = 0, records = 0, entries = 0;
  };
  UpdateFileSize updateFileSize() const;

 private:
  int m_ = 0;
  int rank_ = 0;
  // Pivot sequence: step k pivots on row pivotRow_[k] and basis position pivotPos_[k].
  std::vector<int> pivotRow_, pivotPos_;
  std::vector<double> diag_, invDiag_;  // pivots and their reciprocals (solves multiply)
  // L as column etas in pivot order: for step k, rows lRow_[lStart_[k]..lStart_[k+1]) get
  // v[row] -= lVal · v[pivotRow_[k]].
  std::vector<int> lStart_, lRow_;
  std::vector<double> lVal_;
  std::vector<int> lSteps_;  // steps whose L eta is non-empty (slack-heavy bases have few)
  // U column-wise by step k (for ftran): entries (row of an earlier step, value).
  std::vector<int> ucStart_, ucRow_;
  std::vector<double> ucVal_;
  // U row-wise by step k (for btran): entries (basis position of a later step, value).
  std::vector<int> urStart_, urPos_;
  std::vector<double> urVal_;
  // Product-form etas.
  std::vector<int> etaStart_, etaIndex_, etaPivotPos_;
  std::vector<double> etaValue_, etaPivotValue_;
  static constexpr int kSignBatch = -1;  // etaPivotPos_ of a sign record (etaIndex_ = positions)
  // etaPivotPos_ of a row batch: etaIndex_ = logicalPos, etaValue_ = delta, and the pos of entry
  // t is rowBatchPos_[t − etaStart_[e] + (int)etaPivotValue_[e]].
  static constexpr int kRowBatch = -2;
  std::vector<int> rowBatchPos_;
  int rowBatches_ = 0;
  int openRowBatch_ = -1;  // index of the last record if it is a row batch still open, else −1
  // While a batch is open: the entry index the next call is tried at (one past the entry the last
  // call merged into or appended; any value is safe, it is checked), and the offset from an entry
  // index t of the open batch to its pos in rowBatchPos_ (rowBatchPos_[t + offset]).
  int rowBatchCursor_ = 0;
  int rowBatchPosOffset_ = 0;
  void addLogicalRowChangeLookup(int pos, int logicalPos, double delta);  // the general path
  // The open batch's entries by (pos, logicalPos): hash table of entry indices (−1: empty; size a
  // power of two, at least twice the reserved entries) and its used slots. A scan from a hint
  // took 18 % of arm-wall's replay (bench_horizon, perf): the calls do not come in batch order.
  std::vector<int> rowBatchTable_;
  std::vector<std::size_t> rowBatchUsed_;
  // The slot of (pos, logicalPos) in the open batch's table: its entry, or the empty slot where
  // it goes.
  int* rowBatchSlotOf(int pos, int logicalPos);
  void closeRowBatch();  // no open batch any more; its table slots emptied
  // ftran / btran of row batch e (see addLogicalRowChange); a sparse ftran extends the pattern.
  void applyRowBatchFtran(int e, double* v, int* index, int* count);
  // The dense ftran's row batches by blocks (issue 20, the horizon LP's zero-pivot sample: the
  // row batches were 30 % of arm-wall's and 54 % of ur5-circle's instructions). A block is a run
  // of a batch's entries with the same pos and consecutive logical positions q, q + 1, … (ur5's
  // input-map changes: one basic u column against the six rows of a stage; arm-wall's: pairs);
  // rowBlockLen_[t] (parallel to etaIndex_, at row batch entries) is the number of entries of t's
  // block from t on. Per block v[pos] is loaded and tested once (it is the same for every entry:
  // no pos is a logicalPos in a batch) and the entries are added two at a time (SSE2: each lane
  // the scalar loop's product and sum), so each v[q] gets the same product added in the same
  // order as applyRowBatchFtran: the same bits. Built incrementally at the dense ftran
  // (updateRowBlocks): records [0, blocksBuiltRecords_) are done; when the last record is the
  // open row batch, its entries before blocksBuiltEnd_ are (appends only extend a batch; merges
  // change values, not blocks). Cleared with the eta file (clearRowBlocks).
  // Batches whose blocks average fewer than kMinRowBlockLength entries take the entry loop (on
  // local pointers) instead; rowBatchBlocks_[e] is batch e's block count.
  void applyRowBatchDense(int e, double* v) const;
  void applyRowBatchBlocks(int e, double* v) const;
  static constexpr int kMinRowBlockLength = 3;
  static constexpr int kRowBlockProbe = 24;  // entries of a batch's prefix updateRowBlocks tests
  std::vector<int> rowBatchBlocks_;
  bool rowBlocksCurrent() const;
  void updateRowBlocks();
  void clearRowBlocks();
  std::vector<int> rowBlockLen_;
  int blocksBuiltRecords_ = 0, blocksBuiltEnd_ = 0;
  bool rowBlocks_ = true;
  void applyRowBatchBtran(int e, double* v, int* index, int* count);
  // v ← D v for sign record e. The same in ftran and btran (D is its own inverse and transpose),
  // and a sparse result keeps its pattern.
  void applySignRecord(int e, double* v) const;
  // v ← through L (column etas), no pattern; v ← through the eta file, no pattern.
  void applyLDense(double* v) const;
  void applyEtasDense(double* v, int firstRecord = 0);
  int signBatches_ = 0;  // sign records since the factorisation, merged ones included
  // Sign records merged into the record before them (negateColumns): the last record is then
  // one sign batch holding the positions negated an odd number of times since it opened, so
  // the solves apply at most m negations for any number of exchanges in a row (the chain:
  // 1249 entries in 13 batches before its 492-twin sample). The refactorisation schedule still
  // counts every record and every negated position as before (mergedSignBatches_ in
  // numUpdates(), signEntryOffset_ in needsRefactor()), so it refactorises at the same solves.
  // While the factor's U is diagonal (no FT update) and its one record is the open sign batch
  // (signFolded_): posScale_[pos] = σ_pos/δ_k for the step k pivoted at pos, σ = −1 where the
  // record holds pos, kept in step with the record by negateColumns (O(count)). The dense
  // ftran and btranSignedPermutation multiply by it instead of applying the record afterwards
  // (x·(−1/δ) = −(x·1/δ) exactly; a zero x is negated from the record's slots as the record
  // would negate it), so the same bits without a sweep of up to m record entries per solve.
  // Off when the batch closes.
  bool signFolded_ = false;
  // By basis position, for a factor of full rank with U diagonal (positionArrays_, built in
  // O(m) by buildPositionArrays at the end of every such factorisation when folding is on
  // (preparePositionArrays), dropped by resetUpdates and when a folded record closes):
  // posRow_[pos] = pivotRow_[posStep_[pos]], posScale_[pos] = σ_pos/δ (1/δ without a folded
  // record, posNegated_ then all zero). By position so that a pass over the positions and
  // negateColumns need no posStep_ look-up; the dense ftran's U sweep runs by position on them
  // with or without a record. Built at the factorisation (issue 20, seventh round) rather than
  // at the first exchange after it, which paid the O(m) pass inside a control sample.
  std::vector<int> posRow_;
  std::vector<double> posScale_;
  bool positionArrays_ = false;
  void buildPositionArrays();  // from posStep_, pivotRow_, invDiag_ (σ = +1: no record yet)
  void preparePositionArrays();  // buildPositionArrays for a factor it serves (end of factorize)
  // While folded, σ_pos = −1 is posNegated_[pos] (signHeld_ of them), and merges update only it
  // and posScale_ (O(count), no slot bookkeeping): the record's entries and slots are stale
  // (signStale_) until materializeSignRecord relists them (O(m)) for a reader of the eta file
  // (the sparse solves, an update, a row change, FT's start, the batch's close). needsRefactor
  // counts signHeld_ for the stale entries, so the schedule is unchanged.
  std::vector<char> posNegated_;
  int signHeld_ = 0;
  bool signStale_ = false;
  void materializeSignRecord();
  // The end of a merge into the folded sign record (negateColumns, commitFoldedNegation): the
  // entry counts and the stale mark.
  void finishFoldedMerge(int count, int held);
  // The eta file's entries as materializeSignRecord would list them (etaIndex_'s size when the
  // record is not stale).
  std::size_t listedEntries() const {
    return signStale_ ? static_cast<std::size_t>(signHeld_) : etaIndex_.size();
  }
  bool foldSignRecords_ = true;
  int mergedSignBatches_ = 0;
  long long signEntryOffset_ = 0;  // negated positions counted minus entries held
  int openSignBatch_ = -1;         // index of the last record if it is a sign batch, else −1
  bool mergeSignRecords_ = true;
  std::vector<int> signSlot_;      // size m: entry of a position in the open sign batch, or −1
  void closeSignBatch();           // no open sign batch any more (its slots cleared)
  int luNonzeros_ = 0;

  std::vector<int> rowStep_, posStep_;  // step that pivots on a row / on a basis position
  std::vector<char> stepMark_;          // DFS visited marks (all zero between calls)
  std::vector<int> dfsStack_, dfsEdge_, topo_;
  // Reverse postorder of the steps reachable from `starts` in the graph step k → step of entry t
  // (ucRow_ for ftran, urPos_ for btran); returns the count written to topo_ (postorder).
  int reach(const int* starts, int numStarts, const int* startStep, bool forFtran);
  int reachReference(const int* starts, int numStarts, const int* startStep, bool forFtran);
  bool reachReference_ = false;
  // The btran's last reach (issue 20, the horizon LP's pivoting samples: a failing twin exchange's
  // Δy = B⁻ᵀ(g e_k) and the dual simplex's ρ_k = B⁻ᵀe_k start the Uᵀ sweep from the same
  // positions on the same U): its start list and postorder, valid while reachEpoch_ equals
  // reachCacheEpoch_. reach() reads only U's pattern (urStart_, urPos_, posStep_), which only
  // setup() and finishFactor() rebuild (they, and replayNumerics, bump reachEpoch_); the eta file
  // does not enter it. A hit replays the same postorder, so the same sweep and bits.
  // setReachCache(false) is the reference (reach every time). Measured (callgrind, bench/
  // profile_horizon pivot1, mass-offset H = 50, 193 samples): btran's reach 386 k -> 270 k with
  // the cache's copies, the sample 64.27 k -> 63.8 k; hits over the 6,283 samples: 134 at
  // mass-offset H = 50, 361 at H = 200, 299 arm-offset, 116 arm-wall, 276 ur5-circle (fewer
  // since SplitTwins::solveOneCandidate skips the second solve: 75, 155, 154, 0, 195).
  // Returns the count; *topo points at the postorder (topo_ or the cache's copy).
  int btranReach(const int* starts, int numStarts, const int** topo);
  std::uint64_t reachEpoch_ = 1, reachCacheEpoch_ = 0;
  std::vector<int> reachCacheStarts_, reachCacheTopo_;
  int reachCacheStartCount_ = 0, reachCacheTopoCount_ = 0;
  bool reachCache_ = true;
  long long reachCacheHits_ = 0;
  std::vector<double> work_;     // all zero between calls
  std::vector<double> denseWork_;  // scratch of the dense ftran (overwritten entirely)
  std::vector<int> scratchIndex_;
  std::vector<char> mark_;        // all zero between calls
  std::vector<int> singularPos_, unpivotedRows_;

  // Active submatrix during factorize (kept to reuse capacity).
  std::vector<std::vector<int>> colRows_;
  std::vector<std::vector<double>> colVals_;
  std::vector<std::vector<int>> rowPositions_;
  std::vector<int> rowMark_;
  std::vector<char> rowDone_, colDone_;
  // Doubly linked lists of items by count (LIFO within a count). insert and remove are defined
  // here so that they inline into the elimination (as out-of-line calls they were 15 % of a
  // factorisation's instructions, issue 20).
  struct Buckets {
    std::vector<int> head, next, prev, count;
    void init(int items);
    void insert(int i, int c) {
      int* hd = head.data();
      int* nx = next.data();
      int* pv = prev.data();
      count[i] = c;
      pv[i] = -1;
      const int h = hd[c];
      nx[i] = h;
      if (h >= 0) pv[h] = i;
      hd[c] = i;
    }
    void remove(int i) {
      const int c = count[i];
      if (c < 0) return;
      int* nx = next.data();
      int* pv = prev.data();
      if (pv[i] >= 0) nx[pv[i]] = nx[i];
      else head[c] = nx[i];
      if (nx[i] >= 0) pv[nx[i]] = pv[i];
      count[i] = -1;
    }
  };
  Buckets colBuckets_, rowBuckets_;
  // Temporary U rows by step, before transposition.
  std::vector<int> tmpUStart_, tmpUPos_;
  std::vector<double> tmpUVal_;

  void eliminate(int p, int q, int step);
  void dropColumn(int q);
  // factorize in parts: the active submatrix loaded into colRows_/rowPositions_ and the buckets
  // (the reference path), the Markowitz elimination from step `step` on, and the L/U arrays
  // completed from the pivot sequence.
  void loadActiveSubmatrix(const ColumnView& A, const int* basicVar);
  int eliminateFrom(int step);
  void finishFactor(int rank);

  // ---- Flat elimination (BasisFactorize.cpp) ----
  // eliminateFrom() on flat arrays: every column's and row's active entries in one block of
  // tCol*/tRow* (in the order the vectors of colRows_/rowPositions_ would hold them: appended
  // fill at the end, a removal moves the last entry into the gap), a block that fills up moved
  // to the end of the array. The same bucket operations in the same order, so the same pivots,
  // L, U and diagonal. Returns false, having changed nothing but the outputs factorize() clears,
  // when the arrays have no room left for a step (factorize() then runs the reference path).
  bool flatEliminate(const ColumnView& A, const int* basicVar, int* steps);
  void flatEliminateStep(int p, int q);
  void flatColumnSingletonStep(int p, int q);  // the same for a column singleton, shorter
  void flatRowSingletonStep(int p, int q);     // and for a row singleton
  void flatDropColumn(int q);
  bool flatRoomFor(int p, int q) const;  // the worst-case fill of step (p, q) fits
  int* flatColumnSlot(int j);            // room for one more entry of column j (may move it)
  int* flatRowSlot(int i);
  // Sizes the flat arrays for bases of up to `entries` non-zeros (factorize grows them if a
  // basis has more, which allocates).
  void setupFlatElimination(std::size_t entries);
  bool flatElimination_ = true;
  int markowitzSteps_ = 0;
  int flatFallbacks_ = 0;
  std::vector<int> tColStart_, tColLen_, tColCap_, tColRow_;  // active columns
  std::vector<double> tColVal_;
  std::vector<int> tRowStart_, tRowLen_, tRowCap_, tRowPos_;  // active rows (positions)
  int tColEnd_ = 0, tRowEnd_ = 0;  // first unused entry of tColRow_/tColVal_ and of tRowPos_
  // The outputs (pivotRow_, pivotPos_, diag_, lStart_, lRow_, lVal_, tmpU*) while they are
  // written, and how much of them is.
  std::vector<int> tPivotRow_, tPivotPos_, tLStart_, tLRow_, tUStart_, tUPos_;
  std::vector<double> tDiag_, tLVal_, tUVal_;
  int tSteps_ = 0, tLEntries_ = 0, tUEntries_ = 0;

  // ---- Numeric replay (BasisReplay.cpp) ----
  // Resets the update records (eta file, sign and row batches, FT) for a fresh factor.
  void resetUpdates();
  // Sizes the log and the program for bases of up to `entries` non-zeros (setup()).
  void setupReplay(std::size_t entries);
  // Builds the replay program of the factor just computed (flat path, rank m) for basis basicVar
  // from the factor, the log of flatEliminate's tests and A's current pattern. False (and no
  // program) if the log overflowed or the simulated structure disagrees with the factor.
  bool buildReplay(const ColumnView& A, const int* basicVar);
  // Recomputes diag_, invDiag_, lVal_, urVal_, ucVal_ from A's values by the program; false at
  // the first check that differs from the recorded run (the factor is then partly overwritten).
  bool replayNumerics(const ColumnView& A);
  bool replayEnabled_ = true;
  bool replayValid_ = false;  // the program belongs to the current factor
  // The current factor is a full flat factorisation of full rank whose log is complete (a
  // program can be built from it).
  bool logForFactor_ = false;
  int replays_ = 0, replayFallbacks_ = 0, replayBuilds_ = 0;
  std::vector<int> lastBasis_;  // basicVar of the last factorize() (size m once factorised)
  bool lastBasisSet_ = false;
  // flatEliminate's log of the value-dependent tests, by the step before which they ran: events
  // (step, p, q, outcome): a row-singleton try of (p, q) accepted or not (p >= 0), or a
  // Markowitz candidate column q (p = -1) whose entries passing the threshold are
  // logRows_[outcome..the next Markowitz event's). (A column singleton's tolerance test is
  // checked on every pivot by the replay.)
  std::vector<int> logStep_, logP_, logQ_, logOutcome_, logRows_;
  int logCount_ = 0, logRowCount_ = 0;
  bool logOk_ = false;
  // The program. Load: the structural basic columns in position order (variable, A range), per
  // A entry in those ranges its row, or ~row if it was an explicit zero (no slot); their
  // non-zeros are slots 0.., the logicals' (value -1, written once by buildReplay) follow, then
  // the fill in creation order. pResetSlots_: logical slots that receive updates (reset to -1).
  std::vector<int> pLoadVar_, pLoadBegin_, pLoadEnd_, pLoadRow_, pResetSlots_;
  // The load when A's pattern stamp is the build's (pPatternStamp_, non-zero): the A position of
  // each structural slot 0.. in slot order, and the positions that held explicit zeros.
  std::vector<int> pLoadPos_, pLoadZeroPos_;
  std::uint64_t pPatternStamp_ = 0;
  // Tests before step k: pTestStart_[k]..pTestStart_[k+1): kind (1: row singleton with apq slot
  // pTestP_ and expected outcome; 2: Markowitz candidate: colMax not below the tolerance and
  // each slot's threshold flag as recorded), its column's slots
  // pTestSlots_[pTestSlotStart_[e]..[e+1]) (flags in pTestFlags_).
  std::vector<int> pTestStart_, pTestKind_, pTestP_, pTestExpect_, pTestSlotStart_, pTestSlots_;
  std::vector<char> pTestFlags_;
  std::vector<int> pDiagSlot_, pLSlot_, pUSlot_, pUcIndex_, pUpdStart_, pUpd_, pUpdL_;
  std::vector<double> replayVal_;
  std::vector<int> slotMap_;  // m*m, column-major: slot of active entry (i, j), else -1
  int numSlots_ = 0;

  // ---- Forrest–Tomlin updates (ForrestTomlin.cpp) ----
  ForrestTomlinUpdates ft_;
  // An FT update may be applied: full rank, the eta file holds only sign records, a slot is free.
  bool forrestTomlinPossible() const;
  // Initialises the slot arrays from the fresh factor and folds the sign records into them.
  void forrestTomlinStart();
  void forrestTomlinReplace(const ColumnView& A, int enteringVar, double alphaPivot, int pivotPos);
  // v (row-indexed, after L) ← through the row etas and U: w[pos] (position-indexed, zero on
  // entry) gets the non-zero results, listed in index; v is all zero on exit. Returns the count.
  int forrestTomlinSolveU(double* v, double* w, int* index);
  // v (position-indexed) ← through Uᵀ: w[row] gets the results, listed in index; v zero on exit.
  int forrestTomlinSolveUTranspose(double* v, double* w, int* index);
  void applyRowEtas(double* v) const;
  // The transposed row etas in reverse order; new non-zeros are appended to index (mark_).
  void applyRowEtasTranspose(double* v, int* index, int* count);
};

}  // namespace lp::detail
