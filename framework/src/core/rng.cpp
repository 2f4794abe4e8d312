#include <graspbench/error.hpp>
#include <graspbench/rng.hpp>

#include <cmath>

namespace graspbench {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

Rng make_rng(std::uint64_t seed, std::uint64_t trial, std::string_view stage) {
  // FNV-1a of the stage name, so stage streams are independent and stable across builds.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : stage) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return Rng(mix64(mix64(mix64(seed) ^ trial) ^ h));
}

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); }

double uniform_real(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

namespace {
__extension__ typedef unsigned __int128 u128;  // GCC and Clang; __extension__: not ISO C++
}  // namespace

std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  throw_unless(n >= 1, "uniform_index: n must be >= 1");
  // The high word of x * n is uniform over [0, n) once the low words below 2^64 mod n are rejected.
  u128 m = static_cast<u128>(rng()) * n;
  std::uint64_t low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (low < threshold) {
      m = static_cast<u128>(rng()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi) {
  throw_unless(lo <= hi, "uniform_int: lo must not exceed hi");
  const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
  const std::uint64_t offset = span == ~std::uint64_t{0} ? rng() : uniform_index(rng, span + 1);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + offset);
}

namespace {

struct ZigguratTables {
  double k[128];  // acceptance thresholds on |value bits|
  double w[128];  // value bits -> x scale
  double f[128];  // exp(-x^2 / 2) at the layer edges
  ZigguratTables() {
    const double m = 2147483648.0;  // 2^31
    const double vn = 9.91256303526217e-3;
    double dn = 3.442619855899, tn = dn;
    const double q = vn / std::exp(-0.5 * dn * dn);
    k[0] = (dn / q) * m;
    k[1] = 0.0;
    w[0] = q / m;
    w[127] = dn / m;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(vn / dn + std::exp(-0.5 * dn * dn)));
      k[i + 1] = (dn / tn) * m;
      tn = dn;
      f[i] = std::exp(-0.5 * dn * dn);
      w[i] = dn / m;
    }
  }
};

const ZigguratTables& zig() {
  static const ZigguratTables tables;
  return tables;
}

/// Uniform in (0, 1): never 0, so its logarithm is finite.
double uniform_open(Rng& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }

}  // namespace

double standard_normal(Rng& rng) {
  const ZigguratTables& t = zig();
  constexpr double kR = 3.442619855899;  // start of the tail
  for (;;) {
    const std::uint64_t u = rng();
    const int iz = static_cast<int>(u & 127u);
    const std::int32_t hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(u >> 32));
    const double x = hz * t.w[iz];
    if (std::abs(static_cast<double>(hz)) < t.k[iz]) return x;  // inside the layer's rectangle
    if (iz == 0) {
      double xt, yt;  // the tail beyond kR (Marsaglia 1964)
      do {
        xt = -std::log(uniform_open(rng)) / kR;
        yt = -std::log(uniform_open(rng));
      } while (yt + yt < xt * xt);
      return hz > 0 ? kR + xt : -kR - xt;
    }
    // The wedge between the rectangle and the curve.
    if (t.f[iz] + uniform_open(rng) * (t.f[iz - 1] - t.f[iz]) < std::exp(-0.5 * x * x)) return x;
  }
}

double normal(Rng& rng, double mean, double sigma) { return mean + sigma * standard_normal(rng); }

}  // namespace graspbench
