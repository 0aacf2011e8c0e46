#include "contact_times.hpp"

#include <cstddef>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace granmovie::sim {

namespace {

// The pairs one at a time (the tail of a vector loop, and other processors).
void contact_times_scalar(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                          double now, const PeriodicBox& box, double* times, std::size_t from) {
  for (std::size_t k = from; k < candidates.size(); ++k) {
    const Kinematics& b = kin[candidates[k]];
    const Eigen::Vector2d dr = box.minimum_image(a.r - (b.r + b.v * (now - b.t)));
    times[k] = contact_time(dr, a.v - b.v, a.radius + b.radius);
  }
}

#if defined(__x86_64__)

// Kinematics keeps r, v and (t, radius) as aligned pairs of doubles: each is
// one 16-byte load, and unpacking two of them gives two lanes of x and of z.
static_assert(offsetof(Kinematics, v) == 16 && offsetof(Kinematics, t) == 32 && offsetof(Kinematics, radius) == 40);

// Two pairs at a time (SSE2, every x86-64). Returns how many it did.
std::size_t contact_times_sse2(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                               double now, const PeriodicBox& box, double* times) {
  const __m128d now2 = _mm_set1_pd(now), zero = _mm_setzero_pd(), none = _mm_set1_pd(never);
  const __m128d ax = _mm_set1_pd(a.r.x()), az = _mm_set1_pd(a.r.y());
  const __m128d avx = _mm_set1_pd(a.v.x()), avz = _mm_set1_pd(a.v.y()), ar = _mm_set1_pd(a.radius);
  const __m128d w = _mm_set1_pd(box.width), h = _mm_set1_pd(box.height);
  const __m128d half_w = _mm_set1_pd(0.5 * box.width), half_h = _mm_set1_pd(0.5 * box.height);
  const auto select = [](__m128d mask, __m128d yes, __m128d no) {
    return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
  };
  const auto nearest = [&](__m128d d, __m128d length, __m128d half) {  // PeriodicBox::minimum_image
    return select(_mm_cmpgt_pd(d, half), _mm_sub_pd(d, length),
                  select(_mm_cmplt_pd(d, _mm_sub_pd(zero, half)), _mm_add_pd(d, length), d));
  };
  std::size_t k = 0;
  for (; k + 2 <= candidates.size(); k += 2) {
    const Kinematics& b0 = kin[candidates[k]];
    const Kinematics& b1 = kin[candidates[k + 1]];
    const __m128d r0 = _mm_load_pd(b0.r.data()), r1 = _mm_load_pd(b1.r.data());
    const __m128d v0 = _mm_load_pd(b0.v.data()), v1 = _mm_load_pd(b1.v.data());
    const __m128d t0 = _mm_load_pd(&b0.t), t1 = _mm_load_pd(&b1.t);
    const __m128d vx = _mm_unpacklo_pd(v0, v1), vz = _mm_unpackhi_pd(v0, v1);
    const __m128d dt = _mm_sub_pd(now2, _mm_unpacklo_pd(t0, t1));
    const __m128d rx = _mm_add_pd(_mm_unpacklo_pd(r0, r1), _mm_mul_pd(vx, dt));
    const __m128d rz = _mm_add_pd(_mm_unpackhi_pd(r0, r1), _mm_mul_pd(vz, dt));
    const __m128d drx = nearest(_mm_sub_pd(ax, rx), w, half_w), drz = nearest(_mm_sub_pd(az, rz), h, half_h);
    const __m128d dvx = _mm_sub_pd(avx, vx), dvz = _mm_sub_pd(avz, vz);
    const __m128d sigma = _mm_add_pd(ar, _mm_unpackhi_pd(t0, t1));
    // contact_time: every branch taken in every lane, then each lane's outcome chosen
    const __m128d b = _mm_add_pd(_mm_mul_pd(drx, dvx), _mm_mul_pd(drz, dvz));
    const __m128d gap = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(drx, drx), _mm_mul_pd(drz, drz)), _mm_mul_pd(sigma, sigma));
    const __m128d dv2 = _mm_add_pd(_mm_mul_pd(dvx, dvx), _mm_mul_pd(dvz, dvz));
    const __m128d disc = _mm_sub_pd(_mm_mul_pd(b, b), _mm_mul_pd(dv2, gap));
    const __m128d time = _mm_div_pd(gap, _mm_add_pd(_mm_sub_pd(zero, b), _mm_sqrt_pd(_mm_max_pd(disc, zero))));
    const __m128d approaching = _mm_cmplt_pd(b, zero), apart = _mm_cmpgt_pd(gap, zero);
    _mm_storeu_pd(times + k,
                  select(approaching, select(apart, select(_mm_cmpgt_pd(disc, zero), time, none), zero), none));
  }
  return k;
}

