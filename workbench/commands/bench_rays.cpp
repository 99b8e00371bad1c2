// workbench bench --family rays: primary rays through a kd-tree against Embree's BVH on the
// same triangles and the same rays, in one run: build time, rays per second with one and two
// threads, and how many pixels the two disagree on. `--algo` takes raycast-kdtree variants
// (e.g. raycast-kdtree,raycast-kdtree:clip=boxes) to set build choices side by side; Embree
// runs once per size and thread count for all of them.
#include <algorithm>
#include <array>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>

#include "commands/bench_families.h"
#include "io/file_guard.h"
#include "measure/exact_hit.h"
#include "measure/triangle_soup.h"
#include "measure/visibility_experiment.h"
#include "peers/embree_peer.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

struct EmbreeTimes {
  double build_ms = 0, trace_ms = 0;
  std::vector<PolygonId> ids;
};

struct RayRow {
  std::string label;
  std::size_t triangles = 0;
  int threads = 1;
  double rays = 0;
  double ours_build_ms = 0, ours_trace_ms = 0;
  double references_per_triangle = 0, tests_per_ray = 0, reads_per_ray = 0, nodes_per_ray = 0;
  std::optional<EmbreeTimes> embree;
  std::uint64_t pixels_differing = 0;
  // The differing pixels judged in exact arithmetic (measure/exact_hit.h), by who is right
  // (ExactVerdict: ours, Embree's, neither, too close) and where the two part.
  std::array<std::array<std::uint64_t, 4>, 2> judged{};  // [Disagreement][ExactVerdict]
  double largest_edge_distance = 0.0;  // over the pixels where ours is not the exact answer
  bool was_judged = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::optional<EmbreeTimes> time_embree(const Scene& scene, int threads, int repeat) {
  std::vector<double> builds, traces;
  EmbreeTimes out;
  for (int k = 0; k < repeat; ++k) {
    auto cast = peers::embree_cast(scene, scene.image.width, scene.image.height, threads);
    if (!cast) return std::nullopt;
    builds.push_back(cast->build_ms);
    traces.push_back(cast->trace_ms);
    if (k == 0) out.ids = std::move(cast->ids);
  }
  out.build_ms = median(builds);
  out.trace_ms = median(traces);
  return out;
}

// One variant at one thread count: `threads` casts, and builds unless the variant says.
// Embree's ids, when given, are compared with those of the last timed run.
RayRow time_ours(const Scene& scene, const ScreenScene& screen, const VisibilityChoice& choice,
                 int threads, int repeat, const std::optional<EmbreeTimes>& embree) {
  RayRow row;
  row.label = choice.label;
  row.triangles = scene.polygons.size();
  row.threads = threads;
  row.rays = static_cast<double>(scene.image.width) * scene.image.height;
  OptionValues options{{"threads", std::to_string(threads)},
                       {"build-threads", std::to_string(threads)}};
  for (const auto& [name, value] : choice.options) options[name] = value;
  std::vector<double> builds, traces;
  VisibilityRun run;
  for (int k = 0; k < repeat; ++k) {
    run = run_visibility(*choice.info, options, screen, 1);
    const double build = run.frame.counters.get("kdtree/build_ms");
    builds.push_back(build);
    traces.push_back(run.time.median_ms - build);
  }
  const CounterSet& c = run.frame.counters;
  row.references_per_triangle =
      c.get("kdtree/references") / std::max(1.0, static_cast<double>(row.triangles));
  row.tests_per_ray = c.get("visibility/tests_per_ray");
  row.reads_per_ray = c.get("visibility/references_per_ray");
  row.nodes_per_ray = c.get("visibility/nodes_per_ray");
  row.ours_build_ms = median(builds);
  row.ours_trace_ms = median(traces);
  if (embree) {
    std::vector<PixelAnswers> differing;
    for (std::size_t p = 0; p < embree->ids.size(); ++p) {
      if (embree->ids[p] == run.frame.ids[p]) continue;
      const int i = static_cast<int>(p % static_cast<std::size_t>(scene.image.width));
      const int j = static_cast<int>(p / static_cast<std::size_t>(scene.image.width));
      differing.push_back({i, j, run.frame.ids[p], embree->ids[p]});
    }
    row.pixels_differing = differing.size();
    row.embree = EmbreeTimes{embree->build_ms, embree->trace_ms, {}};
    if (threads == 1) {  // the ids do not depend on the threads
      for (const Judgement& g : judge_pixels(screen, differing)) {
        ++row.judged[static_cast<std::size_t>(g.kind)][static_cast<std::size_t>(g.verdict)];
        if (g.verdict != ExactVerdict::first_right) {
          row.largest_edge_distance = std::max(row.largest_edge_distance, g.edge_distance);
        }
      }
      row.was_judged = true;
    }
  }
  return row;
}

double mrays(double rays, double ms) { return ms > 0 ? rays / ms / 1000.0 : 0.0; }
std::string two_places(double v) { return format_value(std::round(v * 100) / 100); }

void print_rows(const std::vector<RayRow>& rows) {
  std::size_t label_width = 8;
  for (const RayRow& r : rows) label_width = std::max(label_width, r.label.size() + 2);
  std::cout << std::left << std::setw(static_cast<int>(label_width)) << "variant" << std::right
            << std::setw(9) << "triangles" << std::setw(8) << "threads" << std::setw(11)
            << "build ms" << std::setw(9) << "refs/tri" << std::setw(10) << "reads/ray"
            << std::setw(10) << "tests/ray" << std::setw(10) << "nodes/ray" << std::setw(10)
            << "trace ms" << std::setw(9) << "Mrays/s" << std::setw(13) << "embree build"
            << std::setw(10) << "trace ms" << std::setw(9) << "Mrays/s" << std::setw(10)
            << "ours/emb" << std::setw(11) << "px differ"
            << "\n";
  for (const RayRow& r : rows) {
    const double ours = mrays(r.rays, r.ours_trace_ms);
    std::cout << std::left << std::setw(static_cast<int>(label_width)) << r.label << std::right
              << std::setw(9) << r.triangles << std::setw(8) << r.threads << std::setw(11)
              << format_ms(r.ours_build_ms) << std::setw(9) << two_places(r.references_per_triangle)
              << std::setw(10) << two_places(r.reads_per_ray) << std::setw(10)
              << two_places(r.tests_per_ray) << std::setw(10) << two_places(r.nodes_per_ray)
              << std::setw(10) << format_ms(r.ours_trace_ms) << std::setw(9) << two_places(ours);
    if (r.embree) {
      const double theirs = mrays(r.rays, r.embree->trace_ms);
      std::cout << std::setw(13) << format_ms(r.embree->build_ms) << std::setw(10)
                << format_ms(r.embree->trace_ms) << std::setw(9) << two_places(theirs)
                << std::setw(10) << two_places(ours / theirs) << std::setw(11)
                << r.pixels_differing;
    }
    std::cout << "\n";
  }
  std::cout << "\ndiffering pixels judged in exact arithmetic (ours | Embree's | neither | too "
               "close to call):\n";
  for (const RayRow& r : rows) {
    if (!r.was_judged) continue;
    std::cout << std::left << std::setw(static_cast<int>(label_width)) << r.label << std::right
              << std::setw(9) << r.triangles << std::setw(11) << r.pixels_differing;
    for (const char* kind : {"  coverage:", "  depth:"}) {
      const auto& v = r.judged[std::string_view(kind) == "  coverage:" ? 0 : 1];
      std::cout << kind << " " << v[0] << " | " << v[1] << " | " << v[2] << " | " << v[3];
    }
    std::cout << "  (where ours is not exact, within " << r.largest_edge_distance
              << " px of an edge)";
    std::cout << "\n";
  }
}

}  // namespace

