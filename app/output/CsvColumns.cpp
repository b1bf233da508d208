#include "app/output/CsvColumns.h"

#include "app/run/Recorder.h"

namespace app::csv {

std::string state(int i) { return "x" + std::to_string(i); }
std::string reference(int i) { return "xd" + std::to_string(i); }
std::string input(int i) { return "u" + std::to_string(i); }
std::string disturbance(int i) { return "d" + std::to_string(i); }
std::string measurement(int i) { return "y" + std::to_string(i); }
std::string stateEstimate(int i) { return "xhat" + std::to_string(i); }
std::string disturbanceEstimate(int i) { return "dhat" + std::to_string(i); }

std::vector<std::string> columns(const Recorder& rec) {
  std::vector<std::string> c{kTime};
  for (int i = 1; i <= rec.numStates(); ++i) c.push_back(state(i));
  for (int i = 1; i <= rec.numStates(); ++i) c.push_back(reference(i));
  for (int i = 1; i <= rec.numInputs(); ++i) c.push_back(input(i));
  c.insert(c.end(), rec.extraColumns().begin(), rec.extraColumns().end());
  if (rec.hasLpStats()) c.insert(c.end(), {kLpStatus, kLpIterations, kLpTimeMicros});
  return c;
}

}  // namespace app::csv
