// Warnock's area subdivision (区域子分算法): split the window until it is simple enough.
//  1. The first window is the whole image; the polygons to consider are all of them.
//  2. Classify each polygon still relevant to the window: disjoint (分离), contained (包含),
//     intersecting (相交) or surrounding (包围), on the window's samples (warnock_classify.h).
//     Disjoint polygons are dropped for this window and all windows inside it.
//  3. Is the window simple enough?
//     a. no polygon left                               -> background ("empty");
//     b. one polygon, contained or intersecting        -> paint the samples it covers ("single");
//     c. the window is one pixel                       -> the polygon nearest at the pixel
//        centre, ties to the lower id ("pixel");
//     d. a surrounding polygon wins the depth test against every other relevant polygon at
//        every sample of the window                    -> paint the whole window ("surrounder").
//  4. Otherwise split it into four quadrants (two for a window one pixel wide or high) and go
//     to 2 with each, passing down the polygons that are not disjoint.
// Depth decisions are the reference's at every pixel centre: DepthPlane::at_pixel_centre in
// double, and where two depths might tie the reference's own ray expression, ties to the lower
// id (warnock_depth.h). The shortcuts of 3b and 3d are taken only where they provably give the
// same answer at every sample; otherwise the window is subdivided, which is always safe.
// Limits: --warnock-max-depth (past it a window is decided pixel by pixel, "depth_limit") and
// --warnock-max-windows (past it the run stops with an AlgorithmError).
// Trace: one "window" step per window, in the order visited (parent before its quadrants):
// its rectangle, level, rule, the polygon it was painted with (0 if none) and its relevant
// polygons with their relations (the list cut at kTracePolygonsPerEvent).
#include <algorithm>
#include <deque>
#include <limits>
#include <string>

#include "common/cancel.h"
#include "visibility/registry.h"
#include "visibility/warnock_classify.h"
#include "visibility/warnock_depth.h"

namespace cgw {
namespace {

using warnock::Relation;
using warnock::Window;

constexpr const char* kMaxDepthOption = "warnock-max-depth";
constexpr const char* kMaxWindowsOption = "warnock-max-windows";
// 8192 (the largest image side a scene may ask for) halves to one pixel in 13 splits; one more
// level of headroom costs nothing, since 1-pixel windows stop anyway.
constexpr int kDefaultMaxDepth = 14;
constexpr const char* kAutoWindows = "auto";
// Every split of a window bigger than one pixel has at least two non-empty parts and there are
// at most `pixels` leaves, so a run visits at most 2 * pixels - 1 windows: "auto" can never stop
// a run; a number budgets the subdivision (for experiments).
constexpr std::uint64_t kAutoWindowsPerPixel = 2;
// Bounds the polygon list of one trace event.
constexpr std::size_t kTracePolygonsPerEvent = 16;

struct WarnockOptions {
  int max_depth = kDefaultMaxDepth;
  std::uint64_t max_windows = 0;  // 0: auto
};

std::uint64_t parse_count(const OptionValues& values, const std::string& name) {
  return static_cast<std::uint64_t>(
      whole_number_option("warnock", values, name, 0, std::numeric_limits<std::int64_t>::max()));
}

WarnockOptions parse_options(const OptionValues& values) {
  WarnockOptions o;
  const std::uint64_t depth = parse_count(values, kMaxDepthOption);
  // Deeper than this is never reached (a side of 2^63 pixels); clamp to keep it an int.
  o.max_depth = static_cast<int>(std::min<std::uint64_t>(depth, 63));
  if (values.at(kMaxWindowsOption) != kAutoWindows) {
    o.max_windows = parse_count(values, kMaxWindowsOption);
    if (o.max_windows == 0) {
      throw UsageError(std::string("--") + kMaxWindowsOption + " 0: at least 1 window is needed");
    }
  }
  return o;
}

// The rule that decided a window; names are those of the trace and the counters.
enum class Rule { empty, single, surrounder, pixel, depth_limit, subdivide };
constexpr std::size_t kRuleCount = 6;

const char* trace_name(Rule r) {
  constexpr const char* kNames[kRuleCount] = {"empty", "single",      "surrounder",
                                              "pixel", "depth_limit", "subdivide"};
  return kNames[static_cast<std::size_t>(r)];
}
const char* counter_name(Rule r) {
  constexpr const char* kNames[kRuleCount] = {"empty", "single_polygon", "surrounder_in_front",
                                              "pixel", "depth_limit",    "subdivided"};
  return kNames[static_cast<std::size_t>(r)];
}

// A polygon still relevant to a window, with its relation to it.
struct Entry {
  std::uint32_t index;  // into ScreenScene::polygons
  Relation relation;
};

// One run: the frame being painted, the per-level polygon lists and the counts.
class Subdivision {
 public:
  Subdivision(const ScreenScene& scene, const WarnockOptions& options, Trace* trace)
      : scene_(scene), options_(options), trace_(trace), frame_(scene.width(), scene.height()) {
    const std::uint64_t pixels = frame_.pixel_count();
    max_windows_ = options.max_windows != 0 ? options.max_windows : kAutoWindowsPerPixel * pixels;
    for (const ScreenPolygon& p : scene.polygons) {
      bounds_.push_back(warnock::sample_bounds(p, scene.width(), scene.height()));
    }
  }

