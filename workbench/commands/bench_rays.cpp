// workbench bench --family rays: primary rays through a kd-tree against Embree's BVH on the
// same triangles and the same rays, in one run: build time, rays per second with one and two
// threads, and how many pixels the two disagree on.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <iomanip>

#include "commands/bench_families.h"
#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"
#include "peers/embree_peer.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

struct RayRow {
  std::size_t triangles = 0;
  int threads = 1;
  double rays = 0;
  TimingStats ours_total;  // raycast-kdtree's run: build + trace
  double ours_build_ms = 0, ours_trace_ms = 0;
  double references_per_triangle = 0, tests_per_ray = 0, nodes_per_ray = 0;
  bool embree = false;
  double embree_build_ms = 0, embree_trace_ms = 0;
  std::uint64_t pixels_differing = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

RayRow bench_one(const Scene& scene, int threads, int repeat) {
  RayRow row;
  row.triangles = scene.polygons.size();
  row.threads = threads;
  row.rays = static_cast<double>(scene.image.width) * scene.image.height;
  const ScreenScene screen = build_screen_scene(scene);
  const VisibilityAlgorithmInfo& info = VisibilityRegistry::instance().get("raycast-kdtree");
  std::vector<double> builds, traces;
  VisibilityRun run;
  for (int k = 0; k < repeat; ++k) {
    run = run_visibility(info, {{"threads", std::to_string(threads)}}, screen, 1);
    const double build = run.frame.counters.get("kdtree/build_ms");
    builds.push_back(build);
    traces.push_back(run.time.median_ms - build);
  }
  const CounterSet& c = run.frame.counters;
  row.references_per_triangle = c.get("kdtree/references") / std::max<double>(1.0, static_cast<double>(row.triangles));
  row.tests_per_ray = c.get("visibility/tests_per_ray");
  row.nodes_per_ray = c.get("visibility/nodes_per_ray");
  row.ours_build_ms = median(builds);
  row.ours_trace_ms = median(traces);
  std::vector<double> e_builds, e_traces;
  for (int k = 0; k < repeat; ++k) {
    const auto cast = peers::embree_cast(scene, scene.image.width, scene.image.height, threads);
    if (!cast) break;
    row.embree = true;
    e_builds.push_back(cast->build_ms);
    e_traces.push_back(cast->trace_ms);
    if (k == 0) {
      for (std::size_t p = 0; p < cast->ids.size(); ++p) row.pixels_differing += cast->ids[p] != run.frame.ids[p];
    }
  }
  row.embree_build_ms = median(e_builds);
  row.embree_trace_ms = median(e_traces);
  return row;
}

double mrays(double rays, double ms) { return ms > 0 ? rays / ms / 1000.0 : 0.0; }

}  // namespace

int run_ray_bench(const Args& args, const std::vector<std::size_t>& sizes, int width, int height,
                  int repeat, const std::filesystem::path& dir) {
  if (!peers::embree_available()) {
    std::cout << "Embree was not found at build time (Debian: libembree-dev): timing raycast-kdtree alone\n";
  }
  (void)args;
  std::vector<RayRow> rows;
  for (std::size_t n : sizes) {
    TriangleSoupSpec spec;
    spec.triangles = n;
    spec.width = width;
    spec.height = height;
    spec.depth_complexity = 10.0;
    const Scene soup = make_triangle_soup(spec);
    for (int threads : {1, 2}) {
      std::cerr << "bench rays: " << soup.source << " threads=" << threads << "\n";
      rows.push_back(bench_one(soup, threads, repeat));
    }
  }
  std::cout << std::right << std::setw(9) << "triangles" << std::setw(8) << "threads"
            << std::setw(12) << "build ms" << std::setw(10) << "refs/tri" << std::setw(10) << "tests/ray"
            << std::setw(10) << "nodes/ray" << std::setw(12) << "trace ms" << std::setw(10) << "Mrays/s"
            << std::setw(14) << "embree build" << std::setw(12) << "trace ms" << std::setw(10) << "Mrays/s"
            << std::setw(10) << "ours/emb" << std::setw(12) << "px differ\n";
  nlohmann::ordered_json doc;
  doc["family"] = "rays";
  doc["width"] = width;
  doc["height"] = height;
  doc["repeat"] = repeat;
  std::ofstream csv(dir / "rays.csv");
  csv << "triangles,threads,rays,kdtree_build_ms,kdtree_trace_ms,references_per_triangle,tests_per_ray,"
         "nodes_per_ray,embree_build_ms,embree_trace_ms,pixels_differing\n";
  for (const RayRow& r : rows) {
    const double ours = mrays(r.rays, r.ours_trace_ms), theirs = mrays(r.rays, r.embree_trace_ms);
    std::cout << std::setw(9) << r.triangles << std::setw(8) << r.threads << std::setw(12)
              << format_ms(r.ours_build_ms) << std::setw(10) << format_value(std::round(r.references_per_triangle * 100) / 100)
              << std::setw(10) << format_value(std::round(r.tests_per_ray * 100) / 100) << std::setw(10)
              << format_value(std::round(r.nodes_per_ray * 100) / 100) << std::setw(12) << format_ms(r.ours_trace_ms) << std::setw(10)
              << format_value(std::round(ours * 100) / 100);
    if (r.embree) {
      std::cout << std::setw(14) << format_ms(r.embree_build_ms) << std::setw(12) << format_ms(r.embree_trace_ms)
                << std::setw(10) << format_value(std::round(theirs * 100) / 100) << std::setw(10)
                << format_value(std::round(100 * ours / theirs) / 100) << std::setw(11) << r.pixels_differing;
    }
    std::cout << "\n";
    csv << r.triangles << "," << r.threads << "," << r.rays << "," << r.ours_build_ms << "," << r.ours_trace_ms
        << "," << r.references_per_triangle << "," << r.tests_per_ray << "," << r.nodes_per_ray << "," << r.embree_build_ms << "," << r.embree_trace_ms << "," << r.pixels_differing << "\n";
    nlohmann::ordered_json j;
    j["triangles"] = r.triangles;
    j["threads"] = r.threads;
    j["rays"] = r.rays;
    j["kdtree_build_ms"] = r.ours_build_ms;
    j["kdtree_trace_ms"] = r.ours_trace_ms;
    j["references_per_triangle"] = r.references_per_triangle;
    j["tests_per_ray"] = r.tests_per_ray;
    j["nodes_per_ray"] = r.nodes_per_ray;
    if (r.embree) {
      j["embree_build_ms"] = r.embree_build_ms;
      j["embree_trace_ms"] = r.embree_trace_ms;
      j["pixels_differing"] = r.pixels_differing;
    }
    doc["rows"].push_back(j);
  }
  write_json_file(dir / "rays.json", doc);
  std::cout << "(trace: primary rays, one per pixel centre, depth complexity 10; ours = raycast-kdtree; "
               "px differ: pixels whose polygon Embree's float hits and our exact rule disagree on)\n"
            << "wrote " << (dir / "rays.json").string() << ", rays.csv\n";
  return kExitOk;
}

}  // namespace cgw::cli
