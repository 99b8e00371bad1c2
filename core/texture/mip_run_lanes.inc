// The mip modes' vector loop (sample_mip_run's repeat / power-of-two case with the exact log2),
// generic in the lane count N: included twice by mip_sampling.cpp, into a namespace where
// `lanes` names the texel_lanes operations to use (texel_lanes for four lanes, texel_lanes_wide
// for eight; texel_lanes.h says why). A fragment: no include guard, no includes.

// counted_mip_lookup() for N samples as lanes: lambda[0..N-1] in, look[0..N-1] and their LODs
// lod_out[0..N-1] out, the same numbers (level indices and weights) as the scalar choice for
// every lambda that clamp_lod can give (finite, or infinite from a zero footprint). Returns
// whether the N lookups are alike but for where they look: in a mode with one level, the same
// level and the same texel filter (a nearest-texel mode's magnified lanes are bilinear).
template <MipMode kMode, int N>
[[gnu::always_inline]] inline bool counted_mip_lookups(const double* lambda, int last,
                                                       double magnify_below, MipLookup* look,
                                                       float* lod_out) {
  using F32 = typename texel_lanes::Lanes<N>::F32;
  using F64 = typename texel_lanes::Lanes<N>::F64;
  using I32 = typename texel_lanes::Lanes<N>::I32;
  using I64 = typename texel_lanes::Lanes<N>::I64;
  constexpr bool kNearestTexel =
      kMode == MipMode::nearest_mip_nearest || kMode == MipMode::nearest_mip_linear;
  constexpr bool kLinearMip = kMode == MipMode::nearest_mip_linear || kMode == MipMode::trilinear;
  F64 lam;
  std::memcpy(&lam, lambda, sizeof lam);
  const F64 zero = F64{} + 0.0, last_level = zero + static_cast<double>(last);
  F64 level0, level1, weight = zero;
  if constexpr (kLinearMip) {  // linear_levels
    F64 floor_lambda;
    lanes::floor_lanes<N>(lam, floor_lambda);
    const I64 inside = (lam > 0.0) & (lam < last_level);
    level0 = inside ? floor_lambda : (lam >= last_level ? last_level : zero);
    level1 = inside ? floor_lambda + 1.0 : level0;
    weight = inside ? lam - floor_lambda : zero;
  } else {  // nearest_level: ceil(lambda + 1/2) - 1, at most the last level
    F64 up;
    lanes::ceil_lanes<N>(lam + 0.5, up);
    up -= 1.0;
    level0 = lam > 0.5 ? (up < last_level ? up : last_level) : zero;
    level1 = level0;
  }
  const I64 magnify = lam <= magnify_below;  // mip_lookup's c: bilinear on level 0
  level0 = magnify ? zero : level0, level1 = magnify ? zero : level1,
  weight = magnify ? zero : weight;
  const I32 l0 = __builtin_convertvector(level0, I32), l1 = __builtin_convertvector(level1, I32);
  const F32 w = __builtin_convertvector(weight, F32), lod = __builtin_convertvector(lam, F32);
  for (int m = 0; m < N; ++m) look[m] = {kNearestTexel && magnify[m] == 0, {l0[m], l1[m], w[m]}};
  std::memcpy(lod_out, &lod, sizeof lod);
  if constexpr (kLinearMip) {
    return false;
  } else {
    return lanes::all_lanes(l0 == l0[0]) && (!kNearestTexel || lanes::all_lanes(magnify == 0));
  }
}

