// Painter's algorithm: the depth sort of Newell, Newell and Sancha (1972), in the steps of the
// course notes (整体排序 — 画家算法, 建立深度优先级表):
//  1. Put all polygons in a list L, pre-sorted by depth: farthest first (the largest z_max in
//     window depth, where larger is farther; ties by id).
//  2. Take P, the head of L. For each Q in L−{P} whose depth range overlaps P's
//     (z_max(Q) > z_min(P)), run the tests in order, stopping at the first that passes
//     (painter_order.h): (a) the projected extents do not overlap; (b) P lies wholly behind
//     Q's plane; (c) Q lies wholly in front of P's plane; (d) the projections do not overlap, or
//     where they do, P is behind Q. If every Q passes, draw P — write its id into every sample
//     it covers, with no depth test: painting over — and remove it from L. If some Q fails,
//     swap: Q moves before P and becomes the new P.
//  3. A pair swapped a second time is a cycle (or interpenetration). Newell's mark: the chain
//     of swaps since the last draw (chain_) holds the pieces that were moved to the head on the
//     way to P, each of which must be drawn before the one it displaced. When the Q that P
//     fails against is on it, moving Q again would undo an earlier swap: the chain from Q to P
//     is a cycle, and no order of its members can be right. `--painter-cycles split` (the
//     default) splits P by Q's plane and puts both pieces back into L in P's place;
//     `--painter-cycles error` stops with an AlgorithmError naming P and Q.
//
// Exactness. Pieces are sets of their polygon's samples (painter_piece.h), and test (d) and
// the plane cuts compare depths at the pixel centre exactly as the reference does (ties to the
// lower id), so the painted image equals raycast's on every scene, not only on tidy ones.
// Splitting P by Q's plane can leave P wholly on one side (a cycle of three or more polygons
// whose planes do not cut each other): then another pair of the cycle is split, and when no
// plane cuts any member, the largest member is cut in half on screen. Every split divides a
// piece into two non-empty sets of samples, so the sort always ends; `--painter-max-splits`
// bounds the work explicitly. (Only where depth is undefined — a plane that is not a number,
// which the scene loader never lets through — can nothing be split; P is then drawn as it is
// and counted in visibility/forced_draws.)
//
// Trace: "compare" (p, q, settled_by, p_piece, q_piece), "swap" (p, q), "cycle" (p, q, ids on
// the chain), "split" (p, by, pieces, piece, into: the new piece numbers; line: where the cut
// crosses the piece split, outlines: the two new pieces', in window pixels), "draw" (id, piece),
// and finally "order" (the ids in drawing order). Piece 0 is a whole polygon.
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <list>
#include <memory>
#include <string>

#include "common/cancel.h"
#include "common/progress.h"
#include "visibility/painter_log.h"
#include "visibility/painter_order.h"
#include "visibility/painter_tiles.h"
#include "visibility/registry.h"

namespace cgw {
namespace {

using painter::Cut;
using painter::Piece;
using painter::SampleWalker;
using painter::Settled;

enum class CycleMode { split, error };

CycleMode parse_cycle_mode(const std::string& name) {
  if (name == "split") return CycleMode::split;
  if (name == "error") return CycleMode::error;
  throw UsageError("painter-cycles: unknown mode '" + name + "'; valid: split, error");
}

// Enough for every shipped scene many times over; a scene that needs more is almost surely a
// mistake (or a stress test, which can raise it).
constexpr std::uint64_t kDefaultMaxSplits = 100'000;

struct PainterOptions {
  CycleMode cycles = CycleMode::split;
  std::uint64_t max_splits = kDefaultMaxSplits;
};

// List positions as numbers, so that the pieces the tiles find near P can be put in list order:
// a piece moved to the head takes the head's key minus a gap, the two halves of a split share
// the gap after their parent's key, and the keys are dealt afresh when a gap is used up.
constexpr std::int64_t kKeyGap = std::int64_t{1} << 20;
// A tile entry read costs about this many list steps (its liveness check, the de-duplication and
// its share of the heap); measured on the soups of `bench --algo painter`.
constexpr std::size_t kTileEntryCost = 4;

struct PainterCounts {
  std::uint64_t pairs_tested = 0, swaps = 0, cycles = 0, splits = 0, polygons_drawn = 0;
  std::uint64_t pairs_skipped_by_tiles = 0;
  std::uint64_t fragments = 0, forced_draws = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(Settled::failed) + 1> settled{};  // by kind
};

// Window points as [[x, y], ...], to a thousandth of a pixel (the sampling grid is 1/256).
nlohmann::ordered_json points_json(const std::vector<glm::dvec2>& points) {
  constexpr double kPerPixel = 1000.0;
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const glm::dvec2& p : points) {
    out.push_back(
        {std::round(p.x * kPerPixel) / kPerPixel, std::round(p.y * kPerPixel) / kPerPixel});
  }
  return out;
}

// One run of the depth sort: the list L, its pieces, the chain of swaps, the frame painted.
class DepthSort {
 public:
  DepthSort(const ScreenScene& scene, const PainterOptions& options, Trace* trace,
            std::vector<PaintWrite>* log = nullptr)
      : scene_(scene),
        options_(options),
        trace_(trace),
        log_(log),
        walker_(scene),
        frame_(scene.width(), scene.height()),
        tiles_(scene.width(), scene.height()) {}

