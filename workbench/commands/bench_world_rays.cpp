// workbench bench --family world-rays: the kd-tree world-space casters (accel/world_rays.h),
// the readable one and the fast one (accel/world_rays_fast.h), against Embree 3 on the same
// triangles and the same incoherent rays, in one run:
//  1. a triangle soup per size (depth complexity 10, as --family rays uses);
//  2. rays as secondary rays are: from a random point of a random triangle, in a direction
//     uniform on the sphere, leaving (excluding) that triangle's polygon; Embree, which has no
//     exclusion, gets t_min = kEmbreeTMin instead;
//  3. rounds, alternating the readable caster, the fast one and Embree, closest hit then
//     occlusion, with 1 and 2 threads; medians of the rounds;
//  4. hits checked against brute force on a subsample, the fast caster's against the readable
//     one's on every ray, and against Embree on every ray, each disagreement with Embree judged
//     by evaluating its triangle with our test in double.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>

#include "accel/world_rays.h"
#include "accel/world_rays_fast.h"
#include "accel/world_triangle_test.h"
#include "commands/bench_families.h"
#include "common/bands.h"
#include "io/file_guard.h"
#include "measure/triangle_soup.h"
#include "peers/embree_peer.h"
#include "peers/embree_world_peer.h"
#include "report/format.h"

