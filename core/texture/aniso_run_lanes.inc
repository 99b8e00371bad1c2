// aniso's run loop and its probes in lanes, generic in the lane count N: included twice by
// anisotropic.cpp, into a namespace where `lanes` names the texel_lanes operations to use
// (four lanes for the baseline and AVX2 clones, eight compiled for AVX-512; texel_lanes.h says
// why twice). A fragment: no include guard, no includes.

// Probes k0, k0 + 1, ... of one sample, N at a time while N are left, added to the two levels'
// sums in probe order (probe_sums' numbers, to the bit). Returns the first probe not taken:
// fewer than N left, or a group out of the vector path's range.
template <int N>
[[gnu::always_inline]] inline int probe_groups(const TextureLevel& l0, const TextureLevel& l1,
                                               bool blend, const Footprint& f,
                                               const Anisotropic::Setup& s, int k0, glm::vec4& sum0,
                                               glm::vec4& sum1, SampleCounters& c) {
  using F64 = typename texel_lanes::Lanes<N>::F64;
  using I32 = typename texel_lanes::Lanes<N>::I32;
  const I32 w0 = I32{} + l0.width, h0 = I32{} + l0.height;
  const I32 w1 = I32{} + l1.width, h1 = I32{} + l1.height;
  const F64 shift = F64{} + 0.5;  // bilinear: aniso's probes are trilinear
  const double spacing = 1.0 / s.n;
  int k = k0;
  for (; k + N <= s.n; k += N) {
    F64 t;
    for (int m = 0; m < N; ++m) t[m] = double(k + m);
    t = (t + 0.5) * spacing - 0.5;
    const F64 u = f.uv.x + s.major.x * t, v = f.uv.y + s.major.y * t;
    texel_lanes::TapsOf<N> t0, t1{};  // t1 set where blend: {} for GCC's maybe-uninitialized
    if (!lanes::repeat_pow2_taps<N>(u, v, w0, h0, shift, t0) ||
        (blend && !lanes::repeat_pow2_taps<N>(u, v, w1, h1, shift, t1))) {
      break;
    }
    for (int m = 0; m < N; ++m) {
      sum0 += texel_lanes::vec4_of(lanes::bilinear<N>(l0.texels.data(), t0, m));
    }
    if (blend) {
      for (int m = 0; m < N; ++m) {
        sum1 += texel_lanes::vec4_of(lanes::bilinear<N>(l1.texels.data(), t1, m));
      }
    }
    c.fetches.texels += blend ? 8 * N : 4 * N;
  }
  return k;
}

// Step 3 where every level repeats with power-of-two sides: N probes at a time, then (for
// eight) four, then the rest one by one. probe()'s numbers, summed in the same order.
template <int N>
[[gnu::always_inline]] inline glm::vec4 probe_lanes(const Anisotropic& filter, const Footprint& f,
                                                    const Anisotropic::Setup& s,
                                                    SampleCounters& c) {
  const LevelChoice& choice = s.lookup.levels;
  const bool blend = blends_levels(choice);
  const TextureLevel& l0 = filter.levels_[std::size_t(choice.level0)];
  const TextureLevel& l1 = filter.levels_[std::size_t(choice.level1)];
  glm::vec4 sum0(0.0f), sum1(0.0f);
  int k = probe_groups<N>(l0, l1, blend, f, s, 0, sum0, sum1, c);
  if constexpr (N > 4) {
    if (k + 4 <= s.n) k = probe_groups<4>(l0, l1, blend, f, s, k, sum0, sum1, c);
  }
  filter.probe_sums<true>(f, s, k, sum0, sum1, c);
  return Anisotropic::average(s, sum0, sum1);
}

// Two passes over batches of the run, as the mip modes do: every setup (its log2), then the
// probes.
template <int N>
[[gnu::always_inline]] inline void run_lanes(const Anisotropic& filter,
                                             const FootprintRun& footprints, RunResults& out) {
  std::array<Anisotropic::Setup, Anisotropic::kBatch> setups;
  std::array<SampleCounters, Anisotropic::kBatch> counters;
  for (std::size_t b = 0; b < footprints.size(); b += Anisotropic::kBatch) {
    const std::size_t n = std::min(Anisotropic::kBatch, footprints.size() - b);
    for (std::size_t k = 0; k < n; ++k) {
      counters[k] = {};
      setups[k] = filter.setup(footprints[b + k], counters[k]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const glm::vec4 texel =
          filter.repeat_pow2_ ? probe_lanes<N>(filter, footprints[b + k], setups[k], counters[k])
                              : filter.probe(footprints[b + k], setups[k], counters[k]);
      out.record(b + k, texel, counters[k]);
    }
  }
}
