#include "app/run/RecordHorizonTrace.h"

#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "app/control/HorizonController.h"
#include "app/run/RunScenario.h"

namespace app {

HorizonTrace recordHorizonTrace(const std::string& name, const OptionMap& options, RunResult* run) {
  std::unique_ptr<PreparedScenario> p = prepareScenario(name, options);
  auto* controller = dynamic_cast<HorizonController*>(&p->controller());
  if (controller == nullptr)
    throw std::invalid_argument(name + ": the options build no horizon controller (expected --horizon on an LP "
                                "scenario)");
  HorizonTrace trace;
  controller->recordTrace(&trace);
  std::ostringstream discard;
  RunResult result = p->run(discard);
  if (result.end == RunEnd::kFailed)
    throw std::runtime_error(name + ": the run failed while its LPs were recorded: " + result.endMessage);
  if (run != nullptr) *run = std::move(result);
  return trace;
}

}  // namespace app