// Four pairs at a time (AVX2; no FMA, so that the products round as above).
#define GRANMOVIE_AVX2 __attribute__((target("avx2"), always_inline)) inline
// PeriodicBox::minimum_image
GRANMOVIE_AVX2 __m256d nearest4(__m256d d, __m256d length, __m256d half) {
  const __m256d low = _mm256_cmp_pd(d, _mm256_sub_pd(_mm256_setzero_pd(), half), _CMP_LT_OQ);
  const __m256d high = _mm256_cmp_pd(d, half, _CMP_GT_OQ);
  return _mm256_blendv_pd(_mm256_blendv_pd(d, _mm256_add_pd(d, length), low), _mm256_sub_pd(d, length), high);
}
// Two records in the lanes (0, 2) and two in (1, 3): unpacking gives x and z
// in the lanes (0, 1, 2, 3) of four candidates.
GRANMOVIE_AVX2 __m256d pairs4(const double* p0, const double* p2) {
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_load_pd(p0)), _mm_load_pd(p2), 1);
}
// contact_time's arithmetic, in its order, for four pairs at once: from the
// separations (drx, drz), the relative velocities (dvx, dvz) and the sums of
// the radii; `never` for pairs that recede or miss, 0 for overlapping pairs
// that approach. Shared by both kernels below.
GRANMOVIE_AVX2 __m256d contact_time4(__m256d drx, __m256d drz, __m256d dvx, __m256d dvz, __m256d sigma) {
  const __m256d zero = _mm256_setzero_pd(), none = _mm256_set1_pd(never);
  const __m256d b = _mm256_add_pd(_mm256_mul_pd(drx, dvx), _mm256_mul_pd(drz, dvz));
  const __m256d gap = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(drx, drx), _mm256_mul_pd(drz, drz)),
                                    _mm256_mul_pd(sigma, sigma));
  const __m256d dv2 = _mm256_add_pd(_mm256_mul_pd(dvx, dvx), _mm256_mul_pd(dvz, dvz));
  const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(dv2, gap));
  const __m256d time =
      _mm256_div_pd(gap, _mm256_add_pd(_mm256_sub_pd(zero, b), _mm256_sqrt_pd(_mm256_max_pd(disc, zero))));
  const __m256d approaching = _mm256_cmp_pd(b, zero, _CMP_LT_OQ), apart = _mm256_cmp_pd(gap, zero, _CMP_GT_OQ);
  const __m256d hit = _mm256_blendv_pd(none, time, _mm256_cmp_pd(disc, zero, _CMP_GT_OQ));
  return _mm256_blendv_pd(none, _mm256_blendv_pd(zero, hit, apart), approaching);
}
#undef GRANMOVIE_AVX2

