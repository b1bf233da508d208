// Internal: the column and row layout of lp::HorizonLp (see lp/tracking/HorizonLp.h for the
// formulation) and the generator of every column's entries from the current model (Φ, Δ, G),
// shared by the build and by the in-place coefficient updates, so that both always agree on which
// entry sits where. Not part of the public API.
//
// Columns, in this order (j = step 0..H−1; for e and v, step j is x̂(j+1)):
//   e⁺(j, i), e⁻(j, i)        nH each, state-major (i·H + j: a state's bounds are one run)
//   u(j, l)                   rH (u⁺ when split; factored inputs: a(j, l), a⁺ when split)
//   u⁻(j, l)                  r·splitSteps (splitSteps = H with R > 0, else 1: u(0) only)
//   d⁺(j, l), d⁻(j, l)        rH each, with S > 0
//   v⁺(j, b), v⁻(j, b)        nb·H each, soft bounds (b indexes the states with a finite bound)
//   s(j, g)                   m_G·H, soft bounds with G rows
// Rows: dyn(j, i) nH; rate(j, l) rH (S > 0); input(j, l) rH (factored inputs: α ≤ K a(j) ≤ β);
// soft(j, b) nb·H (soft); G(j, g) m_G·H.
#pragma once

#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace lp::detail {

struct HorizonLayout {
  int n = 0, r = 0, H = 0, mG = 0, nb = 0;
  bool rate = false, soft = false, factored = false;
  int splitSteps = 1;
  std::vector<int> boundedState;  // nb states with a finite θ or λ
  std::vector<int> boundIndex;    // n: b of state i, or −1

  // Column offsets.
  int ePlus = 0, eMinus = 0, u = 0, uMinus = 0, dPlus = 0, dMinus = 0, vPlus = 0, vMinus = 0,
      s = 0, numCols = 0;
  // Row offsets.
  int dyn = 0, rateRow = 0, inputRow = 0, softRow = 0, gRow = 0, numRows = 0;

  void setUp(int n, int r, int H, int mG, const std::vector<int>& bounded, bool split, bool rate,
             bool soft, bool factored);

  int ePlusCol(int j, int i) const { return ePlus + i * H + j; }
  int eMinusCol(int j, int i) const { return eMinus + i * H + j; }
  int uCol(int j, int l) const { return u + j * r + l; }
  int uMinusCol(int j, int l) const { return uMinus + j * r + l; }  // j < splitSteps
  int dPlusCol(int j, int l) const { return dPlus + j * r + l; }
  int dMinusCol(int j, int l) const { return dMinus + j * r + l; }
  int vPlusCol(int j, int b) const { return vPlus + j * nb + b; }
  int vMinusCol(int j, int b) const { return vMinus + j * nb + b; }
  int sCol(int j, int g) const { return s + j * mG + g; }
  int dynRow(int j, int i) const { return dyn + j * n + i; }
  int rateRowOf(int j, int l) const { return rateRow + j * r + l; }
  int inputRowOf(int j, int l) const { return inputRow + j * r + l; }
  int softRowOf(int j, int b) const { return softRow + j * nb + b; }
  int gRowOf(int j, int g) const { return gRow + j * mG + g; }
};

// The current model data the column entries are made of: compressed column-major sparse
// matrices (patterns fixed); delta is Δ, or Δ0 with factored inputs, and K (r × r, dense) the
// input map u = K a of factored inputs.
struct HorizonData {
  const Eigen::SparseMatrix<double>* phi = nullptr;
  const Eigen::SparseMatrix<double>* delta = nullptr;
  const Eigen::SparseMatrix<double>* G = nullptr;
  const Eigen::MatrixXd* K = nullptr;
};

// Where a column entry's value comes from: a fixed factor (±1), or factor · source[index] with
// the index into Φ's, Δ's (Δ0's) or G's valuePtr(), or K's dense column-major storage (m + l·r).
enum class EntrySource { kFixed, kPhi, kDelta, kG, kK };

