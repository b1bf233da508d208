// lp::Simplex — the project's own LP solver: revised primal and dual simplex on the bounded form
// (non-basic variables sit at a bound), sparse LU of the basis with updates, warm start.
// See the .cpp and the files it includes for the algorithmic roles.
#pragma once

#include <memory>

#include "lp/Solver.h"

namespace lp {

class Simplex final : public Solver {
 public:
  Simplex();
  ~Simplex() override;
  Simplex(const Simplex&) = delete;
  Simplex& operator=(const Simplex&) = delete;

  std::string name() const override { return "simplex"; }
  void load(const Model& model) override;
  void setOptions(const SolverOptions& options) override;
  void setRowBounds(int row, double lower, double upper) override;
  void setColBounds(int col, double lower, double upper) override;
  void setCost(int col, double cost) override;
  void setCoefficient(int row, int col, double value) override;
  void setBasis(const Basis& basis) override;
  Result solve() override;
  Status solveInPlace(double* objective, int* iterations) override;
  double primalValue(int col) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lp
