// workbench bench --family radiosity: the radiosity families' speed against error.
//   1. form factors: every registered method but the reference, at a sweep of its own setting
//      (hemicube resolutions, ray-cast samples), on the furnace cube meshed into elements, each
//      timed (median of --repeat) and measured against the closed forms of `analytic` (the
//      largest relative error over the faces' factors to each other): bench.json, bench.csv,
//      bench.svg with the Pareto front,
//   2. solvers: every registered solver on the Cornell box's system, its residual at every
//      iteration against the time spent (convergence.csv, convergence.svg) and its RMSE against
//      the direct solve once converged, over the surfaces that emit nothing (rows of
//      bench.json).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "commands/commands.h"
#include "radiosity/radiosity.h"
#include "report/bench_report.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

struct Sweep {
  std::vector<std::string> form_factors;
  int elements = 8;
  double cornell_patch_size = 60.0;
  std::string cornell_form_factor = "hemicube:resolution=128";
};

Sweep sweep(bool quick) {
  Sweep s;
  const std::vector<int> resolutions =
      quick ? std::vector<int>{8, 32} : std::vector<int>{8, 16, 32, 64, 128, 256};
  const std::vector<int> samples =
      quick ? std::vector<int>{16, 256} : std::vector<int>{16, 256, 4096};
  for (const FormFactorInfo& info : FormFactorRegistry::instance().all()) {
    if (info.is_reference) continue;
    if (info.name == "hemicube") {
      for (int r : resolutions)
        s.form_factors.push_back("hemicube:resolution=" + std::to_string(r));
    } else if (info.name == "ray-cast" || info.name == "nusselt") {
      for (int n : samples) s.form_factors.push_back(info.name + ":samples=" + std::to_string(n));
    } else {
      s.form_factors.push_back(info.name);
    }
  }
  if (quick) {
    s.elements = 4;
    s.cornell_patch_size = 150.0;
    s.cornell_form_factor = "hemicube:resolution=32";
  }
  return s;
}

// F between the faces (polygons) of a mesh: the area-weighted mean over each face's elements.
std::vector<double> face_factors(const RadiosityMesh& mesh, const FormFactorMatrix& f) {
  const std::size_t n = mesh.polygons;
  std::vector<double> out(n * n, 0.0), area(n, 0.0);
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const std::size_t a = mesh.patch_of(e).polygon - 1;
    area[a] += mesh.elements[e].area;
    for (std::size_t j = 0; j < mesh.patches.size(); ++j)
      out[a * n + mesh.patches[j].polygon - 1] += mesh.elements[e].area * f.at(e, j);
  }
  for (std::size_t k = 0; k < out.size(); ++k) out[k] /= area[k / n];
  return out;
}

double largest_relative_error(const std::vector<double>& f, const std::vector<double>& exact) {
  double worst = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (exact[k] > 0.0) worst = std::max(worst, std::abs(f[k] - exact[k]) / exact[k]);
  }
  return worst;
}

std::vector<BenchRow> form_factor_rows(const Args& args, const Sweep& s, int repeat, int threads) {
  const Scene furnace = load_cli_scene_file(args, "scenes/radiosity_furnace.json");
  // The reference meshed one patch per face (where its closed forms apply); the methods meshed
  // into elements, so that their rows are area-to-area.
  const RadiosityMesh faces = build_radiosity_mesh(furnace, {});
  const std::vector<double> exact =
      face_factors(faces, compute_form_factors(faces, {"analytic", {}, "analytic"}, threads));
  const RadiosityMesh mesh =
      build_radiosity_mesh(furnace, {.patch_size = 0.0, .element_subdivisions = s.elements});
  std::vector<BenchRow> rows;
  for (const std::string& text : s.form_factors) {
    const Choice choice = parse_choice(FormFactorRegistry::instance(), text);
    std::vector<double> ms;
    FormFactorMatrix f;
    for (int r = 0; r < repeat; ++r) {
      f = compute_form_factors(mesh, choice, threads);
      ms.push_back(f.prepare_ms + f.rows_ms);
    }
    BenchRow row;
    row.scene = "radiosity_furnace";
    row.series = "form-factor";
    row.triangles = mesh.elements.size();
    row.label = text;
    row.ran = true;
    row.time = summarize_times(ms);
    row.reference = "analytic, one patch per face";
    row.fraction = largest_relative_error(face_factors(mesh, f), exact);
    rows.push_back(row);
  }
  return rows;
}