namespace cgw::cli {
namespace {

constexpr std::size_t kRays = 1u << 18;
constexpr std::size_t kQuickRays = 1u << 15;
constexpr std::uint32_t kRaySeed = 20261218;
// Embree's offset along a ray leaving a surface (directions are unit; the soup is 2 to 10 deep).
constexpr double kEmbreeTMin = 1e-4;
// Brute force is checked on at least this many rays, and on more while they cost fewer than
// kBruteForceBudget triangle tests.
constexpr std::size_t kBruteForceRays = 2000;
constexpr double kBruteForceBudget = 4e8;
constexpr int kBenchThreads[] = {1, 2};
constexpr std::uint32_t kNoHit = 0xFFFFFFFFu;

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::vector<WorldRay> incoherent_rays(const WorldTriangles& triangles, std::size_t count,
                                      std::uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, triangles.triangles.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<WorldRay> rays(count);
  for (WorldRay& r : rays) {
    const WorldTriangle& t = triangles.triangles[pick(rng)];
    // A uniform point of the triangle (the square-root map), a uniform direction on the sphere.
    const double s = std::sqrt(unit(rng)), u = unit(rng);
    r.origin = (1.0 - s) * t.a + s * (1.0 - u) * t.b + s * u * t.c;
    const double z = 2.0 * unit(rng) - 1.0, phi = 2.0 * std::numbers::pi * unit(rng);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    r.direction = {rho * std::cos(phi), rho * std::sin(phi), z};
    r.exclude = t.polygon;
  }
  return rays;
}

// What one pass over the rays found: per ray the triangle (kNoHit) and t, or occluded or not.
struct Answers {
  std::vector<std::uint32_t> triangle;
  std::vector<double> t;
  std::vector<std::uint8_t> occluded;
  WorldRayCounts counts;
};

template <typename PerRay>
double timed_pass(std::size_t rays, int threads, PerRay&& per_ray) {
  const auto start = std::chrono::steady_clock::now();
  run_in_bands(static_cast<int>(rays), threads,
               [&](int band, int lo, int hi) { per_ray(band, lo, hi); });
  return ms_since(start);
}

struct Timing {
  std::vector<double> ours_closest, fast_closest, embree_closest, ours_occluded, fast_occluded,
      embree_occluded;
};

struct EmbreeJudged {
  std::uint64_t closest_differing = 0;
  std::uint64_t ours_right = 0;        // Embree's triangle is farther, or no hit in double
  std::uint64_t embree_right = 0;      // Embree's triangle is nearer in double: ours missed it
  std::uint64_t tied = 0;              // the same t in double: the tie rule chose
  std::uint64_t embree_self_hit = 0;   // Embree hit the polygon the ray leaves, past its t_min
  std::uint64_t ours_before_tmin = 0;  // ours is nearer than Embree's t_min: it cannot see it
  std::uint64_t occluded_differing = 0;
  std::uint64_t occluded_ours_before_tmin = 0;
  std::uint64_t occluded_embree_missed = 0;  // ours hits past t_min, Embree says free
  std::uint64_t occluded_embree_extra = 0;   // Embree occluded, double says nothing is hit
};

struct SizeResult {
  std::size_t triangles = 0;
  std::size_t rays = 0;
  double ours_build_ms = 0, fast_build_ms = 0, embree_build_ms = 0;
  bool has_embree = false;
  // Per thread count: medians (ms) of the rounds.
  std::vector<int> threads;
  std::vector<double> ours_closest_ms, embree_closest_ms, ours_occluded_ms, embree_occluded_ms;
  std::vector<double> fast_closest_ms, fast_occluded_ms;
  double closest_tests_per_ray = 0, closest_nodes_per_ray = 0;
  double occluded_tests_per_ray = 0, occluded_nodes_per_ray = 0;
  double fast_closest_tests_per_ray = 0, fast_closest_nodes_per_ray = 0;
  double fast_occluded_tests_per_ray = 0, fast_occluded_nodes_per_ray = 0;
  // The fast caster against the readable one, every ray: a different triangle or t, or
  // occlusion answer.
  std::uint64_t fast_closest_differing = 0, fast_occluded_differing = 0;
  double hit_fraction = 0;
  std::size_t brute_checked = 0;
  std::uint64_t brute_closest_differing = 0, brute_occluded_differing = 0;
  EmbreeJudged embree;
};

Answers make_answers(std::size_t n) {
  Answers a;
  a.triangle.assign(n, kNoHit);
  a.t.assign(n, 0.0);
  a.occluded.assign(n, 0);
  return a;
}

SizeResult bench_size(std::size_t n, std::size_t ray_count, int rounds) {
  SizeResult out;
  TriangleSoupSpec spec;
  spec.triangles = n;
  spec.depth_complexity = 10.0;
  const Scene soup = make_triangle_soup(spec);

  auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<WorldRayCaster> ours = make_kdtree_caster(soup);
  out.ours_build_ms = ms_since(start);
  start = std::chrono::steady_clock::now();
  const std::unique_ptr<WorldRayCaster> fast = make_fast_bvh_caster(soup);
  out.fast_build_ms = ms_since(start);
  const WorldTriangles& triangles = ours->triangles();
  out.triangles = triangles.triangles.size();
  const std::unique_ptr<peers::EmbreeWorldScene> embree = peers::make_embree_world_scene(triangles);
  out.has_embree = embree != nullptr;
  if (embree) out.embree_build_ms = embree->build_ms();

  const std::vector<WorldRay> rays = incoherent_rays(triangles, ray_count, kRaySeed);
  std::vector<WorldRay> embree_rays = rays;
  for (WorldRay& r : embree_rays) r.t_min = kEmbreeTMin;
  out.rays = rays.size();

  Answers mine = make_answers(rays.size()), quick = make_answers(rays.size()),
          theirs = make_answers(rays.size());
  std::vector<Timing> timing(std::size(kBenchThreads));
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t ti = 0; ti < std::size(kBenchThreads); ++ti) {
      const int threads = kBenchThreads[ti];
      std::vector<WorldRayCounts> closest_counts(static_cast<std::size_t>(threads)),
          occluded_counts(closest_counts);
      std::vector<WorldRayCounts> fast_closest_counts(closest_counts),
          fast_occluded_counts(closest_counts);
      timing[ti].ours_closest.push_back(
          timed_pass(rays.size(), threads, [&](int band, int lo, int hi) {
            WorldRayCounts& c = closest_counts[static_cast<std::size_t>(band)];
            for (int k = lo; k < hi; ++k) {
              const auto i = static_cast<std::size_t>(k);
              const std::optional<WorldHit> h = ours->closest(rays[i], c);
              mine.triangle[i] = h ? h->triangle : kNoHit;
              mine.t[i] = h ? h->t : 0.0;
            }
          }));
      timing[ti].fast_closest.push_back(
          timed_pass(rays.size(), threads, [&](int band, int lo, int hi) {
            WorldRayCounts& c = fast_closest_counts[static_cast<std::size_t>(band)];
            for (int k = lo; k < hi; ++k) {
              const auto i = static_cast<std::size_t>(k);
              const std::optional<WorldHit> h = fast->closest(rays[i], c);
              quick.triangle[i] = h ? h->triangle : kNoHit;
              quick.t[i] = h ? h->t : 0.0;
            }
          }));
      if (embree) {
        timing[ti].embree_closest.push_back(
            timed_pass(rays.size(), threads, [&](int, int lo, int hi) {
              for (int k = lo; k < hi; ++k) {
                const auto i = static_cast<std::size_t>(k);
                const auto h = embree->closest(embree_rays[i]);
                theirs.triangle[i] = h ? h->triangle : kNoHit;
                theirs.t[i] = h ? h->t : 0.0;
              }
            }));
      }
      timing[ti].ours_occluded.push_back(
          timed_pass(rays.size(), threads, [&](int band, int lo, int hi) {
            WorldRayCounts& c = occluded_counts[static_cast<std::size_t>(band)];
            for (int k = lo; k < hi; ++k) {
              const auto i = static_cast<std::size_t>(k);
              mine.occluded[i] = ours->occluded(rays[i], c) ? 1 : 0;
            }
          }));
      timing[ti].fast_occluded.push_back(
          timed_pass(rays.size(), threads, [&](int band, int lo, int hi) {
            WorldRayCounts& c = fast_occluded_counts[static_cast<std::size_t>(band)];
            for (int k = lo; k < hi; ++k) {
              const auto i = static_cast<std::size_t>(k);
              quick.occluded[i] = fast->occluded(rays[i], c) ? 1 : 0;
            }
          }));
      if (embree) {
        timing[ti].embree_occluded.push_back(
            timed_pass(rays.size(), threads, [&](int, int lo, int hi) {
              for (int k = lo; k < hi; ++k) {
                const auto i = static_cast<std::size_t>(k);
                theirs.occluded[i] = embree->occluded(embree_rays[i]) ? 1 : 0;
              }
            }));
      }
      if (round == 0 && threads == 1) {
        mine.counts = closest_counts[0];
        const double r = static_cast<double>(rays.size());
        out.closest_tests_per_ray = static_cast<double>(closest_counts[0].triangle_tests) / r;
        out.closest_nodes_per_ray = static_cast<double>(closest_counts[0].nodes_visited) / r;
        out.occluded_tests_per_ray = static_cast<double>(occluded_counts[0].triangle_tests) / r;
        out.occluded_nodes_per_ray = static_cast<double>(occluded_counts[0].nodes_visited) / r;
        out.fast_closest_tests_per_ray =
            static_cast<double>(fast_closest_counts[0].triangle_tests) / r;
        out.fast_closest_nodes_per_ray =
            static_cast<double>(fast_closest_counts[0].nodes_visited) / r;
        out.fast_occluded_tests_per_ray =
            static_cast<double>(fast_occluded_counts[0].triangle_tests) / r;
        out.fast_occluded_nodes_per_ray =
            static_cast<double>(fast_occluded_counts[0].nodes_visited) / r;
      }
    }
  }
  for (std::size_t ti = 0; ti < std::size(kBenchThreads); ++ti) {
    out.threads.push_back(kBenchThreads[ti]);
    out.ours_closest_ms.push_back(median(timing[ti].ours_closest));
    out.embree_closest_ms.push_back(median(timing[ti].embree_closest));
    out.ours_occluded_ms.push_back(median(timing[ti].ours_occluded));
    out.fast_closest_ms.push_back(median(timing[ti].fast_closest));
    out.fast_occluded_ms.push_back(median(timing[ti].fast_occluded));
    out.embree_occluded_ms.push_back(median(timing[ti].embree_occluded));
  }
  out.hit_fraction =
      static_cast<double>(std::count_if(mine.triangle.begin(), mine.triangle.end(),
                                        [](std::uint32_t t) { return t != kNoHit; })) /
      static_cast<double>(rays.size());

  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (quick.triangle[i] != mine.triangle[i] || quick.t[i] != mine.t[i])
      ++out.fast_closest_differing;
    if (quick.occluded[i] != mine.occluded[i]) ++out.fast_occluded_differing;
  }

  // Brute force on an evenly spaced subsample, on both threads.
  const auto budget_rays = static_cast<std::size_t>(
      kBruteForceBudget / static_cast<double>(std::max<std::size_t>(n, 1)));
  out.brute_checked = std::min(rays.size(), std::max(kBruteForceRays, budget_rays));
  const std::unique_ptr<WorldRayCaster> brute = make_brute_force_caster(soup);
  std::vector<std::uint64_t> closest_diff(2, 0), occluded_diff(2, 0);
  run_in_bands(static_cast<int>(out.brute_checked), 2, [&](int band, int lo, int hi) {
    WorldRayCounts c;
    for (int k = lo; k < hi; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) * rays.size() / out.brute_checked;
      const std::optional<WorldHit> h = brute->closest(rays[i], c);
      const std::uint32_t tri = h ? h->triangle : kNoHit;
      if (tri != mine.triangle[i] || (h && h->t != mine.t[i]))
        ++closest_diff[static_cast<std::size_t>(band)];
      if (h.has_value() != (mine.occluded[i] != 0)) ++occluded_diff[static_cast<std::size_t>(band)];
    }
  });
  out.brute_closest_differing = closest_diff[0] + closest_diff[1];
  out.brute_occluded_differing = occluded_diff[0] + occluded_diff[1];

  // Every ray against Embree's answers; each difference judged in double.
  if (embree) {
    EmbreeJudged& j = out.embree;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const std::uint32_t ours_tri = mine.triangle[i], their_tri = theirs.triangle[i];
      const bool ours_hit = ours_tri != kNoHit;
      const bool same_polygon = ours_hit == (their_tri != kNoHit) &&
                                (!ours_hit || triangles.triangles[ours_tri].polygon ==
                                                  triangles.triangles[their_tri].polygon);
      if (!same_polygon) {
        ++j.closest_differing;
        if (ours_hit && mine.t[i] <= kEmbreeTMin) {
          ++j.ours_before_tmin;
        } else if (their_tri != kNoHit &&
                   triangles.triangles[their_tri].polygon == rays[i].exclude) {
          ++j.embree_self_hit;
        } else if (their_tri == kNoHit) {
          ++j.ours_right;  // ours is a hit in double past Embree's t_min that Embree missed
        } else {
          const WorldTriangle& w = triangles.triangles[their_tri];
          TriangleHit th;
          const bool hits =
              intersect_triangle(RaySpace(rays[i].origin, rays[i].direction), w.a, w.b, w.c, 0.0,
                                 std::numeric_limits<double>::infinity(), th);
          if (!hits || (ours_hit && th.t > mine.t[i])) {
            ++j.ours_right;
          } else if (ours_hit && th.t == mine.t[i]) {
            ++j.tied;
          } else {
            ++j.embree_right;
          }
        }
      }
      if ((mine.occluded[i] != 0) != (theirs.occluded[i] != 0)) {
        ++j.occluded_differing;
        if (mine.occluded[i] != 0 && ours_hit && mine.t[i] <= kEmbreeTMin) {
          ++j.occluded_ours_before_tmin;
        } else if (mine.occluded[i] != 0) {
          ++j.occluded_embree_missed;
        } else {
          ++j.occluded_embree_extra;
        }
      }
    }
  }
  return out;
}