  VisibilityFrame run() {
    make_list();
    while (!list_.empty()) {
      throw_if_cancelled();
      report_progress([&](double seconds) {
        return "painter: " + std::to_string(counts_.polygons_drawn) + " pieces drawn, " +
               std::to_string(list_.size()) + " to go, " + std::to_string(counts_.splits) +
               " splits (at most " + std::to_string(options_.max_splits) +
               ", --painter-max-splits), " + std::to_string(counts_.pairs_tested) +
               " pair tests after " + std::to_string(static_cast<long>(seconds)) + " s";
      });
      const std::size_t p = list_.front();
      if (chain_.empty()) push_chain(p);
      assert(chain_.back() == p);
      const auto failed = first_failing_q(p);
      if (failed == list_.end()) {
        draw(p);
        pop_head();
        pop_chain();
      } else if (!on_chain_[*failed]) {
        swap(p, failed);
      } else {
        resolve_cycle(p, *failed);
      }
    }
    if (tracing(trace_)) trace_->record({{"step", "order"}, {"ids", drawn_ids_}});
    publish_counters();
    return std::move(frame_);
  }

 private:
  PolygonId id_of(std::size_t piece) const { return scene_.polygons[pieces_[piece].poly].id; }

  std::size_t add_piece(Piece piece) {
    pieces_.push_back(std::move(piece));
    on_chain_.push_back(0);
    in_list_.push_back(0);
    where_.push_back(list_.end());
    key_.push_back(0);
    tiles_.add(pieces_.size() - 1, pieces_.back().box);
    return pieces_.size() - 1;
  }

  // list_ and the bookkeeping that mirrors it (in_list_, where_, key_) change only here.
  void put_in_list(std::size_t piece, std::list<std::size_t>::iterator before, std::int64_t key) {
    where_[piece] = list_.insert(before, piece);
    in_list_[piece] = 1;
    key_[piece] = key;
  }
  void take_from_list(std::size_t piece) {
    list_.erase(where_[piece]);
    where_[piece] = list_.end();
    in_list_[piece] = 0;
  }
  void pop_head() { take_from_list(list_.front()); }
  void deal_keys() {
    std::int64_t key = 0;
    for (const std::size_t piece : list_) key_[piece] = key += kKeyGap;
  }

  // Step 1.
  void make_list() {
    const std::size_t n = scene_.polygons.size();
    for (std::size_t k = 0; k < n; ++k) add_piece(painter::whole_polygon(scene_, k, walker_));
    next_piece_number_.assign(n, 1);
    std::vector<std::size_t> sorted(n);
    for (std::size_t k = 0; k < n; ++k) sorted[k] = k;
    std::sort(sorted.begin(), sorted.end(), [&](std::size_t a, std::size_t b) {
      const ScreenPolygon& pa = scene_.polygons[a];
      const ScreenPolygon& pb = scene_.polygons[b];
      return pa.z_max != pb.z_max ? pa.z_max > pb.z_max : pa.id < pb.id;
    });
    for (std::size_t k = 0; k < n; ++k) put_in_list(sorted[k], list_.end(), 0);
    deal_keys();
  }