__attribute__((target("avx2"))) std::size_t contact_times_avx2(const Kinematics& a, const Kinematics* kin,
                                                                 std::span<const std::int32_t> candidates, double now,
                                                                 const PeriodicBox& box, double* times) {
  const __m256d now4 = _mm256_set1_pd(now);
  const __m256d ax = _mm256_set1_pd(a.r.x()), az = _mm256_set1_pd(a.r.y());
  const __m256d avx = _mm256_set1_pd(a.v.x()), avz = _mm256_set1_pd(a.v.y()), ar = _mm256_set1_pd(a.radius);
  const __m256d w = _mm256_set1_pd(box.width), h = _mm256_set1_pd(box.height);
  const __m256d half_w = _mm256_set1_pd(0.5 * box.width), half_h = _mm256_set1_pd(0.5 * box.height);
  std::size_t k = 0;
  for (; k + 4 <= candidates.size(); k += 4) {
    const Kinematics& b0 = kin[candidates[k]];
    const Kinematics& b1 = kin[candidates[k + 1]];
    const Kinematics& b2 = kin[candidates[k + 2]];
    const Kinematics& b3 = kin[candidates[k + 3]];
    const __m256d r02 = pairs4(b0.r.data(), b2.r.data()), r13 = pairs4(b1.r.data(), b3.r.data());
    const __m256d v02 = pairs4(b0.v.data(), b2.v.data()), v13 = pairs4(b1.v.data(), b3.v.data());
    const __m256d t02 = pairs4(&b0.t, &b2.t), t13 = pairs4(&b1.t, &b3.t);
    const __m256d vx = _mm256_unpacklo_pd(v02, v13), vz = _mm256_unpackhi_pd(v02, v13);
    const __m256d dt = _mm256_sub_pd(now4, _mm256_unpacklo_pd(t02, t13));
    const __m256d rx = _mm256_add_pd(_mm256_unpacklo_pd(r02, r13), _mm256_mul_pd(vx, dt));
    const __m256d rz = _mm256_add_pd(_mm256_unpackhi_pd(r02, r13), _mm256_mul_pd(vz, dt));
    const __m256d drx = nearest4(_mm256_sub_pd(ax, rx), w, half_w), drz = nearest4(_mm256_sub_pd(az, rz), h, half_h);
    const __m256d dvx = _mm256_sub_pd(avx, vx), dvz = _mm256_sub_pd(avz, vz);
    const __m256d sigma = _mm256_add_pd(ar, _mm256_unpackhi_pd(t02, t13));
    _mm256_storeu_pd(times + k, contact_time4(drx, drz, dvx, dvz, sigma));
  }
  return k;
}

// The same under gravity g: each candidate's position and velocity brought
// to now on its parabola, r + v dt + (dt^2 / 2) g and v + g dt, in the order
// of contact_times_under_gravity's scalar loop. A kernel of its own, so that
// the one above stays as it is for the scenes without gravity.
__attribute__((target("avx2"))) std::size_t contact_times_avx2_under_gravity(
    const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates, double now,
    const PeriodicBox& box, const Eigen::Vector2d& g, double* times) {
  const __m256d now4 = _mm256_set1_pd(now);
  const __m256d half = _mm256_set1_pd(0.5), gx = _mm256_set1_pd(g.x()), gz = _mm256_set1_pd(g.y());
  const __m256d ax = _mm256_set1_pd(a.r.x()), az = _mm256_set1_pd(a.r.y());
  const __m256d avx = _mm256_set1_pd(a.v.x()), avz = _mm256_set1_pd(a.v.y()), ar = _mm256_set1_pd(a.radius);
  const __m256d w = _mm256_set1_pd(box.width), h = _mm256_set1_pd(box.height);
  const __m256d half_w = _mm256_set1_pd(0.5 * box.width), half_h = _mm256_set1_pd(0.5 * box.height);
  std::size_t k = 0;
  for (; k + 4 <= candidates.size(); k += 4) {
    const Kinematics& b0 = kin[candidates[k]];
    const Kinematics& b1 = kin[candidates[k + 1]];
    const Kinematics& b2 = kin[candidates[k + 2]];
    const Kinematics& b3 = kin[candidates[k + 3]];
    const __m256d r02 = pairs4(b0.r.data(), b2.r.data()), r13 = pairs4(b1.r.data(), b3.r.data());
    const __m256d v02 = pairs4(b0.v.data(), b2.v.data()), v13 = pairs4(b1.v.data(), b3.v.data());
    const __m256d t02 = pairs4(&b0.t, &b2.t), t13 = pairs4(&b1.t, &b3.t);
    const __m256d vx = _mm256_unpacklo_pd(v02, v13), vz = _mm256_unpackhi_pd(v02, v13);
    const __m256d dt = _mm256_sub_pd(now4, _mm256_unpacklo_pd(t02, t13));
    const __m256d fall = _mm256_mul_pd(_mm256_mul_pd(half, dt), dt);
    const __m256d rx = _mm256_add_pd(_mm256_add_pd(_mm256_unpacklo_pd(r02, r13), _mm256_mul_pd(vx, dt)),
                                     _mm256_mul_pd(fall, gx));
    const __m256d rz = _mm256_add_pd(_mm256_add_pd(_mm256_unpackhi_pd(r02, r13), _mm256_mul_pd(vz, dt)),
                                     _mm256_mul_pd(fall, gz));
    const __m256d vx_now = _mm256_add_pd(vx, _mm256_mul_pd(gx, dt)), vz_now = _mm256_add_pd(vz, _mm256_mul_pd(gz, dt));
    const __m256d drx = nearest4(_mm256_sub_pd(ax, rx), w, half_w), drz = nearest4(_mm256_sub_pd(az, rz), h, half_h);
    const __m256d dvx = _mm256_sub_pd(avx, vx_now), dvz = _mm256_sub_pd(avz, vz_now);
    const __m256d sigma = _mm256_add_pd(ar, _mm256_unpackhi_pd(t02, t13));
    _mm256_storeu_pd(times + k, contact_time4(drx, drz, dvx, dvz, sigma));
  }
  return k;
}