std::string scientific(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

struct Convergence {
  std::string solver;
  std::vector<SolverIteration> history;
};

// log10(residual) against ms, one polyline per solver.
void write_convergence_svg(const std::filesystem::path& path,
                           const std::vector<Convergence>& runs) {
  constexpr double kWidth = 640, kHeight = 400, kMargin = 50;
  double t_max = 1e-3, lo = 0.0, hi = -300.0;
  for (const Convergence& c : runs) {
    for (const SolverIteration& it : c.history) {
      if (it.residual <= 0.0) continue;
      t_max = std::max(t_max, it.ms);
      lo = std::min(lo, std::log10(it.residual)), hi = std::max(hi, std::log10(it.residual));
    }
  }
  if (hi <= lo) hi = lo + 1.0;
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e"};
  std::ofstream out(path);
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kWidth << "' height='" << kHeight
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n"
      << "<text x='" << kMargin << "' y='20'>radiosity solvers: log10 residual (y, " << lo << " .. "
      << hi << ") against solving ms (x, 0 .. " << t_max << ")</text>\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    out << "<polyline fill='none' stroke='" << colours[k % 5] << "' points='";
    for (const SolverIteration& it : runs[k].history) {
      if (it.residual <= 0.0) continue;
      const double x = kMargin + (kWidth - 2 * kMargin) * it.ms / t_max;
      const double y =
          kHeight - kMargin - (kHeight - 2 * kMargin) * (std::log10(it.residual) - lo) / (hi - lo);
      out << x << "," << y << " ";
    }
    out << "'/>\n<text x='" << kWidth - 160 << "' y='" << 40 + 16 * double(k) << "' fill='"
        << colours[k % 5] << "'>" << runs[k].solver << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace

int run_radiosity_bench(const Args& args) {
  const std::filesystem::path dir = args.require("out");
  const bool quick = args.has("quick");
  const int repeat = args.get_int("repeat", quick ? 1 : kDefaultRepeat, 1, kMaxRepeat);
  const int threads = args.get_int("threads", 2, 1, 64);
  const Sweep s = sweep(quick);
  std::filesystem::create_directories(dir);

  // 1.
  std::vector<BenchRow> rows = form_factor_rows(args, s, repeat, threads);

  // 2.
  const Scene cornell = load_cli_scene_file(args, "scenes/radiosity_cornell_box.json");
  RadiosityOptions o;
  o.mesh.patch_size = s.cornell_patch_size;
  o.form_factor = parse_choice(FormFactorRegistry::instance(), s.cornell_form_factor);
  o.solver = {"direct", {}, "direct"};
  o.threads = threads;
  const RadiosityRun base = run_radiosity(cornell, o);
  std::vector<Convergence> runs;
  std::ofstream csv(dir / "convergence.csv");
  csv << "solver,iteration,ms,residual,unshot_r,unshot_g,unshot_b\n";
  for (const RadiositySolverInfo& info : RadiositySolverRegistry::instance().all()) {
    const Choice choice =
        parse_choice(RadiositySolverRegistry::instance(),
                     info.name == "progressive" ? "progressive:residual-every=1" : info.name);
    std::vector<double> ms;
    SolverResult result;
    for (int r = 0; r < repeat; ++r) {
      result = solve_radiosity(base.system, choice);
      ms.push_back(result.ms);
    }
    double d2 = 0.0, b2 = 0.0;
    for (std::size_t i = 0; i < result.radiosity.size(); ++i) {
      // Over the surfaces that emit nothing, as radiosity.json's against_direct.
      const glm::dvec3& e = base.system.emission[i];
      if (e.x > 0.0 || e.y > 0.0 || e.z > 0.0) continue;
      const glm::dvec3 d = result.radiosity[i] - base.solution.radiosity[i];
      d2 += glm::dot(d, d);
      b2 += glm::dot(base.solution.radiosity[i], base.solution.radiosity[i]);
    }
    BenchRow row;
    row.scene = "radiosity_cornell_box";
    row.series = "solver";
    row.triangles = base.system.patches;
    row.label = info.name;
    row.ran = true;
    row.time = summarize_times(ms);
    row.reference = "direct";
    row.fraction = b2 > 0.0 ? std::sqrt(d2 / b2) : 0.0;
    rows.push_back(row);
    for (const SolverIteration& it : result.history) {
      csv << info.name << "," << it.iteration << "," << it.ms << "," << it.residual << ","
          << it.unshot.x << "," << it.unshot.y << "," << it.unshot.z << "\n";
    }
    runs.push_back({info.name, result.history});
  }

  std::cout << std::left << std::setw(24) << "scene" << std::setw(30) << "method" << std::setw(12)
            << "ms"
            << "error\n";
  for (const BenchRow& r : rows) {
    std::cout << std::setw(24) << r.scene << std::setw(30) << r.label << std::setw(12)
              << format_ms(r.time.median_ms) << scientific(r.fraction) << "\n";
  }
  write_json_file(dir / "bench.json", bench_json(rows));
  write_bench_csv(dir / "bench.csv", rows);
  write_bench_svg(dir / "bench.svg", rows,
                  "x = time; y = form factors: largest relative error against the closed forms; "
                  "solvers: relative RMSE against the direct solve");
  write_convergence_svg(dir / "convergence.svg", runs);
  std::cout << "wrote " << (dir / "bench.json").string()
            << ", bench.csv, bench.svg, convergence.csv, convergence.svg\n";
  return kExitOk;
}

}  // namespace cgw::cli