  // Step 2: the first Q (in list order) that P is not known to be drawable before. Only pieces
  // near P on screen can fail; the others pass test (a). L is walked from the head, which finds
  // an early failure at once; once the walk has cost as much as reading the tiles P touches, the
  // rest of L is left to the tiles: their pieces after the walked part, in list order. Either way
  // the same Q is found.
  std::list<std::size_t>::iterator first_failing_q(std::size_t p) {
    const std::size_t walk_budget = tiles_.entries_near(pieces_[p].box) * kTileEntryCost;
    auto it = std::next(list_.begin());
    std::size_t walked = 0;
    for (; it != list_.end() && walked < walk_budget; ++it, ++walked) {
      if (painter::depth_ranges_overlap(pieces_[p], pieces_[*it]) && fails_against(p, *it))
        return it;
    }
    if (it == list_.end()) return it;
    const std::int64_t walked_to = key_[*std::prev(it)];
    near_.clear();
    tiles_.near(
        pieces_[p].box, [&](std::size_t q) { return in_list_[q] != 0; }, near_);
    std::erase_if(near_,
                  [&](std::size_t q) { return key_[q] <= walked_to; });  // walked already (P too)
    counts_.pairs_skipped_by_tiles += list_.size() - 1 - walked - near_.size();
    // In list order, lazily: when a failure comes it tends to come early.
    const auto later = [&](std::size_t a, std::size_t b) { return key_[a] > key_[b]; };
    std::make_heap(near_.begin(), near_.end(), later);
    for (auto end = near_.end(); end != near_.begin(); --end) {
      std::pop_heap(near_.begin(), end, later);
      const std::size_t q = *(end - 1);
      if (painter::depth_ranges_overlap(pieces_[p], pieces_[q]) && fails_against(p, q))
        return where_[q];
    }
    return list_.end();
  }

  // Tests (a) to (d) for a pair whose depth ranges overlap: true when P cannot go before Q.
  bool fails_against(std::size_t p, std::size_t q) {
    ++counts_.pairs_tested;
    const Settled s = painter::compare(scene_, pieces_[p], pieces_[q], walker_);
    ++counts_.settled[static_cast<std::size_t>(s)];
    if (tracing(trace_)) {
      trace_->record({{"step", "compare"},
                      {"p", id_of(p)},
                      {"q", id_of(q)},
                      {"settled_by", painter::to_string(s)},
                      {"p_piece", pieces_[p].number},
                      {"q_piece", pieces_[q].number}});
    }
    return s == Settled::failed;
  }

  void draw(std::size_t p) {
    const Piece& piece = pieces_[p];
    const ScreenPolygon& poly = scene_.polygons[piece.poly];
    walker_.walk<false>(piece, piece.box, [&](int i, int j, const EyeRay&) {
      const std::size_t at = frame_.index(i, j);
      frame_.ids[at] = poly.id;
      if (log_) log_->push_back({static_cast<std::uint32_t>(at), poly.id});
      frame_.depth[at] = static_cast<float>(poly.depth.at_pixel_centre(i, j));
      ++frame_.depth_complexity[at];
      ++counts_.fragments;
      return true;
    });
    ++counts_.polygons_drawn;
    drawn_ids_.push_back(poly.id);
    if (tracing(trace_)) {
      trace_->record({{"step", "draw"}, {"id", poly.id}, {"piece", piece.number}});
    }
  }

  void swap(std::size_t p, std::list<std::size_t>::iterator q) {
    const std::size_t moved = *q;
    take_from_list(moved);
    put_in_list(moved, list_.begin(), key_[list_.front()] - kKeyGap);
    push_chain(moved);
    ++counts_.swaps;
    if (tracing(trace_)) {
      trace_->record({{"step", "swap"}, {"p", id_of(p)}, {"q", id_of(moved)}});
    }
  }

  // The chain holds the pieces moved to the head since the last draw, in order; list_ starts
  // with the chain reversed, and each piece on it must be drawn before the one it displaced.
  void push_chain(std::size_t piece) {
    chain_.push_back(piece);
    on_chain_[piece] = 1;
  }
  void pop_chain() {
    on_chain_[chain_.back()] = 0;
    chain_.pop_back();
  }
  void clear_chain() {
    for (std::size_t piece : chain_) on_chain_[piece] = 0;
    chain_.clear();
  }

  // Step 3. P failed against Q, which is on the chain: the chain from Q to P is a cycle.
  void resolve_cycle(std::size_t p, std::size_t q) {
    ++counts_.cycles;
    const auto from = std::find(chain_.begin(), chain_.end(), q);
    const std::vector<std::size_t> cycle(from, chain_.end());
    if (tracing(trace_)) {
      nlohmann::ordered_json ids = nlohmann::ordered_json::array();
      for (std::size_t piece : cycle) ids.push_back(id_of(piece));
      trace_->record({{"step", "cycle"}, {"p", id_of(p)}, {"q", id_of(q)}, {"ids", ids}});
    }
    if (options_.cycles == CycleMode::error) {
      throw AlgorithmError("painter: polygons " + std::to_string(id_of(p)) + " and " +
                           std::to_string(id_of(q)) +
                           " overlap in a cycle or interpenetrate (swapped a second time; "
                           "polygons on the cycle: " +
                           cycle_ids(cycle) +
                           "), so no drawing order paints them right; --painter-cycles split "
                           "(the default) splits them");
    }
    if (counts_.splits >= options_.max_splits) {
      throw AlgorithmError("painter: more than " + std::to_string(options_.max_splits) +
                           " splits needed (polygons on the current cycle: " + cycle_ids(cycle) +
                           "); raise --painter-max-splits or use --painter-cycles error");
    }
    if (!split_cycle(cycle)) {
      // No cut separates anything: depth order is undefined on these samples (a plane that is
      // not a number; the scene loader never lets one through). Draw P and go on.
      ++counts_.forced_draws;
      draw(p);
      pop_head();
    }
    clear_chain();
  }

