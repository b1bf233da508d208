// libFuzzer target: the MPS reader (lp::readMpsFromString, fixed, free and automatic format).
// Contract under test: any text either reads into a model that passes Model::validate(), or is
// rejected with std::invalid_argument (one message naming the line); anything else (another
// exception, a crash, a sanitizer report, a leak, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "lp/model/MpsReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (lp::MpsFormat format : {lp::MpsFormat::kAuto, lp::MpsFormat::kFixed, lp::MpsFormat::kFree}) {
    try {
      lp::MpsInfo info;
      const lp::Model model = lp::readMpsFromString(text, "fuzz.mps", format, &info);
      model.validate();  // a model the reader returns must be valid
    } catch (const std::invalid_argument&) {
      // rejected input: the expected answer to bad text
    }
  }
  return 0;
}
