// Ray casting with a kd-tree (accel/screen_ray_caster.h): the reference's answer at every
// pixel, with far fewer ray-polygon tests. The tree is built inside the timed run (a moving
// scene rebuilds it every frame) and its build time is reported on its own.
// Depth complexity (every polygon containing the pixel centre) is not counted here: a ray stops
// at its nearest hit, which is the whole saving of the tree, so its hits are only those among
// the polygons it tested. Counting every polygon inside the run would add a pass over every
// (pixel, polygon) pair, a z-buffer's worth of work, and the bench would time that instead of
// the tree; so the info says so and run_visibility() counts coverage afterwards, untimed
// (pipeline/depth_complexity.h).
// Per-pixel counters: nodes_visited, primitives_tested and hits_among_tested, for heat maps.
// Trace: one step per ray, with the nodes it visited, the polygons it tested and its id.
#include <algorithm>
#include <string>

#include "accel/screen_ray_caster.h"
#include "common/bands.h"
#include "common/cancel.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

struct RowCounts {
  std::uint64_t nodes = 0, reads = 0, tests = 0, hits = 0;
};

class RayCastKdTree final : public VisibilityAlgorithm {
 public:
  RayCastKdTree(ScreenTreeOptions options, int threads) : options_(options), threads_(threads) {}

  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    VisibilityFrame frame(scene.width(), scene.height());
    const ScreenRayCaster caster(scene, options_);
    std::vector<std::uint32_t> nodes_image(frame.pixel_count(), 0),
        tests_image(frame.pixel_count(), 0), hits_image(frame.pixel_count(), 0);
    auto cast_rows = [&](int lo, int hi, Trace* t) {
      RowCounts n;
      std::vector<std::uint32_t> mailbox(scene.polygons.size(), 0);
      std::uint32_t ray = 0;
      for (int j = lo; j < hi; ++j) {
        throw_if_cancelled();
        for (int i = 0; i < frame.width; ++i) {
          RayWork work;
          const ScreenHit hit = caster.cast(i, j, mailbox, ++ray, work);
          const std::size_t at = frame.index(i, j);
          frame.ids[at] = hit.id;
          hits_image[at] = hit.hits;
          if (hit.id != kBackgroundId) {
            frame.depth[at] = static_cast<float>(eye_depth_to_window(scene.view, hit.eye_depth));
          }
          nodes_image[at] = work.nodes_visited;
          tests_image[at] = work.primitives_tested;
          n.nodes += work.nodes_visited, n.reads += work.references_read;
          n.tests += work.primitives_tested, n.hits += hit.hits;
          if (tracing(t)) [[unlikely]] {
            t->record({{"step", "ray"},
                       {"x", i},
                       {"y", j},
                       {"nodes", work.nodes_visited},
                       {"tested", work.primitives_tested},
                       {"id", hit.id}});
          }
        }
      }
      return n;
    };
    // A trace is one sequence of steps, so it is cast by one thread.
    const int bands = tracing(trace) ? 1 : std::clamp(threads_, 1, std::max(frame.height, 1));
    std::vector<RowCounts> counts(static_cast<std::size_t>(bands));
    run_in_bands(frame.height, bands, [&](int b, int lo, int hi) {
      counts[static_cast<std::size_t>(b)] = cast_rows(lo, hi, trace);
    });
    RowCounts total;
    for (const RowCounts& n : counts) {
      total.nodes += n.nodes, total.reads += n.reads, total.tests += n.tests, total.hits += n.hits;
    }
    const double rays = static_cast<double>(frame.pixel_count());
    const KdBuildStats& s = caster.tree().stats();
    CounterSet& c = frame.counters;
    c.set("visibility/rays", rays);
    c.set("visibility/ray_polygon_tests", static_cast<double>(total.tests));
    c.set("visibility/hits", static_cast<double>(total.hits));
    c.set("visibility/nodes_visited", static_cast<double>(total.nodes));
    c.set("visibility/nodes_per_ray", rays > 0 ? static_cast<double>(total.nodes) / rays : 0.0);
    c.set("visibility/tests_per_ray", rays > 0 ? static_cast<double>(total.tests) / rays : 0.0);
    c.set("visibility/references_read", static_cast<double>(total.reads));
    c.set("visibility/references_per_ray",
          rays > 0 ? static_cast<double>(total.reads) / rays : 0.0);
    c.set("kdtree/build_ms", caster.setup_ms());  // bounds, tree and leaf records
    c.set("kdtree/tree_build_ms", s.build_ms);
    c.set("kdtree/build_threads", s.build_threads);
    c.set("kdtree/clips", static_cast<double>(s.clips));
    c.set("kdtree/clipped_away", static_cast<double>(s.clipped_away));
    c.set("kdtree/nodes", static_cast<double>(s.nodes));
    c.set("kdtree/leaves", static_cast<double>(s.leaves));
    c.set("kdtree/empty_leaves", static_cast<double>(s.empty_leaves));
    c.set("kdtree/max_depth", s.max_depth);
    c.set("kdtree/depth_bound", s.depth_bound);
    c.set("kdtree/mean_leaf_depth", s.mean_leaf_depth);
    c.set("kdtree/mean_primitives_per_leaf", s.mean_primitives_per_leaf);
    c.set("kdtree/max_primitives_per_leaf", static_cast<double>(s.max_primitives_per_leaf));
    c.set("kdtree/references", static_cast<double>(s.references));
    c.set("visibility/memory_bytes", static_cast<double>(caster.memory_bytes()));
    frame.pixel_counters.push_back({"nodes_visited", std::move(nodes_image)});
    frame.pixel_counters.push_back({"primitives_tested", std::move(tests_image)});
    frame.pixel_counters.push_back({"hits_among_tested", std::move(hits_image)});
    return frame;
  }

 private:
  ScreenTreeOptions options_;
  int threads_;
};

}  // namespace