  std::string cycle_ids(const std::vector<std::size_t>& cycle) const {
    std::vector<std::string> ids;
    for (std::size_t piece : cycle) ids.push_back(std::to_string(id_of(piece)));
    return join(ids, ", ");
  }

  // P by Q's plane first (the textbook's split); failing that, any member of the cycle by the
  // plane of another; failing that, the largest member in half on screen. False when nothing
  // could be split.
  bool split_cycle(const std::vector<std::size_t>& cycle) {
    const std::size_t p = cycle.back(), q = cycle.front();
    std::vector<std::pair<std::size_t, std::size_t>> tries{{p, q}, {q, p}};
    for (std::size_t x : cycle) {
      for (std::size_t y : cycle) tries.emplace_back(x, y);
    }
    for (const auto& [x, y] : tries) {
      if (!may_split_by_plane(x, y)) continue;
      const Cut cut{Cut::Kind::plane, pieces_[y].poly, 0, true};
      if (auto halves = painter::split(scene_, pieces_[x], cut, walker_)) {
        replace(x, std::move(*halves), {{"by", id_of(y)}});
        return true;
      }
    }
    std::size_t largest = cycle.front();
    for (std::size_t x : cycle) {
      if (pieces_[x].samples > pieces_[largest].samples) largest = x;
    }
    const painter::PixelBox& box = pieces_[largest].box;
    const bool by_column = box.columns() >= box.rows();
    const int at = by_column ? box.col_begin + box.columns() / 2 : box.row_begin + box.rows() / 2;
    const Cut cut{by_column ? Cut::Kind::column : Cut::Kind::row, 0, at, true};
    if (auto halves = painter::split(scene_, pieces_[largest], cut, walker_)) {
      replace(largest, std::move(*halves), {{"by", by_column ? "column" : "row"}, {"at", at}});
      return true;
    }
    // With finite depths this cannot happen: pieces on one sample only are totally ordered
    // there, so a cycle has a member with two samples, which the screen cut separates.
    return false;
  }

  bool may_split_by_plane(std::size_t x, std::size_t y) const {
    const Piece& px = pieces_[x];
    const std::size_t plane = pieces_[y].poly;
    if (px.poly == plane) return false;
    for (const Cut& c : px.cuts) {
      if (c.kind == Cut::Kind::plane && c.other == plane) return false;  // already one side
    }
    return true;
  }

  void replace(std::size_t x, std::pair<Piece, Piece> halves, nlohmann::ordered_json by) {
    nlohmann::ordered_json geometry;
    if (tracing(trace_)) {
      // For drawing the split: where the cut crosses the piece, and the two pieces' outlines.
      const painter::CutLine line = painter::cut_line(scene_, pieces_[x], halves.first.cuts.back());
      geometry["line"] =
          points_json(painter::chord(painter::piece_outline(scene_, pieces_[x]), line));
      geometry["outlines"] = {points_json(painter::piece_outline(scene_, halves.first)),
                              points_json(painter::piece_outline(scene_, halves.second))};
    }
    const PolygonId id = id_of(x);
    const int parent = pieces_[x].number;
    int& number = next_piece_number_[pieces_[x].poly];
    halves.first.number = number++;
    halves.second.number = number++;
    const std::size_t first = add_piece(std::move(halves.first));
    const std::size_t second = add_piece(std::move(halves.second));
    const auto at = where_[x];
    const auto after = std::next(at);
    if (after != list_.end() && key_[*after] - key_[x] < 2) deal_keys();
    const std::int64_t key = key_[x];
    const std::int64_t next_key = after == list_.end() ? key + kKeyGap : key_[*after];
    put_in_list(first, at, key);
    put_in_list(second, at, key + (next_key - key) / 2);
    take_from_list(x);
    ++counts_.splits;
    if (tracing(trace_)) {
      nlohmann::ordered_json event{{"step", "split"}, {"p", id}};
      for (const auto& item : by.items()) event[item.key()] = item.value();
      event["pieces"] = 2;
      event["piece"] = parent;
      event["into"] = {pieces_[first].number, pieces_[second].number};
      for (const auto& item : geometry.items()) event[item.key()] = item.value();
      trace_->record(std::move(event));
    }
  }