  VisibilityFrame run() {
    std::vector<Entry> all;
    for (std::size_t k = 0; k < scene_.polygons.size(); ++k) {
      // "intersecting" = not known yet: the root classifies everything.
      all.push_back({static_cast<std::uint32_t>(k), Relation::intersecting});
    }
    if (frame_.width > 0 && frame_.height > 0) visit({0, 0, frame_.width, frame_.height}, 0, all);
    publish_counters();
    return std::move(frame_);
  }

 private:
  const ScreenPolygon& polygon(const Entry& e) const { return scene_.polygons[e.index]; }

  void visit(const Window& w, int level, const std::vector<Entry>& parent) {
    throw_if_cancelled();
    count_window(level);
    std::vector<Entry>& list = list_for(level);
    classify_all(w, parent, list);

    Rule rule = Rule::subdivide;
    const Entry* front = nullptr;
    if (list.empty()) {
      rule = Rule::empty;
    } else if (list.size() == 1 && list[0].relation != Relation::surrounding) {
      rule = Rule::single;
    } else if (w.is_pixel()) {
      rule = Rule::pixel;
    } else if ((front = front_surrounder(w, list)) != nullptr) {
      rule = Rule::surrounder;
    } else if (level >= options_.max_depth) {
      rule = Rule::depth_limit;
    }
    ++windows_by_rule_[static_cast<std::size_t>(rule)];
    if (rule != Rule::subdivide) pixels_by_rule_[static_cast<std::size_t>(rule)] += w.pixel_count();
    if (rule == Rule::surrounder) hidden_by_surrounder_ += list.size() - 1;
    if (tracing(trace_)) [[unlikely]] {
      const Entry* painter = rule == Rule::single ? &list[0] : front;
      record(w, level, rule, list, painter != nullptr ? polygon(*painter).id : kBackgroundId);
    }

    switch (rule) {
      case Rule::empty:
        return;  // the frame starts as background
      case Rule::single:
        paint_covered(w, list[0]);
        return;
      case Rule::surrounder:
        paint_surrounder(w, *front, list);
        return;
      case Rule::pixel:
        ++leaf_pixels_;
        decide_pixel(w.x0, w.y0, list);
        return;
      case Rule::depth_limit:
        for (int j = w.y0; j < w.y1; ++j)
          for (int i = w.x0; i < w.x1; ++i) decide_pixel(i, j, list);
        return;
      case Rule::subdivide:
        break;
    }
    // Quadrants, top-left first; a side of 1 is not split, so no quadrant is empty.
    const int xm = w.x0 + w.width() / 2, ym = w.y0 + w.height() / 2;
    const int xs[3] = {w.x0, w.width() > 1 ? xm : w.x1, w.x1};
    const int ys[3] = {w.y0, w.height() > 1 ? ym : w.y1, w.y1};
    for (int b = 0; b < 2; ++b) {
      for (int a = 0; a < 2; ++a) {
        const Window q{xs[a], ys[b], xs[a + 1], ys[b + 1]};
        // `list` stays valid: children write only to deeper levels' lists.
        if (q.width() > 0 && q.height() > 0) visit(q, level + 1, list_for(level));
      }
    }
  }

  void count_window(int level) {
    if (++windows_ > max_windows_) {
      throw AlgorithmError("warnock: the subdivision needs more than " +
                           std::to_string(max_windows_) + " windows, the limit set by --" +
                           kMaxWindowsOption + " (" + kAutoWindows + " = " +
                           std::to_string(kAutoWindowsPerPixel) + " x pixels); raise it");
    }
    const auto l = static_cast<std::size_t>(level);
    if (windows_per_level_.size() <= l) windows_per_level_.resize(l + 1, 0);
    ++windows_per_level_[l];
  }

  std::vector<Entry>& list_for(int level) {
    const auto l = static_cast<std::size_t>(level);
    if (lists_.size() <= l) lists_.resize(l + 1);
    return lists_[l];
  }

