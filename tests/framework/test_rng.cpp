// The Rng's draws: fixed algorithms (the documented use of the raw stream) and the right
// distributions (moments, chi-square over equiprobable bins, the normal's tails).
#include <graspbench/error.hpp>
#include <graspbench/rng.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace graspbench {
namespace {

constexpr int kDraws = 200000;

/// Pearson's statistic of `counts` against equal expected counts.
double chi_square(const std::vector<int>& counts, int draws) {
  const double expected = double(draws) / counts.size();
  double x2 = 0.0;
  for (int c : counts) x2 += (c - expected) * (c - expected) / expected;
  return x2;
}

/// An upper bound on chi-square with `dof` degrees of freedom that a correct generator exceeds
/// with probability ~1e-4 (Wilson-Hilferty, z = 3.72): a fixed seed makes the test reproducible.
double chi_square_limit(int dof) {
  const double k = dof, z = 3.72;
  return k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0);
}

TEST(RngDraws, Uniform01IsTheTop53BitsOfOneDraw) {
  Rng a = make_rng(1, 2, "x"), b = make_rng(1, 2, "x");
  for (int i = 0; i < 1000; ++i) {
    const double u = uniform01(a);
    EXPECT_EQ(u, std::ldexp(static_cast<double>(b() >> 11), -53));
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(RngDraws, UniformRealIsUniform) {
  Rng rng = make_rng(3, 0, "uniform");
  std::vector<int> bins(50, 0);
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = uniform_real(rng, -2.0, 3.0);
    ASSERT_GE(x, -2.0);
    ASSERT_LT(x, 3.0);
    ++bins[static_cast<std::size_t>((x + 2.0) / 5.0 * 50)];
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / kDraws, var = sum2 / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(25.0 / 12 / kDraws));  // 5 standard errors
  EXPECT_NEAR(var, 25.0 / 12, 0.05);
  EXPECT_LT(chi_square(bins, kDraws), chi_square_limit(49));
}

TEST(RngDraws, UniformIndexIsUnbiasedAndInRange) {
  Rng rng = make_rng(4, 0, "index");
  for (std::uint64_t n : {1ull, 2ull, 3ull, 7ull, 10ull, 1000ull}) {
    std::vector<int> bins(std::min<std::uint64_t>(n, 1000), 0);
    for (int i = 0; i < kDraws; ++i) {
      const std::uint64_t k = uniform_index(rng, n);
      ASSERT_LT(k, n);
      ++bins[k * bins.size() / n];
    }
    if (n > 1) {
      EXPECT_LT(chi_square(bins, kDraws), chi_square_limit(int(bins.size()) - 1)) << n;
    }
  }
  // n just above 2^63: plain modulo would put 2/3 of the draws in the lower half (k < 2^62 ...);
  // an unbiased draw lands below n/2 half of the time.
  const std::uint64_t big = (1ull << 63) + (1ull << 62);
  int below_half = 0;
  for (int i = 0; i < kDraws; ++i) below_half += uniform_index(rng, big) < big / 2;
  EXPECT_NEAR(double(below_half) / kDraws, 0.5, 5 * std::sqrt(0.25 / kDraws));
  EXPECT_THROW(uniform_index(rng, 0), Error);
}

TEST(RngDraws, UniformIntCoversBothEnds) {
  Rng rng = make_rng(5, 0, "int");
  std::vector<int> bins(5, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::int64_t k = uniform_int(rng, -2, 2);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 2);
    ++bins[std::size_t(k + 2)];
  }
  EXPECT_LT(chi_square(bins, kDraws), chi_square_limit(4));
}

TEST(RngDraws, StandardNormalHasTheNormalsDistribution) {
  Rng rng = make_rng(6, 0, "normal");
  // 40 bins equiprobable under N(0, 1): edges at the normal's quantiles, found by bisection.
  const int kBins = 40;
  auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  std::vector<double> edges;
  for (int i = 1; i < kBins; ++i) {
    double lo = -10, hi = 10;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      (cdf(mid) < double(i) / kBins ? lo : hi) = mid;
    }
    edges.push_back(0.5 * (lo + hi));
  }
  std::vector<int> bins(kBins, 0);
  double sum = 0, sum2 = 0;
  int tail = 0;  // beyond the ziggurat's base layer, 3.4426: the tail algorithm's draws
  for (int i = 0; i < kDraws; ++i) {
    const double x = standard_normal(rng);
    ASSERT_TRUE(std::isfinite(x));
    ++bins[std::size_t(std::upper_bound(edges.begin(), edges.end(), x) - edges.begin())];
    sum += x;
    sum2 += x * x;
    tail += std::abs(x) > 3.5;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 5 / std::sqrt(double(kDraws)));
  EXPECT_NEAR(sum2 / kDraws, 1.0, 5 * std::sqrt(2.0 / kDraws));
  EXPECT_LT(chi_square(bins, kDraws), chi_square_limit(kBins - 1));
  const double p_tail = std::erfc(3.5 / std::sqrt(2.0));  // 4.65e-4
  EXPECT_NEAR(tail, p_tail * kDraws, 5 * std::sqrt(p_tail * kDraws));
}

TEST(RngDraws, NormalScalesAndShifts) {
  Rng a = make_rng(7, 0, "n"), b = make_rng(7, 0, "n");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(normal(a, 2.0, 0.5), 2.0 + 0.5 * standard_normal(b));
}

}  // namespace
}  // namespace graspbench