double mrays(std::size_t rays, double ms) {
  return ms > 0 ? static_cast<double>(rays) / ms / 1000.0 : 0.0;
}
std::string two_places(double v) { return format_value(std::round(v * 100) / 100); }

void print_results(const std::vector<SizeResult>& results) {
  const auto ratio = [](const SizeResult& r, double ours_ms, double embree_ms) {
    return r.has_embree && ours_ms > 0 ? two_places(embree_ms / ours_ms) : std::string("-");
  };
  std::cout << std::right << std::setw(10) << "triangles" << std::setw(8) << "threads"
            << std::setw(10) << "build ms" << std::setw(10) << "fast bld" << std::setw(11)
            << "emb build" << std::setw(10) << "closest" << std::setw(8) << "fast" << std::setw(10)
            << "emb isect" << std::setw(7) << "ratio" << std::setw(7) << "fast" << std::setw(10)
            << "occluded" << std::setw(8) << "fast" << std::setw(10) << "emb occl" << std::setw(7)
            << "ratio" << std::setw(7) << "fast" << std::setw(18) << "tests/ray" << std::setw(18)
            << "fast tests" << std::setw(18) << "nodes/ray" << std::setw(18) << "fast nodes"
            << "   (Mrays/s; ratio: ours / Embree; tests and nodes: closest | occluded)\n";
  for (const SizeResult& r : results) {
    for (std::size_t ti = 0; ti < r.threads.size(); ++ti) {
      const double oc = mrays(r.rays, r.ours_closest_ms[ti]),
                   ec = mrays(r.rays, r.embree_closest_ms[ti]);
      const double oo = mrays(r.rays, r.ours_occluded_ms[ti]),
                   eo = mrays(r.rays, r.embree_occluded_ms[ti]);
      const double fc = mrays(r.rays, r.fast_closest_ms[ti]),
                   fo = mrays(r.rays, r.fast_occluded_ms[ti]);
      std::cout << std::setw(10) << r.triangles << std::setw(8) << r.threads[ti] << std::setw(10)
                << format_ms(r.ours_build_ms) << std::setw(10) << format_ms(r.fast_build_ms)
                << std::setw(11) << (r.has_embree ? format_ms(r.embree_build_ms) : "-")
                << std::setw(10) << two_places(oc) << std::setw(8) << two_places(fc)
                << std::setw(10) << (r.has_embree ? two_places(ec) : "-") << std::setw(7)
                << ratio(r, r.ours_closest_ms[ti], r.embree_closest_ms[ti]) << std::setw(7)
                << ratio(r, r.fast_closest_ms[ti], r.embree_closest_ms[ti]) << std::setw(10)
                << two_places(oo) << std::setw(8) << two_places(fo) << std::setw(10)
                << (r.has_embree ? two_places(eo) : "-") << std::setw(7)
                << ratio(r, r.ours_occluded_ms[ti], r.embree_occluded_ms[ti]) << std::setw(7)
                << ratio(r, r.fast_occluded_ms[ti], r.embree_occluded_ms[ti]) << std::setw(18)
                << (two_places(r.closest_tests_per_ray) + " | " +
                    two_places(r.occluded_tests_per_ray))
                << std::setw(18)
                << (two_places(r.fast_closest_tests_per_ray) + " | " +
                    two_places(r.fast_occluded_tests_per_ray))
                << std::setw(18)
                << (two_places(r.closest_nodes_per_ray) + " | " +
                    two_places(r.occluded_nodes_per_ray))
                << std::setw(18)
                << (two_places(r.fast_closest_nodes_per_ray) + " | " +
                    two_places(r.fast_occluded_nodes_per_ray))
                << "\n";
    }
  }
  std::cout << "\nfast against readable, every ray (closest differing, occluded differing):";
  for (const SizeResult& r : results) {
    std::cout << "  " << r.triangles << ": " << r.fast_closest_differing << ", "
              << r.fast_occluded_differing;
  }
  std::cout << "\n";
  std::cout << "\nhits: against brute force (rays checked: closest differing, occluded differing), "
               "and against "
               "Embree on every ray\n";
  for (const SizeResult& r : results) {
    std::cout << std::setw(10) << r.triangles << "  hit " << two_places(100 * r.hit_fraction)
              << "%  brute force " << r.brute_checked << ": " << r.brute_closest_differing << ", "
              << r.brute_occluded_differing;
    if (r.has_embree) {
      const EmbreeJudged& j = r.embree;
      std::cout << "  Embree closest " << j.closest_differing << " (ours right " << j.ours_right
                << ", Embree right " << j.embree_right << ", tied " << j.tied
                << ", Embree self-hit " << j.embree_self_hit << ", ours before its t_min "
                << j.ours_before_tmin << ")  occluded " << j.occluded_differing
                << " (ours before its t_min " << j.occluded_ours_before_tmin << ", Embree missed "
                << j.occluded_embree_missed << ", Embree extra " << j.occluded_embree_extra << ")";
    }
    std::cout << "\n";
  }
}

}  // namespace