  void publish_counters() {
    std::uint64_t covered = 0;
    for (PolygonId id : frame_.ids) covered += id != kBackgroundId;
    CounterSet& c = frame_.counters;
    c.set("visibility/pairs_tested", static_cast<double>(counts_.pairs_tested));
    c.set("visibility/pairs_skipped_by_tiles", static_cast<double>(counts_.pairs_skipped_by_tiles));
    const auto settled = [&](Settled s) {
      return static_cast<double>(counts_.settled[static_cast<std::size_t>(s)]);
    };
    c.set("visibility/settled_by_extents", settled(Settled::extents));
    c.set("visibility/settled_by_p_behind_q_plane", settled(Settled::p_behind_q_plane));
    c.set("visibility/settled_by_q_in_front_of_p_plane", settled(Settled::q_in_front_of_p_plane));
    c.set("visibility/settled_by_projection", settled(Settled::projection));
    c.set("visibility/swaps", static_cast<double>(counts_.swaps));
    c.set("visibility/cycles", static_cast<double>(counts_.cycles));
    c.set("visibility/splits", static_cast<double>(counts_.splits));
    c.set("visibility/polygons_drawn", static_cast<double>(counts_.polygons_drawn));
    c.set("visibility/forced_draws", static_cast<double>(counts_.forced_draws));
    c.set("visibility/fragments", static_cast<double>(counts_.fragments));
    c.set(
        "visibility/overdraw",
        covered > 0 ? static_cast<double>(counts_.fragments) / static_cast<double>(covered) : 0.0);
  }

  const ScreenScene& scene_;
  const PainterOptions& options_;
  Trace* trace_;
  std::vector<PaintWrite>* log_;  // every write, when asked (paint_with_log)
  SampleWalker walker_;
  VisibilityFrame frame_;
  std::vector<Piece> pieces_;    // every piece ever made; list_ holds indices into it
  painter::PieceTiles tiles_;    // every piece by screen tile (painter_tiles.h)
  std::list<std::size_t> list_;  // L: the pieces still to draw, head first
  std::vector<char> in_list_;    // by piece
  std::vector<std::list<std::size_t>::iterator> where_;  // by piece: its place in list_
  std::vector<std::int64_t> key_;                        // by piece: increasing along list_
  std::vector<std::size_t> near_;                        // first_failing_q's candidates
  std::vector<std::size_t> chain_;      // the swaps since the last draw (see push_chain)
  std::vector<char> on_chain_;          // by piece
  std::vector<int> next_piece_number_;  // by polygon
  std::vector<PolygonId> drawn_ids_;
  PainterCounts counts_;
};

class Painter final : public VisibilityAlgorithm {
 public:
  explicit Painter(PainterOptions options) : options_(options) {}
  VisibilityFrame run(const ScreenScene& scene, Trace* trace) const override {
    return DepthSort(scene, options_, trace).run();
  }

 private:
  PainterOptions options_;
};

}  // namespace

PaintLog paint_with_log(const ScreenScene& scene) {
  PaintLog log;
  const PainterOptions options;
  log.frame = DepthSort(scene, options, nullptr, &log.writes).run();
  return log;
}

VisibilityAlgorithmInfo painter_info() {
  return {
      .name = "painter",
      .summary =
          "painter's algorithm (Newell-Newell-Sancha depth sort): far to near with the four "
          "ordering tests, swaps, cycles split by planes",
      .options = {OptionSpec{
                      "painter-cycles",
                      "what to do when polygons overlap in a cycle or interpenetrate: split P by "
                      "Q's plane and go on, or stop with an error naming them",
                      "split",
                      {"split", "error"}},
                  OptionSpec{
                      "painter-max-splits",
                      "stop with an error once this many splits were needed (a whole number)",
                      std::to_string(kDefaultMaxSplits),
                      {}}},
      .create = [](const OptionValues& values) {
        PainterOptions options;
        options.cycles = parse_cycle_mode(values.at("painter-cycles"));
        options.max_splits = static_cast<std::uint64_t>(whole_number_option(
            "painter", values, "painter-max-splits", 0, std::numeric_limits<std::int64_t>::max()));
        return std::make_unique<Painter>(options);
      }};
}

}  // namespace cgw
