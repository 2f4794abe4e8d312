#pragma once
/// \file rng.hpp
/// Seeded, local randomness: trial i of an experiment draws stage s's numbers from
/// make_rng(seed, i, s), so the same YAML and seed give identical numbers bit for bit, whatever
/// ran before and in whichever process.

#include <graspbench/plugin.hpp>

#include <cstdint>
#include <string_view>

namespace graspbench {

/// SplitMix64 finaliser: a well-mixed 64-bit hash step.
std::uint64_t mix64(std::uint64_t x);

/// Rng seeded from (experiment seed, trial index, stage name).
Rng make_rng(std::uint64_t seed, std::uint64_t trial, std::string_view stage);

// ---- Draws with fixed algorithms --------------------------------------------------------------
// std::uniform_*_distribution and std::normal_distribution are implementation-defined: the same
// seed gives different numbers with libstdc++ and libc++. Every draw in graspbench goes through
// these instead; each consumes the raw 64-bit stream in a documented way (docs/writing_plugins.md).

/// Uniform real in [0, 1): the draw's top 53 bits times 2^-53 (one draw, every value a multiple
/// of 2^-53).
double uniform01(Rng& rng);
/// Uniform real in [lo, hi): lo + (hi - lo) * uniform01(rng).
double uniform_real(Rng& rng, double lo, double hi);
/// Uniform integer in [0, n) for n >= 1, without bias: Lemire's multiply-shift (2019) with
/// rejection of the biased low products; one draw in all but a fraction < n / 2^64 of cases.
std::uint64_t uniform_index(Rng& rng, std::uint64_t n);
/// Uniform integer in [lo, hi], both inclusive (lo <= hi).
std::int64_t uniform_int(Rng& rng, std::int64_t lo, std::int64_t hi);
/// Standard normal: the ziggurat of Marsaglia & Tsang (2000) with 128 layers, the layer from the
/// draw's low 7 bits and the value from its high 32 bits (independent bits, Doornik 2005); the
/// tail beyond 3.4426 by Marsaglia's (1964) method. One draw in ~99 % of cases.
double standard_normal(Rng& rng);
/// mean + sigma * standard_normal(rng).
double normal(Rng& rng, double mean, double sigma);

}  // namespace graspbench