  // Step 2. A polygon surrounding the parent surrounds every part of it; one disjoint from the
  // parent was not passed down.
  void classify_all(const Window& w, const std::vector<Entry>& parent, std::vector<Entry>& out) {
    out.clear();
    for (const Entry& e : parent) {
      const Relation r = e.relation == Relation::surrounding
                             ? Relation::surrounding
                             : warnock::classify(polygon(e), bounds_[e.index], w);
      ++classified_[static_cast<std::size_t>(r)];
      if (r != Relation::disjoint) out.push_back({e.index, r});
    }
  }

  // Step 3d. Only the surrounder with the nearest farthest corner can be in front of all the
  // others (one in front of it would be nearer at every corner); then check it against each.
  const Entry* front_surrounder(const Window& w, const std::vector<Entry>& list) {
    const Entry* best = nullptr;
    double best_far = 0.0;
    for (const Entry& e : list) {
      if (e.relation != Relation::surrounding) continue;
      const DepthPlane& d = polygon(e).depth;
      const double far =
          std::max({d.at_pixel_centre(w.x0, w.y0), d.at_pixel_centre(w.x1 - 1, w.y0),
                    d.at_pixel_centre(w.x0, w.y1 - 1), d.at_pixel_centre(w.x1 - 1, w.y1 - 1)});
      if (best != nullptr) ++depth_comparisons_;
      if (best == nullptr || depth_wins(far, polygon(e).id, best_far, polygon(*best).id)) {
        best = &e;
        best_far = far;
      }
    }
    if (best == nullptr) return nullptr;
    for (const Entry& e : list) {
      if (&e == best) continue;
      if (!warnock::in_front_everywhere(polygon(*best), polygon(e), w, depth_comparisons_)) {
        return nullptr;
      }
    }
    return best;
  }

  void paint(int i, int j, const ScreenPolygon& p) {
    const std::size_t at = frame_.index(i, j);
    frame_.ids[at] = p.id;
    frame_.depth[at] = static_cast<float>(p.depth.at_pixel_centre(i, j));
  }

  // Calls f(i, j) for each sample of window w that polygon e covers, row by row in spans.
  template <typename F>
  void for_covered(const Window& w, const Entry& e, F&& f) {
    const ScreenPolygon& p = polygon(e);
    const warnock::SampleBounds& b = bounds_[e.index];
    for (int j = std::max(w.y0, b.row_begin); j < std::min(w.y1, b.row_end); ++j) {
      spans_.clear();
      covered_spans(p.edges, j, frame_.width, spans_, scratch_);
      for (const PixelSpan& s : spans_) {
        for (int i = std::max(s.begin, w.x0); i < std::min(s.end, w.x1); ++i) f(i, j);
      }
    }
  }

  void paint_covered(const Window& w, const Entry& e) {
    for_covered(w, e, [&](int i, int j) {
      paint(i, j, polygon(e));
      ++frame_.depth_complexity[frame_.index(i, j)];
    });
  }

  // Depth complexity keeps zbuffer's meaning (polygons whose area contains the sample), so the
  // hidden polygons are still counted here even though they cannot win.
  void paint_surrounder(const Window& w, const Entry& front, const std::vector<Entry>& list) {
    std::uint32_t surrounders = 0;
    for (const Entry& e : list) surrounders += e.relation == Relation::surrounding;
    for (int j = w.y0; j < w.y1; ++j) {
      for (int i = w.x0; i < w.x1; ++i) {
        paint(i, j, polygon(front));
        frame_.depth_complexity[frame_.index(i, j)] += surrounders;
      }
    }
    for (const Entry& e : list) {
      if (e.relation == Relation::surrounding) continue;
      for_covered(w, e, [&](int i, int j) { ++frame_.depth_complexity[frame_.index(i, j)]; });
    }
  }

  // Step 3c: the pixel centre decides, as the reference does.
  void decide_pixel(int i, int j, const std::vector<Entry>& list) {
    const ScreenPolygon* best = nullptr;
    double best_z = 0.0;
    std::uint32_t covering = 0;
    for (const Entry& e : list) {
      const ScreenPolygon& p = polygon(e);
      if (e.relation != Relation::surrounding) {
        ++sample_tests_;
        if (!covers_sample(p.edges, i, j)) continue;
      }
      ++covering;
      const double z = p.depth.at_pixel_centre(i, j);
      if (best != nullptr) ++depth_comparisons_;
      if (best == nullptr ||
          warnock::wins_at_sample(scene_, p, z, *best, best_z, i, j, reference_decisions_)) {
        best = &p;
        best_z = z;
      }
    }
    frame_.depth_complexity[frame_.index(i, j)] = covering;
    if (best != nullptr) paint(i, j, *best);
  }

