#include "lp/tracking/HorizonLayout.h"

namespace lp::detail {

void HorizonLayout::setUp(int nIn, int rIn, int HIn, int mGIn, const std::vector<int>& bounded,
                          bool split, bool rateIn, bool softIn, bool factoredIn) {
  n = nIn;
  r = rIn;
  H = HIn;
  mG = mGIn;
  rate = rateIn;
  soft = softIn;
  factored = factoredIn;
  splitSteps = split ? H : 1;
  boundedState = bounded;
  nb = static_cast<int>(bounded.size());
  boundIndex.assign(n, -1);
  for (int b = 0; b < nb; ++b) boundIndex[bounded[b]] = b;
  const int vCount = soft ? nb * H : 0;
  ePlus = 0;
  eMinus = ePlus + n * H;
  u = eMinus + n * H;
  uMinus = u + r * H;
  dPlus = uMinus + r * splitSteps;
  dMinus = dPlus + (rate ? r * H : 0);
  vPlus = dMinus + (rate ? r * H : 0);
  vMinus = vPlus + vCount;
  s = vMinus + vCount;
  numCols = s + (soft ? mG * H : 0);
  dyn = 0;
  rateRow = dyn + n * H;
  inputRow = rateRow + (rate ? r * H : 0);
  softRow = inputRow + (factored ? r * H : 0);
  gRow = softRow + vCount;
  numRows = gRow + mG * H;
}

}  // namespace lp::detail
