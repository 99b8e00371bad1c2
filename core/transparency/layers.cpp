#include "transparency/layers.h"

#include <algorithm>
#include <limits>

#include "pipeline/ray_depth.h"
#include "visibility/painter_log.h"

namespace cgw {

namespace {
struct Fragment {
  double depth = 0.0;
  PolygonId id = kBackgroundId;
};
// Front first; an exact tie in depth goes to the lower id (the reference's rule, depth_wins).
bool in_front(const Fragment& a, const Fragment& b) {
  return depth_wins(a.depth, a.id, b.depth, b.id);
}

// fn(pixel, fragment) for every pixel centre each polygon covers, polygons in `order`, but those
// alpha testing discards (counted).
template <typename Fn>
void for_each_fragment(const ScreenScene& screen, const std::vector<std::size_t>& order,
                       const FragmentTest& keep, LayerCounts& counts, Fn&& fn) {
  for (std::size_t p : order) {
    const ScreenPolygon& poly = screen.polygons[p];
    for (int j = poly.row_begin; j < poly.row_end; ++j) {
      for (int i = poly.col_begin; i < poly.col_end; ++i) {
        if (!covers_sample(poly.edges, i, j)) continue;
        if (keep && !keep(poly.id, i, j)) {
          ++counts.fragments_cut;
          continue;
        }
        fn(std::size_t(j) * std::size_t(screen.width()) + std::size_t(i),
           Fragment{ray_depth(poly, sample_ray(screen.view, i, j)), poly.id});
      }
    }
  }
}

std::vector<std::size_t> id_order(const ScreenScene& screen) {
  std::vector<std::size_t> order(screen.polygons.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  return order;
}

// Each pixel's lists, front to back, cut at the first opaque surface and at max_layers.
Layers from_lists(const ScreenScene& screen, std::vector<std::vector<PolygonId>>& lists,
                  int max_layers, const std::function<bool(PolygonId)>& opaque,
                  LayerCounts counts) {
  Layers out;
  out.counts = counts;
  out.per_pixel.assign(lists.size(), 0);
  for (std::size_t k = 0; k < lists.size(); ++k) {
    std::vector<PolygonId>& list = lists[k];
    const auto first_opaque = std::find_if(list.begin(), list.end(), opaque);
    if (first_opaque != list.end()) list.erase(first_opaque + 1, list.end());
    if (list.size() > std::size_t(max_layers)) {
      list.resize(std::size_t(max_layers));
      ++out.counts.pixels_truncated;
    }
    out.per_pixel[k] = std::uint32_t(list.size());
    out.counts.max_layers_seen = std::max(out.counts.max_layers_seen, out.per_pixel[k]);
    while (out.frames.size() < list.size())
      out.frames.emplace_back(screen.width(), screen.height());
    for (std::size_t l = 0; l < list.size(); ++l) out.frames[l].ids[k] = list[l];
  }
  return out;
}

Layers a_buffer(const ScreenScene& screen, int max_layers,
                const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep) {
  std::vector<std::vector<Fragment>> fragments(std::size_t(screen.width()) *
                                               std::size_t(screen.height()));
  LayerCounts counts;
  for_each_fragment(screen, id_order(screen), keep, counts, [&](std::size_t k, const Fragment& f) {
    fragments[k].push_back(f);
    ++counts.fragments;
  });
  std::vector<std::vector<PolygonId>> lists(fragments.size());
  for (std::size_t k = 0; k < fragments.size(); ++k) {
    std::sort(fragments[k].begin(), fragments[k].end(), in_front);
    counts.fragments_sorted += fragments[k].size() > 1 ? fragments[k].size() : 0;
    for (const Fragment& f : fragments[k]) lists[k].push_back(f.id);
  }
  return from_lists(screen, lists, max_layers, opaque, counts);
}

// Pass L keeps, at each pixel still open, the nearest fragment behind pass L-1's.
Layers depth_peeling(const ScreenScene& screen, int max_passes,
                     const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep) {
  const std::size_t n = std::size_t(screen.width()) * std::size_t(screen.height());
  std::vector<Fragment> last(n, Fragment{-std::numeric_limits<double>::infinity(), kBackgroundId});
  std::vector<std::uint8_t> open(n, 1);
  std::vector<std::vector<PolygonId>> lists(n);
  LayerCounts counts;
  const std::vector<std::size_t> order = id_order(screen);
  for (int pass = 0; pass < max_passes + 1; ++pass) {
    // One pass more than kept tells which pixels had more layers than max_passes.
    std::vector<Fragment> nearest(n,
                                  Fragment{std::numeric_limits<double>::infinity(), kBackgroundId});
    for_each_fragment(screen, order, keep, counts, [&](std::size_t k, const Fragment& f) {
      ++counts.fragments;
      if (!open[k] || !in_front(last[k], f)) return;  // not behind the last layer peeled
      if (nearest[k].id == kBackgroundId || in_front(f, nearest[k])) nearest[k] = f;
    });
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
      if (!open[k] || nearest[k].id == kBackgroundId) {
        open[k] = 0;
        continue;
      }
      any = true;
      lists[k].push_back(nearest[k].id);
      last[k] = nearest[k];
      if (opaque(nearest[k].id)) open[k] = 0;
    }
    if (!any) break;
    if (pass < max_passes) ++counts.peeling_passes;
  }
  return from_lists(screen, lists, max_passes, opaque, counts);
}

// Writes in painting order are back to front; the lists are front to back.
Layers painted(const ScreenScene& screen, const std::vector<PaintWrite>& writes, int max_layers,
               const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep,
               LayerCounts counts) {
  std::vector<std::vector<PolygonId>> lists(std::size_t(screen.width()) *
                                            std::size_t(screen.height()));
  const std::size_t w = std::size_t(screen.width());
  for (const PaintWrite& write : writes) {
    if (keep && !keep(write.id, int(write.pixel % w), int(write.pixel / w))) {
      ++counts.fragments_cut;
      continue;
    }
    lists[write.pixel].push_back(write.id);
    ++counts.fragments;
  }
  for (std::vector<PolygonId>& list : lists) std::reverse(list.begin(), list.end());
  return from_lists(screen, lists, max_layers, opaque, counts);
}

Layers depth_sorted(const ScreenScene& screen, int max_layers,
                    const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep) {
  std::vector<std::size_t> order = id_order(screen);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const ScreenPolygon& pa = screen.polygons[a];
    const ScreenPolygon& pb = screen.polygons[b];
    return pa.z_max != pb.z_max ? pa.z_max > pb.z_max : pa.id < pb.id;  // farthest first
  });
  std::vector<PaintWrite> writes;
  LayerCounts counts;
  for_each_fragment(screen, order, keep, counts, [&](std::size_t k, const Fragment& f) {
    writes.push_back({std::uint32_t(k), f.id});
  });
  return painted(screen, writes, max_layers, opaque, {}, counts);
}
}  // namespace

Layers collect_layers(const ScreenScene& screen, LayerOrder order, int max_layers,
                      const std::function<bool(PolygonId)>& opaque, const FragmentTest& keep) {
  max_layers = std::clamp(max_layers, 1, kMaxTransparentLayers);
  switch (order) {
    case LayerOrder::a_buffer:
      return a_buffer(screen, max_layers, opaque, keep);
    case LayerOrder::depth_peeling:
      return depth_peeling(screen, max_layers, opaque, keep);
    // The painter paints whole pieces; the cut-away fragments are left out of its writes.
    case LayerOrder::painter:
      return painted(screen, paint_with_log(screen).writes, max_layers, opaque, keep, {});
    case LayerOrder::depth_sorted:
      return depth_sorted(screen, max_layers, opaque, keep);
  }
  return {};
}

}  // namespace cgw
