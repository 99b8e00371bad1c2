// The solver family: the radiosity equation of the patches, per RGB channel,
//   B_i = E_i + rho_i sum_j F_ij B_j,   that is   (I - rho F) B = E,
// one method per registry entry:
//   direct        a dense LU factorisation with partial pivoting (Eigen), the reference
//   jacobi        B^(k+1) = E + rho F B^(k), every patch from the last sweep's values
//   gauss-seidel  the same sweep in place: each patch uses the values already updated
//   progressive   Cohen, Chen, Wallace and Greenberg 1988: the patch with the most unshot energy
//                 shoots it to all others, until the unshot energy is a small fraction of the
//                 emitted; with their ambient term for display
// Each records, per iteration (a sweep; a shot), the residual max_i |E_i + rho_i (F B)_i - B_i|
// (largest channel) and the unshot energy per channel: for progressive, sum_i A_i dB_i, the
// energy not yet shot; for the others sum_i A_i |residual_i|, the energy by which the balance of
// the current solution is off. (With the matrix at hand, the energy patch j receives from a shot
// of patch i is read as F_ji; Cohen et al. compute the shooter's row F_ij and use reciprocity
// A_i F_ij = A_j F_ji, which needs no stored matrix.)
#pragma once

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "common/options.h"
#include "family/choice.h"
#include "family/registry.h"

namespace cgw {

struct RadiositySystem {
  std::size_t patches = 0;
  std::vector<double> form_factors;  // row-major, F_ij at [i * patches + j]
  std::vector<double> area;
  std::vector<glm::dvec3> reflectance, emission;
  double form_factor(std::size_t i, std::size_t j) const { return form_factors[i * patches + j]; }
};

struct SolverIteration {
  std::size_t iteration = 0;  // 1-based: sweeps or shots done
  double residual = 0.0;      // the largest channel's max_i |E + rho F B - B|
  glm::dvec3 unshot{0.0};     // per channel (see above)
  double ms = 0.0;            // solving time up to here, the residual's bookkeeping excluded
  std::size_t shooter = 0;    // progressive: the patch that shot
};

struct SolverResult {
  std::string label;
  OptionValues options;
  std::vector<glm::dvec3> radiosity;  // B per patch
  glm::dvec3 ambient{0.0};            // progressive: the ambient term (display B + rho ambient)
  std::vector<SolverIteration> history;
  std::size_t iterations = 0;
  bool converged = false;
  double ms = 0.0;  // the whole solve, the residual's bookkeeping excluded
};

class RadiositySolver {
 public:
  virtual ~RadiositySolver() = default;
  virtual SolverResult solve(const RadiositySystem& system) const = 0;
};

struct RadiositySolverInfo {
  std::string name;
  std::string summary;
  bool is_reference = false;
  std::vector<OptionSpec> options = {};
  std::function<std::unique_ptr<RadiositySolver>(const OptionValues&)> create = {};
};

using RadiositySolverRegistry = Registry<RadiositySolverInfo>;

RadiositySolverInfo direct_solver_info();
RadiositySolverInfo jacobi_solver_info();
RadiositySolverInfo gauss_seidel_solver_info();
RadiositySolverInfo progressive_solver_info();

// Solves with the chosen method (checked against the registry). A system whose reflectance is 1
// or more in a channel, or whose arrays differ in size, is a UsageError.
SolverResult solve_radiosity(const RadiositySystem& system, const Choice& solver);

// Shared by the solvers.
// E + rho F B - B per patch and channel.
std::vector<glm::dvec3> radiosity_residual(const RadiositySystem& system,
                                           const std::vector<glm::dvec3>& radiosity);
double max_residual(const std::vector<glm::dvec3>& residual);
glm::dvec3 area_weighted_magnitude(const RadiositySystem& system,
                                   const std::vector<glm::dvec3>& per_patch);
// The iterative solvers' options: a tolerance relative to the largest emission, and a cap.
std::vector<OptionSpec> iterative_solver_options(const std::string& default_max_iterations);
struct IterativeSettings {
  double tolerance = 1e-6;
  std::size_t max_iterations = 10000;
};
IterativeSettings iterative_settings(const std::string& owner, const OptionValues& options);
double largest_emission(const RadiositySystem& system);
// The sweeps of Jacobi and Gauss-Seidel: from B = E, `sweep` until the residual is within the
// tolerance or the cap is reached, each sweep timed and recorded.
SolverResult run_sweeps(const RadiositySystem& system, const IterativeSettings& settings,
                        const std::function<void(std::vector<glm::dvec3>& radiosity)>& sweep);

}  // namespace cgw
