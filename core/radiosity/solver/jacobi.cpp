// Jacobi iteration (Golub and Van Loan 10.1): B^(k+1)_i = E_i + rho_i sum_j F_ij B^(k)_j, every
// patch gathering from the previous sweep's radiosities. It converges because rho < 1 and each
// row of F sums to at most 1, so the iteration matrix rho F has norm below 1: the error shrinks
// at least by max rho per sweep.
#include "radiosity/solver/radiosity_solver.h"

namespace cgw {

namespace {

class Jacobi final : public RadiositySolver {
 public:
  explicit Jacobi(IterativeSettings settings) : settings_(settings) {}
  SolverResult solve(const RadiositySystem& s) const override {
    std::vector<glm::dvec3> previous(s.patches);
    return run_sweeps(s, settings_, [&](std::vector<glm::dvec3>& b) {
      previous = b;
      for (std::size_t i = 0; i < s.patches; ++i) {
        glm::dvec3 gathered(0.0);
        const double* row = s.form_factors.data() + i * s.patches;
        for (std::size_t j = 0; j < s.patches; ++j) gathered += row[j] * previous[j];
        b[i] = s.emission[i] + s.reflectance[i] * gathered;
      }
    });
  }

 private:
  IterativeSettings settings_;
};

}  // namespace

RadiositySolverInfo jacobi_solver_info() {
  RadiositySolverInfo info;
  info.name = "jacobi";
  info.summary = "Jacobi sweeps: every patch gathers from the last sweep's radiosities";
  info.options = iterative_solver_options("10000");
  info.create = [](const OptionValues& o) {
    return std::make_unique<Jacobi>(iterative_settings("jacobi", o));
  };
  return info;
}

}  // namespace cgw