// Read once, at load (before main, hence the explicit init).
const bool has_avx2 = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") != 0;
}();

#endif

}  // namespace

void contact_times(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates, double now,
                   const PeriodicBox& box, double* times) {
#if defined(__x86_64__)
  if (has_avx2) {
    const std::size_t done = contact_times_avx2(a, kin, candidates, now, box, times);
    // The last 1 to 3 pairs as one more vector of four, whose missing lanes
    // repeat the last candidate and are dropped: lanes do not mix, so the
    // kept ones are the same bits.
    if (const std::size_t rest = candidates.size() - done; rest > 0) {
      std::int32_t four[4];
      double four_times[4];
      for (std::size_t l = 0; l < 4; ++l) four[l] = candidates[done + (l < rest ? l : rest - 1)];
      contact_times_avx2(a, kin, {four, 4}, now, box, four_times);
      for (std::size_t l = 0; l < rest; ++l) times[done + l] = four_times[l];
    }
    return;
  }
#endif
  contact_times_without_avx2(a, kin, candidates, now, box, times);
}

void contact_times_under_gravity(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                                 double now, const PeriodicBox& box, const Eigen::Vector2d& g, double* times) {
#if defined(__x86_64__)
  if (has_avx2) {
    const std::size_t done = contact_times_avx2_under_gravity(a, kin, candidates, now, box, g, times);
    if (const std::size_t rest = candidates.size() - done; rest > 0) {  // as in contact_times
      std::int32_t four[4];
      double four_times[4];
      for (std::size_t l = 0; l < 4; ++l) four[l] = candidates[done + (l < rest ? l : rest - 1)];
      contact_times_avx2_under_gravity(a, kin, {four, 4}, now, box, g, four_times);
      for (std::size_t l = 0; l < rest; ++l) times[done + l] = four_times[l];
    }
    return;
  }
#endif
  contact_times_under_gravity_scalar(a, kin, candidates, now, box, g, times);
}

void contact_times_under_gravity_scalar(const Kinematics& a, const Kinematics* kin,
                                        std::span<const std::int32_t> candidates, double now, const PeriodicBox& box,
                                        const Eigen::Vector2d& g, double* times) {
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Kinematics& b = kin[candidates[k]];
    const double dt = now - b.t;
    const Eigen::Vector2d r = b.r + b.v * dt + (0.5 * dt * dt) * g;
    const Eigen::Vector2d v = b.v + g * dt;
    times[k] = contact_time(box.minimum_image(a.r - r), a.v - v, a.radius + b.radius);
  }
}

void contact_times_without_avx2(const Kinematics& a, const Kinematics* kin, std::span<const std::int32_t> candidates,
                                double now, const PeriodicBox& box, double* times) {
  std::size_t done = 0;
#if defined(__x86_64__)
  done = contact_times_sse2(a, kin, candidates, now, box, times);
#endif
  contact_times_scalar(a, kin, candidates, now, box, times, done);
}

}  // namespace granmovie::sim
