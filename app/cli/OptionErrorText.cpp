#include "app/cli/OptionErrorText.h"

#include <map>

namespace app {
namespace {

namespace po = boost::program_options;

// Reaches the protected substitution table through a member pointer formed in a derived class:
// the one standard way to read a protected member of a base object that is not our own.
struct SubstitutionAccess : po::error_with_option_name {
  static std::map<std::string, std::string>& of(po::error_with_option_name& e) {
    return e.*(&SubstitutionAccess::m_substitutions);
  }
};

// '%' is swapped for a control character that no message template contains, and swapped back
// once the template is filled.
constexpr char kMaskedPercent = '\x1a';

std::string replaceAll(std::string s, char from, char to) {
  for (char& c : s)
    if (c == from) c = to;
  return s;
}

}  // namespace

std::string optionErrorText(const po::error& e) {
  const auto* named = dynamic_cast<const po::error_with_option_name*>(&e);
  if (named == nullptr) return e.what();
  po::error_with_option_name masked(*named);  // the template and the values, not the type
  for (auto& [key, value] : SubstitutionAccess::of(masked)) value = replaceAll(value, '%', kMaskedPercent);
  return replaceAll(masked.what(), kMaskedPercent, '%');
}

}  // namespace app
