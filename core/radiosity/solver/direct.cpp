// The direct solve, the solvers' reference: (I - rho F) B = E for each channel, a dense LU
// factorisation with partial pivoting (Eigen's PartialPivLU; Golub and Van Loan, "Matrix
// Computations", 3.4). O(n^3): for scenes of up to a few thousand patches.
#include <Eigen/Dense>
#include <chrono>

#include "radiosity/solver/radiosity_solver.h"

namespace cgw {

namespace {

class Direct final : public RadiositySolver {
 public:
  SolverResult solve(const RadiositySystem& s) const override {
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::Index n = Eigen::Index(s.patches);
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        f(s.form_factors.data(), n, n);
    SolverResult result;
    result.radiosity.assign(s.patches, glm::dvec3(0.0));
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd rho(n), e(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        rho[i] = s.reflectance[std::size_t(i)][c];
        e[i] = s.emission[std::size_t(i)][c];
      }
      const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n) - rho.asDiagonal() * f;
      const Eigen::VectorXd b = m.partialPivLu().solve(e);
      for (Eigen::Index i = 0; i < n; ++i) result.radiosity[std::size_t(i)][c] = b[i];
    }
    result.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<glm::dvec3> r = radiosity_residual(s, result.radiosity);
    result.history.push_back({.iteration = 1,
                              .residual = max_residual(r),
                              .unshot = area_weighted_magnitude(s, r),
                              .ms = result.ms});
    result.iterations = 1;
    result.converged = true;
    return result;
  }
};

}  // namespace

RadiositySolverInfo direct_solver_info() {
  RadiositySolverInfo info;
  info.name = "direct";
  info.summary = "dense LU with partial pivoting of (I - rho F) B = E per channel: the reference";
  info.is_reference = true;
  info.create = [](const OptionValues&) { return std::make_unique<Direct>(); };
  return info;
}

}  // namespace cgw
