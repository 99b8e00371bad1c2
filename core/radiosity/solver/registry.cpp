#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "radiosity/solver/radiosity_solver.h"

namespace cgw {

template <>
RadiositySolverRegistry& RadiositySolverRegistry::instance() {
  static RadiositySolverRegistry registry = [] {
    RadiositySolverRegistry r("radiosity solver");
    // One line per solver; the reference first.
    r.add(direct_solver_info());
    r.add(jacobi_solver_info());
    r.add(gauss_seidel_solver_info());
    r.add(progressive_solver_info());
    return r;
  }();
  return registry;
}

namespace {

void check_system(const RadiositySystem& s) {
  const std::size_t n = s.patches;
  if (s.form_factors.size() != n * n || s.area.size() != n || s.reflectance.size() != n ||
      s.emission.size() != n)
    throw UsageError("radiosity system: " + std::to_string(n) +
                     " patches but arrays of other sizes");
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      if (!(s.reflectance[i][c] >= 0.0 && s.reflectance[i][c] < 1.0)) {
        std::ostringstream m;
        m << "radiosity system: patch " << i << " has reflectance " << s.reflectance[i][c]
          << " in channel " << c << "; it must lie in [0, 1) for the solution to converge";
        throw UsageError(m.str());
      }
    }
    if (!(s.area[i] > 0.0))
      throw UsageError("radiosity system: patch " + std::to_string(i) + " has no area");
  }
}

}  // namespace

SolverResult solve_radiosity(const RadiositySystem& system, const Choice& solver) {
  const RadiositySolverInfo& info = RadiositySolverRegistry::instance().get(solver.name);
  const OptionValues options = resolve_options(info.name, info.options, solver.options);
  check_system(system);
  SolverResult result = info.create(options)->solve(system);
  result.label = solver.label.empty() ? solver.name : solver.label;
  result.options = options;
  return result;
}

std::vector<glm::dvec3> radiosity_residual(const RadiositySystem& s,
                                           const std::vector<glm::dvec3>& b) {
  std::vector<glm::dvec3> r(s.patches);
  for (std::size_t i = 0; i < s.patches; ++i) {
    glm::dvec3 gathered(0.0);
    const double* row = s.form_factors.data() + i * s.patches;
    for (std::size_t j = 0; j < s.patches; ++j) gathered += row[j] * b[j];
    r[i] = s.emission[i] + s.reflectance[i] * gathered - b[i];
  }
  return r;
}

double max_residual(const std::vector<glm::dvec3>& residual) {
  double m = 0.0;
  for (const glm::dvec3& r : residual)
    m = std::max({m, std::abs(r.x), std::abs(r.y), std::abs(r.z)});
  return m;
}

glm::dvec3 area_weighted_magnitude(const RadiositySystem& s,
                                   const std::vector<glm::dvec3>& per_patch) {
  glm::dvec3 sum(0.0);
  for (std::size_t i = 0; i < s.patches; ++i) sum += s.area[i] * glm::abs(per_patch[i]);
  return sum;
}

double largest_emission(const RadiositySystem& s) {
  double m = 0.0;
  for (const glm::dvec3& e : s.emission) m = std::max({m, e.x, e.y, e.z});
  return m;
}

std::vector<OptionSpec> iterative_solver_options(const std::string& default_max_iterations) {
  return {{"tolerance",
           "stop when the residual (progressive: the unshot energy) is this fraction of the "
           "largest emission (progressive: of the emitted energy), 1e-15 to 1",
           "1e-6",
           {}},
          {"max-iterations",
           "stop after this many sweeps (progressive: shots), 1 to 10^8",
           default_max_iterations,
           {}}};
}

IterativeSettings iterative_settings(const std::string& owner, const OptionValues& options) {
  IterativeSettings s;
  s.tolerance = number_option(owner, options, "tolerance", 1e-15, 1.0);
  s.max_iterations =
      std::size_t(whole_number_option(owner, options, "max-iterations", 1, 100'000'000));
  return s;
}

SolverResult run_sweeps(const RadiositySystem& system, const IterativeSettings& settings,
                        const std::function<void(std::vector<glm::dvec3>& radiosity)>& sweep) {
  SolverResult result;
  result.radiosity = system.emission;
  const double goal = settings.tolerance * std::max(largest_emission(system), 1e-300);
  double solving_ms = 0.0;
  for (std::size_t k = 1; k <= settings.max_iterations; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    sweep(result.radiosity);
    solving_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::vector<glm::dvec3> r = radiosity_residual(system, result.radiosity);
    result.history.push_back({.iteration = k,
                              .residual = max_residual(r),
                              .unshot = area_weighted_magnitude(system, r),
                              .ms = solving_ms});
    result.iterations = k;
    if (result.history.back().residual <= goal) {
      result.converged = true;
      break;
    }
  }
  result.ms = solving_ms;
  return result;
}

}  // namespace cgw