std::vector<std::size_t> world_ray_default_sizes(bool quick) {
  return quick ? std::vector<std::size_t>{1000, 10000}
               : std::vector<std::size_t>{1000, 10000, 100000, 1000000};
}

int run_world_ray_bench(const Args& args, const std::vector<std::size_t>& sizes,
                        const std::filesystem::path& dir) {
  const bool quick = args.has("quick");
  const int rounds = args.get_int("repeat", quick ? 3 : 5, 1, kMaxRepeat);
  const std::size_t ray_count = quick ? kQuickRays : kRays;
  if (!peers::embree_available()) {
    std::cout << "Embree was not found at build time (Debian: libembree-dev): timing the kd-tree "
                 "casters alone\n";
  }
  std::vector<SizeResult> results;
  for (std::size_t n : sizes) {
    std::cerr << "bench world-rays: " << n << " triangles, " << ray_count << " rays, " << rounds
              << " rounds\n";
    results.push_back(bench_size(n, ray_count, rounds));
  }
  print_results(results);

  nlohmann::ordered_json doc;
  doc["family"] = "world-rays";
  doc["rays"] = ray_count;
  doc["ray_seed"] = kRaySeed;
  doc["rounds"] = rounds;
  doc["embree_t_min"] = kEmbreeTMin;
  std::ofstream csv = open_output_file(dir / "bench.csv");
  csv << "triangles,threads,rays,kdtree_build_ms,embree_build_ms,kdtree_closest_ms,embree_"
         "intersect_ms,"
         "kdtree_occluded_ms,embree_occluded_ms,closest_ratio,occluded_ratio,closest_tests_per_ray,"
         "closest_nodes_per_ray,occluded_tests_per_ray,occluded_nodes_per_ray,brute_force_checked,"
         "brute_force_closest_differing,brute_force_occluded_differing,embree_closest_differing,"
         "embree_occluded_differing,fast_build_ms,fast_closest_ms,fast_occluded_ms,fast_closest_"
         "ratio,"
         "fast_occluded_ratio,fast_closest_tests_per_ray,fast_closest_nodes_per_ray,fast_occluded_"
         "tests_per_ray,"
         "fast_occluded_nodes_per_ray,fast_closest_differing,fast_occluded_differing\n";
  for (const SizeResult& r : results) {
    for (std::size_t ti = 0; ti < r.threads.size(); ++ti) {
      const double closest_ratio =
          r.has_embree ? r.embree_closest_ms[ti] / r.ours_closest_ms[ti] : 0.0;
      const double occluded_ratio =
          r.has_embree ? r.embree_occluded_ms[ti] / r.ours_occluded_ms[ti] : 0.0;
      const double fast_closest_ratio =
          r.has_embree ? r.embree_closest_ms[ti] / r.fast_closest_ms[ti] : 0.0;
      const double fast_occluded_ratio =
          r.has_embree ? r.embree_occluded_ms[ti] / r.fast_occluded_ms[ti] : 0.0;
      csv << r.triangles << "," << r.threads[ti] << "," << r.rays << "," << r.ours_build_ms << ","
          << r.embree_build_ms << "," << r.ours_closest_ms[ti] << "," << r.embree_closest_ms[ti]
          << "," << r.ours_occluded_ms[ti] << "," << r.embree_occluded_ms[ti] << ","
          << closest_ratio << "," << occluded_ratio << "," << r.closest_tests_per_ray << ","
          << r.closest_nodes_per_ray << "," << r.occluded_tests_per_ray << ","
          << r.occluded_nodes_per_ray << "," << r.brute_checked << "," << r.brute_closest_differing
          << "," << r.brute_occluded_differing << "," << r.embree.closest_differing << ","
          << r.embree.occluded_differing << "," << r.fast_build_ms << "," << r.fast_closest_ms[ti]
          << "," << r.fast_occluded_ms[ti] << "," << fast_closest_ratio << ","
          << fast_occluded_ratio << "," << r.fast_closest_tests_per_ray << ","
          << r.fast_closest_nodes_per_ray << "," << r.fast_occluded_tests_per_ray << ","
          << r.fast_occluded_nodes_per_ray << "," << r.fast_closest_differing << ","
          << r.fast_occluded_differing << "\n";
      nlohmann::ordered_json j;
      j["triangles"] = r.triangles;
      j["threads"] = r.threads[ti];
      j["rays"] = r.rays;
      j["hit_fraction"] = r.hit_fraction;
      j["kdtree_build_ms"] = r.ours_build_ms;
      j["kdtree_closest_ms"] = r.ours_closest_ms[ti];
      j["kdtree_occluded_ms"] = r.ours_occluded_ms[ti];
      j["kdtree_closest_mrays_per_s"] = mrays(r.rays, r.ours_closest_ms[ti]);
      j["kdtree_occluded_mrays_per_s"] = mrays(r.rays, r.ours_occluded_ms[ti]);
      j["closest_tests_per_ray"] = r.closest_tests_per_ray;
      j["closest_nodes_per_ray"] = r.closest_nodes_per_ray;
      j["occluded_tests_per_ray"] = r.occluded_tests_per_ray;
      j["occluded_nodes_per_ray"] = r.occluded_nodes_per_ray;
      j["fast"] = {{"build_ms", r.fast_build_ms},
                   {"closest_ms", r.fast_closest_ms[ti]},
                   {"occluded_ms", r.fast_occluded_ms[ti]},
                   {"closest_mrays_per_s", mrays(r.rays, r.fast_closest_ms[ti])},
                   {"occluded_mrays_per_s", mrays(r.rays, r.fast_occluded_ms[ti])},
                   {"closest_tests_per_ray", r.fast_closest_tests_per_ray},
                   {"closest_nodes_per_ray", r.fast_closest_nodes_per_ray},
                   {"occluded_tests_per_ray", r.fast_occluded_tests_per_ray},
                   {"occluded_nodes_per_ray", r.fast_occluded_nodes_per_ray},
                   {"closest_differing_from_kdtree", r.fast_closest_differing},
                   {"occluded_differing_from_kdtree", r.fast_occluded_differing}};
      j["brute_force"] = {{"rays_checked", r.brute_checked},
                          {"closest_differing", r.brute_closest_differing},
                          {"occluded_differing", r.brute_occluded_differing}};
      if (r.has_embree) {
        const EmbreeJudged& e = r.embree;
        j["embree_build_ms"] = r.embree_build_ms;
        j["embree_intersect_ms"] = r.embree_closest_ms[ti];
        j["embree_occluded_ms"] = r.embree_occluded_ms[ti];
        j["embree_intersect_mrays_per_s"] = mrays(r.rays, r.embree_closest_ms[ti]);
        j["embree_occluded_mrays_per_s"] = mrays(r.rays, r.embree_occluded_ms[ti]);
        j["closest_ratio"] = closest_ratio;
        j["occluded_ratio"] = occluded_ratio;
        j["fast"]["closest_ratio"] = fast_closest_ratio;
        j["fast"]["occluded_ratio"] = fast_occluded_ratio;
        j["embree"] = {{"closest_differing", e.closest_differing},
                       {"ours_right", e.ours_right},
                       {"embree_right", e.embree_right},
                       {"tied", e.tied},
                       {"embree_self_hit", e.embree_self_hit},
                       {"ours_before_embree_t_min", e.ours_before_tmin},
                       {"occluded_differing", e.occluded_differing},
                       {"occluded_ours_before_embree_t_min", e.occluded_ours_before_tmin},
                       {"occluded_embree_missed", e.occluded_embree_missed},
                       {"occluded_embree_extra", e.occluded_embree_extra}};
      }
      doc["rows"].push_back(j);
    }
  }
  write_json_file(dir / "bench.json", doc);
  std::cout << "(incoherent rays: from a random point of a random triangle, uniform directions, "
               "the origin's "
               "polygon excluded; Embree: t_min "
            << kEmbreeTMin << " instead; medians of " << rounds
            << " alternating rounds; ratio: ours / Embree; fast: bvh-fast, held to the same hits; "
               "build: ours = "
               "triangulation + kd-tree (fast: its own 4-wide BVH) on one thread, Embree's BVH on "
               "all cores)\n"
            << "wrote " << (dir / "bench.json").string() << ", bench.csv\n";
  return kExitOk;
}

}  // namespace cgw::cli