  // `painter`: the polygon a "single" or "surrounder" window was painted with, else 0.
  void record(const Window& w, int level, Rule rule, const std::vector<Entry>& list,
              PolygonId painter) {
    nlohmann::ordered_json polygons = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < list.size() && k < kTracePolygonsPerEvent; ++k) {
      polygons.push_back({{"id", polygon(list[k]).id},
                          {"class", std::string(warnock::to_string(list[k].relation))}});
    }
    trace_->record({{"step", "window"},
                    {"x0", w.x0},
                    {"y0", w.y0},
                    {"x1", w.x1},
                    {"y1", w.y1},
                    {"level", level},
                    {"rule", trace_name(rule)},
                    {"id", painter},
                    {"relevant", list.size()},
                    {"polygons", std::move(polygons)}});
  }

  // The order is the display order (the contact sheet shows the first few): how much
  // subdivision, then which rule decided how much, then the detail.
  void publish_counters() {
    CounterSet& c = frame_.counters;
    const auto set = [&c](const std::string& name, std::uint64_t v) {
      c.set("visibility/" + name, static_cast<double>(v));
    };
    set("windows", windows_);
    set("max_depth", windows_per_level_.empty() ? 0 : windows_per_level_.size() - 1);
    for (Rule rule : {Rule::surrounder, Rule::single, Rule::empty, Rule::pixel, Rule::depth_limit,
                      Rule::subdivide}) {
      set(std::string("windows_by_rule/") + counter_name(rule),
          windows_by_rule_[static_cast<std::size_t>(rule)]);
    }
    for (Rule rule :
         {Rule::surrounder, Rule::single, Rule::empty, Rule::pixel, Rule::depth_limit}) {
      set(std::string("pixels_by_rule/") + counter_name(rule),
          pixels_by_rule_[static_cast<std::size_t>(rule)]);
    }
    set("leaf_pixels", leaf_pixels_);
    for (Relation r :
         {Relation::disjoint, Relation::contained, Relation::intersecting, Relation::surrounding}) {
      set("classified_" + std::string(warnock::to_string(r)),
          classified_[static_cast<std::size_t>(r)]);
    }
    set("hidden_by_surrounder", hidden_by_surrounder_);
    set("depth_comparisons", depth_comparisons_);
    set("sample_tests", sample_tests_);
    set("reference_tie_breaks", reference_decisions_);
    for (std::size_t l = 0; l < windows_per_level_.size(); ++l) {
      set("windows/level_" + std::to_string(l), windows_per_level_[l]);
    }
  }

  const ScreenScene& scene_;
  const WarnockOptions options_;
  Trace* trace_;
  VisibilityFrame frame_;
  std::uint64_t max_windows_ = 0;
  std::vector<warnock::SampleBounds> bounds_;  // per polygon, by index
  // The relevant polygons of the window being visited at each level. A deque, so that growing
  // it for a deeper level keeps the lists of the levels above (still being iterated) in place.
  std::deque<std::vector<Entry>> lists_;
  std::vector<PixelSpan> spans_;
  std::vector<std::int64_t> scratch_;

  std::uint64_t windows_ = 0, leaf_pixels_ = 0, depth_comparisons_ = 0, sample_tests_ = 0;
  std::uint64_t reference_decisions_ = 0;   // possible ties at a pixel handed to the reference
  std::uint64_t hidden_by_surrounder_ = 0;  // (window, polygon) pairs the surrounder hid at once
  std::vector<std::uint64_t> windows_per_level_;
  std::uint64_t classified_[4] = {};
  std::uint64_t windows_by_rule_[kRuleCount] = {};
  std::uint64_t pixels_by_rule_[kRuleCount] = {};
};

class Warnock final : public VisibilityAlgorithm {
 public:
  explicit Warnock(const WarnockOptions& options) : options_(options) {}
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    return Subdivision(scene, options_, trace).run();
  }

 private:
  WarnockOptions options_;
};

}  // namespace

VisibilityAlgorithmInfo warnock_info() {
  return {
      .name = "warnock",
      .summary =
          "Warnock area subdivision: quadrants until a window is empty, has one polygon, or a "
          "surrounding polygon in front of all; a pixel's centre decides the rest",
      .options =
          {{kMaxDepthOption,
            "deepest subdivision level (0 = the image); a larger window still undecided there is "
            "decided pixel by pixel",
            std::to_string(kDefaultMaxDepth),
            {}},
           {kMaxWindowsOption,
            "most windows one run may visit before it stops with an error; auto = 2 x pixels, "
            "more than a run can ever need",
            kAutoWindows,
            {}}},
      .create = [](const OptionValues& values) {
        return std::make_unique<Warnock>(parse_options(values));
      }};
}

}  // namespace cgw
