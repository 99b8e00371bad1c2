// SurfaceMapping::row_footprints' vector loop, generic in the lane count N: included twice by
// surface_mapping.cpp, into a namespace where `lanes` names the texel_lanes operations to use
// (four lanes for the baseline and AVX2 clones, eight compiled for AVX-512; texel_lanes.h says
// why twice). A fragment: no include guard, no includes.

// Footprints k < n (whole groups of N) of the run from pixel i0 on row y into `to`, with the
// operations of surface_detail::projective_footprint in the same order, so the numbers are
// at()'s to the bit. `valid` counts how many from the first meet the plane
// (surface_detail::meets_plane), found in the same pass. Returns the k it stopped at.
template <int N>
[[gnu::always_inline]] inline std::size_t projective_row(const ProjectiveUv& p, int i0, double y,
                                                         std::size_t n,
                                                         const FootprintBuffer::Fields& to,
                                                         std::size_t& valid) {
  using F64 = typename texel_lanes::Lanes<N>::F64;
  std::size_t k = 0;
  for (; k + N <= n; k += N) {
    const double x0 = i0 + static_cast<double>(k) + 0.5;
    F64 x;
    for (int m = 0; m < N; ++m) x[m] = x0 + static_cast<double>(m);
    const F64 w = (p.w.x * x + p.w.y * y) + p.w.z;
    if (valid == k) {  // W is the denominator below, and front is W for a perspective camera
      const auto meets = ((p.front.x * x + p.front.y * y) + p.front.z > 0.0) &
                         (w >= SurfaceMapping::kParallelEpsilon);
      if (lanes::all_lanes(meets)) {
        valid += N;
      } else {
        while (valid < k + N && meets[valid - k]) ++valid;
      }
    }
    const F64 r = 1.0 / w;
    const F64 u = ((p.u.x * x + p.u.y * y) + p.u.z) * r, v = ((p.v.x * x + p.v.y * y) + p.v.z) * r;
    const F64 ux = (p.u.x - u * p.w.x) * r, vx = (p.v.x - v * p.w.x) * r;
    const F64 uy = (p.u.y - u * p.w.y) * r, vy = (p.v.y - v * p.w.y) * r;
    lanes::store(to.u + k, u), lanes::store(to.v + k, v), lanes::store(to.du_dx + k, ux);
    lanes::store(to.dv_dx + k, vx), lanes::store(to.du_dy + k, uy), lanes::store(to.dv_dy + k, vy);
  }
  return k;
}