// Samples i..i+N-1 in one level, all nearest or all bilinear: the lane loop below without its
// per-lane choices (about a tenth of nearest-mip-nearest's frame, docs/measurements/texture-history.md, step 13; the
// LODs are the caller's). False, with nothing written, where a lane is out of the vector path's
// range.
template <int N>
[[gnu::always_inline]] inline bool alike_lookups(const TextureLevel& level, bool nearest,
                                                 const FootprintRun& footprints, std::size_t i,
                                                 RunResults& out) {
  using F64 = typename texel_lanes::Lanes<N>::F64;
  using I32 = typename texel_lanes::Lanes<N>::I32;
  F64 u, v;
  lanes::uv_lanes(footprints, i, u, v);
  texel_lanes::TapsOf<N> t;
  const F64 shift = F64{} + (nearest ? 0.0 : 0.5);
  if (!lanes::repeat_pow2_taps<N>(u, v, I32{} + level.width, I32{} + level.height, shift, t)) {
    return false;
  }
  const glm::vec4* texels = level.texels.data();
  if (nearest) {
    for (int m = 0; m < N; ++m) out.texels[i + std::size_t(m)] = texels[t.o00[m]];
  } else {
    for (int m = 0; m < N; ++m) {
      out.texels[i + std::size_t(m)] = texel_lanes::vec4_of(lanes::bilinear<N>(texels, t, m));
    }
  }
  const I32 taps = I32{} + (nearest ? 1 : 4);
  std::memcpy(out.fetches.data() + i, &taps, sizeof taps);
  return true;
}

// sample_level_run's case of a level that repeats with power-of-two sides: N samples at a time
// from the first, LOD 0, one probe each. Returns how many it took: whole groups, up to the
// first group out of range.
template <int N>
[[gnu::always_inline]] inline std::size_t level_run_lanes(const TextureLevel& level, bool nearest,
                                                          const FootprintRun& footprints,
                                                          RunResults& out) {
  std::size_t k = 0;
  for (; k + N <= footprints.size(); k += N) {
    if (!alike_lookups<N>(level, nearest, footprints, k, out)) break;
    std::fill_n(out.lod.data() + k, N, 0.0f);
  }
  out.probes += k;
  return k;
}

