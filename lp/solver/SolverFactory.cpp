// lp::makeSolver / availableSolvers / registerSolver (declared in lp/solver/Solver.h): the solver
// registry of lpctl::lp. "simplex" is built in; everything else is registered by name.
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "lp/simplex/Simplex.h"
#include "lp/solver/Solver.h"

namespace lp {

namespace {

struct Entry {
  std::string name;
  SolverFactory factory = nullptr;  // null: known but unavailable
  std::string reason;               // why unavailable
};

struct Registry {
  std::mutex mutex;
  std::vector<Entry> entries;  // registration order
};

// Function-local static: ready on first use, whatever the order of static initialisation.
Registry& registry() {
  static Registry r;
  return r;
}

void add(Entry entry) {
  if (entry.name == "simplex")
    throw std::invalid_argument(
        "lp::registerSolver: 'simplex' is the built-in solver and cannot be replaced");
  if (entry.name.empty()) throw std::invalid_argument("lp::registerSolver: empty solver name");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (Entry& e : r.entries)
    if (e.name == entry.name) {
      e = std::move(entry);
      return;
    }
  r.entries.push_back(std::move(entry));
}

}  // namespace

void registerSolver(const std::string& name, SolverFactory factory) {
  if (factory == nullptr)
    throw std::invalid_argument("lp::registerSolver: null factory for solver '" + name + "'");
  add(Entry{name, factory, {}});
}

void registerUnavailableSolver(const std::string& name, const std::string& reason) {
  add(Entry{name, nullptr, reason});
}

std::vector<std::string> availableSolvers() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names{"simplex"};
  for (const Entry& e : r.entries)
    if (e.factory) names.push_back(e.name);
  return names;
}

std::unique_ptr<Solver> makeSolver(const std::string& name) {
  if (name == "simplex") return std::make_unique<Simplex>();
  SolverFactory factory = nullptr;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const Entry& e : r.entries) {
      if (e.name != name) continue;
      if (!e.factory) throw std::invalid_argument("solver '" + name + "' " + e.reason);
      factory = e.factory;
    }
  }
  if (factory) return factory();
  std::string expected;
  for (const std::string& s : availableSolvers()) expected += (expected.empty() ? "" : ", ") + s;
  throw std::invalid_argument("unknown solver '" + name + "' (expected one of: " + expected + ")");
}

}  // namespace lp