VisibilityAlgorithmInfo raycast_kdtree_info() {
  VisibilityAlgorithmInfo info;
  info.name = "raycast-kdtree";
  info.counts_depth_complexity = false;  // see the top of this file
  info.summary =
      "ray casting through a kd-tree (SAH or median splits, bounded height): the "
      "reference's answer with far fewer ray-polygon tests";
  info.options = {
      {"split",
       "how nodes are split: sah (surface-area heuristic) or median",
       "sah",
       {"sah", "median"}},
      {"max-depth", "height bound of the tree; 0 = 8 + 1.3 log2 N (at most 64)", "0", {}},
      {"leaf-size", "a node with this many polygons or fewer is a leaf (1..64)", "2", {}},
      {"cost",
       "chance model of the split search: projected-area (rays along z) or surface-area",
       "projected-area",
       {"projected-area", "surface-area"}},
      {"clip",
       "a polygon inside a cell: its covered pixel centres (samples) or its box (boxes)",
       "samples",
       {"samples", "boxes"}},
      {"threads", "threads casting horizontal bands of the image", "1", {"1", "2", "4", "8"}},
      {"build-threads",
       "threads building the tree (subtrees side by side)",
       "1",
       {"1", "2", "4", "8"}}};
  info.create = [](const OptionValues& options) {
    ScreenTreeOptions o;
    KdTreeOptions& tree = o.tree;
    tree.split = options.at("split") == "median" ? KdSplit::median : KdSplit::sah;
    tree.max_depth = static_cast<int>(
        whole_number_option("raycast-kdtree", options, "max-depth", 0, kMaxKdDepth));
    tree.leaf_size =
        static_cast<int>(whole_number_option("raycast-kdtree", options, "leaf-size", 1, 64));
    tree.build_threads = static_cast<int>(
        whole_number_option("raycast-kdtree", options, "build-threads", 1, kMaxKdBuildThreads));
    o.cost = parse_kd_cost(options.at("cost")).value_or(KdCost::projected_area);
    o.clip = parse_kd_clip(options.at("clip")).value_or(KdClip::samples);
    return std::make_unique<RayCastKdTree>(o, std::stoi(options.at("threads")));
  };
  return info;
}

}  // namespace cgw
