// Gauss-Seidel iteration (Cohen and Greenberg 1985 solve the hemicube's system so): the Jacobi
// sweep done in place, each patch gathering from the radiosities already updated in this sweep,
// which typically halves the sweeps the same tolerance takes.
#include "radiosity/solver/radiosity_solver.h"

namespace cgw {

namespace {

class GaussSeidel final : public RadiositySolver {
 public:
  explicit GaussSeidel(IterativeSettings settings) : settings_(settings) {}
  SolverResult solve(const RadiositySystem& s) const override {
    return run_sweeps(s, settings_, [&](std::vector<glm::dvec3>& b) {
      for (std::size_t i = 0; i < s.patches; ++i) {
        glm::dvec3 gathered(0.0);
        const double* row = s.form_factors.data() + i * s.patches;
        for (std::size_t j = 0; j < s.patches; ++j) gathered += row[j] * b[j];
        b[i] = s.emission[i] + s.reflectance[i] * gathered;
      }
    });
  }

 private:
  IterativeSettings settings_;
};

}  // namespace

RadiositySolverInfo gauss_seidel_solver_info() {
  RadiositySolverInfo info;
  info.name = "gauss-seidel";
  info.summary = "Gauss-Seidel sweeps: the Jacobi sweep in place, using the values just updated";
  info.options = iterative_solver_options("10000");
  info.create = [](const OptionValues& o) {
    return std::make_unique<GaussSeidel>(iterative_settings("gauss-seidel", o));
  };
  return info;
}

}  // namespace cgw