// The repeat / power-of-two case with the exact log2, N samples at a time, in batches: every
// LOD of the batch first (independent chains that overlap), then per N samples the level
// choice (counted_mip_lookups), then per N samples the taps of the level(s), then the texel
// reads and sums per sample. The same numbers as mip_run<true> (texel_lanes.h).
template <MipMode kMode, int N>
[[gnu::always_inline]] inline void mip_run_lanes(const std::vector<TextureLevel>& levels,
                                                 const TextureSampling& sampling,
                                                 const MipSamplingSetup& setup,
                                                 const FootprintRun& footprints, RunResults& out) {
  using F64 = typename texel_lanes::Lanes<N>::F64;
  using I32 = typename texel_lanes::Lanes<N>::I32;
  using Taps = texel_lanes::TapsOf<N>;
  // The mode as a constant folds away what it never does: a nearest texel in the linear-texel
  // modes (only magnification is bilinear in the nearest ones), a second level in the nearest-mip
  // ones.
  constexpr bool kNearestTexel =
      kMode == MipMode::nearest_mip_nearest || kMode == MipMode::nearest_mip_linear;
  constexpr bool kLinearMip = kMode == MipMode::nearest_mip_linear || kMode == MipMode::trilinear;
  constexpr std::size_t kLanes = N;
  constexpr std::size_t kBatch = 32;  // a multiple of N
  static_assert(kBatch % kLanes == 0);
  std::array<double, kBatch> lambda;
  std::array<MipLookup, kBatch> look;
  std::array<bool, kBatch / kLanes> alike;  // counted_mip_lookups' result per N samples
  const int level_count = static_cast<int>(levels.size());
  const double magnify_below =
      kNearestTexel && setup.mag_switch == MagSwitch::spec ? 0.5 : 0.0;  // mip_lookup's c
  const std::size_t whole = footprints.size() / kLanes * kLanes;
  for (std::size_t b = 0; b < whole; b += kBatch) {
    const std::size_t n = std::min(kBatch, whole - b);
    for (std::size_t k = 0; k < n; k += kLanes) {
      lanes::clamped_lods<N>(footprints, b + k, setup.base_width, setup.base_height, setup.lod,
                             lambda.data() + k);
    }
    for (std::size_t k = 0; k < n; k += kLanes) {
      alike[k / kLanes] = counted_mip_lookups<kMode, N>(lambda.data() + k, level_count - 1,
                                                        magnify_below, look.data() + k,
                                                        out.lod.data() + b + k);
    }
    out.probes += n;
    for (std::size_t k = 0; k < n; k += kLanes) {
      const MipLookup* l = look.data() + k;
      if (alike[k / kLanes] &&
          alike_lookups<N>(levels[std::size_t(l[0].levels.level0)], l[0].nearest_texel,
                           footprints, b + k, out)) {
        continue;
      }
      const auto level = [&](int m, int slot) __attribute__((always_inline))->const TextureLevel& {
        const LevelChoice& c = l[m].levels;
        return levels[std::size_t(slot == 0 ? c.level0 : c.level1)];
      };
      F64 u, v;
      lanes::uv_lanes(footprints, b + k, u, v);
      const auto nearest = [&](int m) __attribute__((always_inline)) {
        return kNearestTexel && l[m].nearest_texel;
      };
      F64 shift;
      for (int m = 0; m < N; ++m) shift[m] = nearest(m) ? 0.0 : 0.5;
      // The sides of each lane's level in `slot`: broadcast when the lanes share it (along a
      // row they mostly do), else gathered lane by lane.
      const auto sides = [&](int slot, I32& w, I32& h) __attribute__((always_inline)) {
        const auto index = [&](int m) __attribute__((always_inline)) {
          return slot == 0 ? l[m].levels.level0 : l[m].levels.level1;
        };
        bool shared = true;
        for (int m = 1; m < N; ++m) shared = shared && index(m) == index(0);
        if (shared) {
          w = I32{} + level(0, slot).width, h = I32{} + level(0, slot).height;
        } else {
          for (int m = 0; m < N; ++m) w[m] = level(m, slot).width, h[m] = level(m, slot).height;
        }
      };
      I32 w0, h0;
      sides(0, w0, h0);
      const auto blends = [&](int m) __attribute__((always_inline)) {
        return kLinearMip && blends_levels(l[m].levels);
      };
      bool any_blend = false;  // never in the nearest-mip modes
      for (int m = 0; m < N; ++m) any_blend = any_blend || blends(m);
      Taps t0, t1;
      const auto second_taps = [&]() __attribute__((always_inline)) {
        I32 w1, h1;
        sides(1, w1, h1);
        return lanes::repeat_pow2_taps<N>(u, v, w1, h1, shift, t1);
      };
      const bool in_range =
          lanes::repeat_pow2_taps<N>(u, v, w0, h0, shift, t0) && (!any_blend || second_taps());
      if (!in_range) {
        for (std::size_t m = 0; m < kLanes; ++m)
          lookup_one_by_one(levels, sampling, footprints, b + k + m, l[m], out);
        continue;
      }
      for (int m = 0; m < N; ++m) {
        const std::size_t i = b + k + std::size_t(m);
        const auto read = [&](int slot, const Taps& t) __attribute__((always_inline)) {
          const glm::vec4* texels = level(m, slot).texels.data();
          return nearest(m) ? texels[t.o00[m]]
                            : texel_lanes::vec4_of(lanes::bilinear<N>(texels, t, m));
        };
        const std::uint32_t taps = nearest(m) ? 1 : 4;
        const glm::vec4 r = read(0, t0);
        out.texels[i] = blends(m) ? blend_levels(l[m].levels, r, read(1, t1)) : r;
        out.fetches[i] = blends(m) ? 2 * taps : taps;
      }
    }
  }
  mip_run<true>(levels, sampling, setup, footprints, out, whole);  // the last samples, fewer than N
}

// The modes' lane loops for N lanes, chosen at run time.
template <int N>
[[gnu::always_inline]] inline void sample_mip_run_lanes(const std::vector<TextureLevel>& levels,
                                                        const TextureSampling& sampling,
                                                        const MipSamplingSetup& setup,
                                                        const FootprintRun& footprints,
                                                        RunResults& out) {
  switch (setup.mode) {
    case MipMode::nearest_mip_nearest:
      return mip_run_lanes<MipMode::nearest_mip_nearest, N>(levels, sampling, setup, footprints,
                                                            out);
    case MipMode::linear_mip_nearest:
      return mip_run_lanes<MipMode::linear_mip_nearest, N>(levels, sampling, setup, footprints,
                                                           out);
    case MipMode::nearest_mip_linear:
      return mip_run_lanes<MipMode::nearest_mip_linear, N>(levels, sampling, setup, footprints,
                                                           out);
    case MipMode::trilinear:
      return mip_run_lanes<MipMode::trilinear, N>(levels, sampling, setup, footprints, out);
  }
}
