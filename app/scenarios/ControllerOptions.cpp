#include "app/scenarios/ControllerOptions.h"

#include <stdexcept>

namespace app {

OptionSpec perStateListSpec(const std::string& name, const std::string& defaultText,
                             const std::string& help) {
  OptionSpec o(name, OptionKind::kNumberList, defaultText, "", help);
  o.rule = NumberRule::kNonNegative;
  o.valueName = "LIST";
  o.note = "a one-entry default is for every state";
  return o;
}

Eigen::VectorXd perStateOption(const OptionValues& v, const std::string& option, int n,
                               bool oneForAll, const char* what) {
  const std::vector<double>& list = v.numbers(option);
  if (list.size() == 1 && (oneForAll || !v.given(option))) return Eigen::VectorXd::Constant(n, list[0]);
  if (!v.given(option) && !list.empty() && static_cast<int>(list.size()) != n) {
    // A scenario's default list of another length than n (chain-long's graded terminal weights
    // at any --order): its first n entries, the last entry repeated for the states past its end.
    Eigen::VectorXd out = Eigen::VectorXd::Constant(n, list.back());
    for (int i = 0; i < n && i < static_cast<int>(list.size()); ++i) out[i] = list[i];
    return out;
  }
  if (static_cast<int>(list.size()) != n)
    throw std::invalid_argument("--" + option + " must have " + std::to_string(n) + " entries (" +
                                what + "), got " + std::to_string(list.size()));
  return Eigen::Map<const Eigen::VectorXd>(list.data(), static_cast<Eigen::Index>(list.size()));
}

}  // namespace app