inline double sourceValue(const HorizonData& D, EntrySource source, int index) {
  switch (source) {
    case EntrySource::kPhi: return D.phi->valuePtr()[index];
    case EntrySource::kDelta: return D.delta->valuePtr()[index];
    case EntrySource::kG: return D.G->valuePtr()[index];
    case EntrySource::kK: return D.K->data()[index];
    case EntrySource::kFixed: break;
  }
  return 1.0;
}

// Calls f(row, factor, source, index) for every entry of column col, in a fixed order (the
// storage order of the built model): the entry's value is factor (source kFixed, index −1) or
// factor · sourceValue(D, source, index), factor = ±1. Rows within a column are distinct.
template <class F>
void forEachSourcedEntry(const HorizonLayout& L, const HorizonData& D, int col, F&& f) {
  if (col < L.u) {  // e⁺ / e⁻
    const bool plus = col < L.eMinus;
    const int k = col - (plus ? L.ePlus : L.eMinus);
    const int i = k / L.H, j = k % L.H;
    const double sign = plus ? 1.0 : -1.0;
    f(L.dynRow(j, i), sign, EntrySource::kFixed, -1);
    if (j + 1 < L.H) {
      const int* rows = D.phi->innerIndexPtr();
      for (int p = D.phi->outerIndexPtr()[i]; p < D.phi->outerIndexPtr()[i + 1]; ++p)
        f(L.dynRow(j + 1, rows[p]), -sign, EntrySource::kPhi, p);
    }
    if (L.soft && L.boundIndex[i] >= 0) f(L.softRowOf(j, L.boundIndex[i]), sign, EntrySource::kFixed, -1);
    if (L.mG > 0) {
      const int* rows = D.G->innerIndexPtr();
      for (int p = D.G->outerIndexPtr()[i]; p < D.G->outerIndexPtr()[i + 1]; ++p)
        f(L.gRowOf(j, rows[p]), sign, EntrySource::kG, p);
    }
    return;
  }
  if (col < L.dPlus) {  // u / u⁺ / u⁻
    const bool minus = col >= L.uMinus;
    const int k = col - (minus ? L.uMinus : L.u);
    const int j = k / L.r, l = k % L.r;
    const double sign = minus ? -1.0 : 1.0;
    const int* rows = D.delta->innerIndexPtr();
    for (int p = D.delta->outerIndexPtr()[l]; p < D.delta->outerIndexPtr()[l + 1]; ++p)
      f(L.dynRow(j, rows[p]), -sign, EntrySource::kDelta, p);
    if (L.factored)
      for (int m = 0; m < L.r; ++m) f(L.inputRowOf(j, m), sign, EntrySource::kK, m + l * L.r);
    if (L.rate) {
      f(L.rateRowOf(j, l), sign, EntrySource::kFixed, -1);
      if (j + 1 < L.H) f(L.rateRowOf(j + 1, l), -sign, EntrySource::kFixed, -1);
    }
    return;
  }
  if (col < L.vPlus) {  // d⁺ / d⁻
    const bool plus = col < L.dMinus;
    const int k = col - (plus ? L.dPlus : L.dMinus);
    f(L.rateRowOf(k / L.r, k % L.r), plus ? -1.0 : 1.0, EntrySource::kFixed, -1);
    return;
  }
  if (col < L.s) {  // v⁺ / v⁻
    const bool plus = col < L.vMinus;
    const int k = col - (plus ? L.vPlus : L.vMinus);
    f(L.softRowOf(k / L.nb, k % L.nb), plus ? -1.0 : 1.0, EntrySource::kFixed, -1);
    return;
  }
  const int k = col - L.s;  // s(j, g)
  f(L.gRowOf(k / L.mG, k % L.mG), -1.0, EntrySource::kFixed, -1);
}

// Calls f(row, value) for every entry of column col, in forEachSourcedEntry's order.
template <class F>
void forEachEntry(const HorizonLayout& L, const HorizonData& D, int col, F&& f) {
  forEachSourcedEntry(L, D, col, [&](int row, double factor, EntrySource source, int index) {
    f(row, source == EntrySource::kFixed ? factor : factor * sourceValue(D, source, index));
  });
}

}  // namespace lp::detail