int run_ray_bench(const Args& args, const std::vector<std::size_t>& sizes, int width, int height,
                  int repeat, const std::filesystem::path& dir) {
  if (!peers::embree_available()) {
    std::cout << "Embree was not found at build time (Debian: libembree-dev): timing "
                 "raycast-kdtree alone\n";
  }
  const std::vector<VisibilityChoice> choices =
      parse_visibility_choices(args.get("algo").value_or("raycast-kdtree"));
  for (const VisibilityChoice& c : choices) {
    if (c.info->name != "raycast-kdtree") {
      throw UsageError("bench --family rays: --algo takes raycast-kdtree variants, not " + c.label);
    }
  }
  std::vector<RayRow> rows;
  for (std::size_t n : sizes) {
    TriangleSoupSpec spec;
    spec.triangles = n;
    spec.width = width;
    spec.height = height;
    spec.depth_complexity = 10.0;
    const Scene soup = make_triangle_soup(spec);
    const ScreenScene screen = build_screen_scene(soup);
    for (int threads : {1, 2}) {
      std::cerr << "bench rays: " << soup.source << " threads=" << threads << "\n";
      const std::optional<EmbreeTimes> embree = time_embree(soup, threads, repeat);
      for (const VisibilityChoice& choice : choices) {
        rows.push_back(time_ours(soup, screen, choice, threads, repeat, embree));
      }
    }
  }
  print_rows(rows);
  nlohmann::ordered_json doc;
  doc["family"] = "rays";
  doc["width"] = width;
  doc["height"] = height;
  doc["repeat"] = repeat;
  std::ofstream csv = open_output_file(dir / "rays.csv");
  csv << "variant,triangles,threads,rays,kdtree_build_ms,kdtree_trace_ms,references_per_triangle,"
         "references_per_ray,"
         "tests_per_ray,nodes_per_ray,embree_build_ms,embree_trace_ms,pixels_differing\n";
  for (const RayRow& r : rows) {
    csv << r.label << "," << r.triangles << "," << r.threads << "," << r.rays << ","
        << r.ours_build_ms << "," << r.ours_trace_ms << "," << r.references_per_triangle << ","
        << r.reads_per_ray << "," << r.tests_per_ray << "," << r.nodes_per_ray << ","
        << (r.embree ? r.embree->build_ms : 0.0) << "," << (r.embree ? r.embree->trace_ms : 0.0)
        << "," << r.pixels_differing << "\n";
    nlohmann::ordered_json j;
    j["variant"] = r.label;
    j["triangles"] = r.triangles;
    j["threads"] = r.threads;
    j["rays"] = r.rays;
    j["kdtree_build_ms"] = r.ours_build_ms;
    j["kdtree_trace_ms"] = r.ours_trace_ms;
    j["references_per_triangle"] = r.references_per_triangle;
    j["references_per_ray"] = r.reads_per_ray;
    j["tests_per_ray"] = r.tests_per_ray;
    j["nodes_per_ray"] = r.nodes_per_ray;
    if (r.embree) {
      j["embree_build_ms"] = r.embree->build_ms;
      j["embree_trace_ms"] = r.embree->trace_ms;
      j["pixels_differing"] = r.pixels_differing;
      if (r.was_judged) {
        for (std::size_t kind = 0; kind < 2; ++kind) {
          nlohmann::ordered_json v;
          v["ours_right"] = r.judged[kind][0];
          v["embree_right"] = r.judged[kind][1];
          v["neither_right"] = r.judged[kind][2];
          v["too_close"] = r.judged[kind][3];
          j["exact_judgement"][kind == 0 ? "coverage" : "depth"] = v;
        }
        j["exact_judgement"]["largest_edge_distance_px"] = r.largest_edge_distance;
      }
    }
    doc["rows"].push_back(j);
  }
  write_json_file(dir / "rays.json", doc);
  std::cout
      << "(trace: primary rays, one per pixel centre, depth complexity 10; medians of " << repeat
      << "; threads: casting and building; reads: leaf records looked at, tests: exact tests; "
         "px differ: pixels whose polygon Embree's float hits and our exact rule disagree on)\n"
      << "wrote " << (dir / "rays.json").string() << ", rays.csv\n";
  return kExitOk;
}

}  // namespace cgw::cli
