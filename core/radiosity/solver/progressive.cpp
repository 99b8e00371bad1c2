// Progressive refinement (Cohen, Chen, Wallace and Greenberg 1988, "A progressive refinement
// approach to fast radiosity image generation"):
//   1. B = E and the unshot radiosity dB = E,
//   2. pick the patch i with the most unshot energy, A_i dB_i (summed over the channels),
//   3. shoot it: every patch j receives rho_j F_ji dB_i, added to both its B_j and its dB_j,
//   4. dB_i = 0, and repeat until the unshot energy sum_i A_i dB_i is `tolerance` of the emitted.
// Each shot keeps B = E + rho F (B - dB): the residual is rho F dB, which is 0 once all is shot.
// For display before then, the paper's ambient term stands for the energy not yet shot, spread
// evenly: ambient = R sum_i A_i dB_i / sum_i A_i with the interreflection factor
// R = 1 / (1 - rho_avg), rho_avg the area-weighted mean reflectance; a patch shows B + rho ambient.
#include <algorithm>
#include <chrono>

#include "radiosity/solver/radiosity_solver.h"

namespace cgw {

namespace {

constexpr std::size_t kMaxResidualEvery = 1'000'000;

class Progressive final : public RadiositySolver {
 public:
  Progressive(IterativeSettings settings, std::size_t residual_every)
      : settings_(settings), residual_every_(residual_every) {}

  SolverResult solve(const RadiositySystem& s) const override {
    const std::size_t n = s.patches;
    SolverResult result;
    // 1.
    result.radiosity = s.emission;
    std::vector<glm::dvec3> unshot = s.emission;
    glm::dvec3 unshot_energy = area_weighted_magnitude(s, unshot);
    const glm::dvec3 emitted = unshot_energy;
    const double goal = settings_.tolerance * (emitted.x + emitted.y + emitted.z);
    const std::size_t residual_every =
        residual_every_ > 0 ? residual_every_ : std::max<std::size_t>(n, 1);
    double solving_ms = 0.0;
    for (std::size_t k = 1; k <= settings_.max_iterations && n > 0; ++k) {
      if (unshot_energy.x + unshot_energy.y + unshot_energy.z <= goal) {
        result.converged = true;
        break;
      }
      const auto t0 = std::chrono::steady_clock::now();
      // 2.
      std::size_t shooter = 0;
      double most = -1.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double energy = s.area[i] * (unshot[i].x + unshot[i].y + unshot[i].z);
        if (energy > most) most = energy, shooter = i;
      }
      // 3. Patch j receives the fraction F_ji of what leaves i (column i of the matrix).
      const glm::dvec3 shot = unshot[shooter];
      for (std::size_t j = 0; j < n; ++j) {
        const double f = s.form_factors[j * n + shooter];
        if (f == 0.0) continue;
        const glm::dvec3 received = s.reflectance[j] * f * shot;
        result.radiosity[j] += received;
        unshot[j] += received;
        unshot_energy += s.area[j] * received;
      }
      // 4.
      unshot_energy -= s.area[shooter] * unshot[shooter];
      unshot[shooter] = glm::dvec3(0.0);
      solving_ms +=
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      SolverIteration it{
          .iteration = k, .unshot = unshot_energy, .ms = solving_ms, .shooter = shooter};
      it.residual = k % residual_every == 0 ? max_residual(radiosity_residual(s, result.radiosity))
                                            : -1.0;  // not measured at this shot
      result.history.push_back(it);
      result.iterations = k;
    }
    if (!result.converged && n > 0) {
      result.converged = unshot_energy.x + unshot_energy.y + unshot_energy.z <= goal;
    }
    if (!result.history.empty() && result.history.back().residual < 0.0) {
      result.history.back().residual = max_residual(radiosity_residual(s, result.radiosity));
    }
    result.ambient = ambient_term(s, unshot);
    result.ms = solving_ms;
    return result;
  }

 private:
  static glm::dvec3 ambient_term(const RadiositySystem& s, const std::vector<glm::dvec3>& unshot) {
    double total_area = 0.0;
    glm::dvec3 rho_sum(0.0), unshot_sum(0.0);
    for (std::size_t i = 0; i < s.patches; ++i) {
      total_area += s.area[i];
      rho_sum += s.area[i] * s.reflectance[i];
      unshot_sum += s.area[i] * unshot[i];
    }
    if (!(total_area > 0.0)) return glm::dvec3(0.0);
    const glm::dvec3 rho_avg = rho_sum / total_area;
    return unshot_sum / total_area / (glm::dvec3(1.0) - rho_avg);
  }

  IterativeSettings settings_;
  std::size_t residual_every_;
};

}  // namespace

RadiositySolverInfo progressive_solver_info() {
  RadiositySolverInfo info;
  info.name = "progressive";
  info.summary =
      "Cohen et al. 1988: the patch with the most unshot energy shoots it to all others; the "
      "ambient term for display";
  info.options = iterative_solver_options("1000000");
  info.options.push_back({"residual-every",
                          "measure the residual (O(n^2)) after every N-th shot and the last, 0 to "
                          "10^6; 0: every n-th for n patches, which costs as much as the shots "
                          "(the unshot energy is recorded at every shot)",
                          "0",
                          {}});
  info.create = [](const OptionValues& o) {
    return std::make_unique<Progressive>(
        iterative_settings("progressive", o),
        std::size_t(whole_number_option("progressive", o, "residual-every", 0,
                                        std::int64_t(kMaxResidualEvery))));
  };
  return info;
}

}  // namespace cgw
