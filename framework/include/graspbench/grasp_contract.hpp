#pragma once
/// \file grasp_contract.hpp
/// The known-geometry contract of a parallel-jaw grasp synthesiser as GoogleTest suites: a plugin's
/// test states how to run it and what it expects, and instantiates the suites with
///
///     GRASPBENCH_GRASP_CONTRACT(MySynth, my_contract)   // my_contract(): a GraspContract
///
/// Every expected answer follows from the geometry of primitives ray-cast on a table
/// (synthetic.hpp) and the gripper's opening, never from what a method happens to output. The
/// conformance suite (`graspbench conformance`) checks the interface (bad input, determinism);
/// these suites check the grasps. Include this header in one source file of a test executable
/// (it defines the tests); link graspbench and GTest. docs/writing_plugins.md shows a whole test.

#include <graspbench/error.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/params.hpp>
#include <graspbench/registry.hpp>
#include <graspbench/synthetic.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace graspbench::contract {

/// Runs the synthesiser under test on `frame` with `gripper`, its Rng seeded with `seed`.
using RunOnFrame = std::function<GraspResult(const ObjectFrame& frame, const GripperModel& gripper, std::uint64_t seed)>;

/// A plugin's extra checks of its best grasp (metrics it reports); GoogleTest assertions.
using CheckBest = std::function<void(const Grasp& best, const ObjectFrameSpec& spec, const ObjectFrame& frame,
                                     const GripperModel& gripper)>;

/// A gripper the synthesiser cannot use: invalid_input, the message containing `says` (any
/// non-empty message when `says` is empty).
struct Refusal {
  std::string gripper;  ///< file stem in GraspContract::grippers_dir
  std::string says;
  ObjectFrameSpec spec = box_spec({0.05, 0.12, 0.10}, 0.0, 0.3);
};

/// An object no grasp of the contract's gripper can hold: no_result, no grasps, and a message
/// containing `says` (any non-empty message when empty).
struct TooWide {
  std::string name;  ///< CamelCase, the test's parameter name
  ObjectFrameSpec spec;
  std::string says;
};

/// An object whose geometry leaves one way to close: the best grasp closes `closing` the
/// object-frame axis `axis_object` within tol_rad(gripper) and has no parallel_grasp_fault
/// (best_closing_fault), then passes `check_best` when given.
struct Closes {
  std::string name;  ///< CamelCase, the test's parameter name: what is closed how
  ObjectFrameSpec spec;
  Eigen::Vector3d axis_object = Eigen::Vector3d::UnitX();
  Closing closing = Closing::along;
  std::function<double(const GripperModel&)> tol_rad;
  CheckBest check_best;
};

/// What the geometry of one random object says the status must be.
enum class Expect {
  ok,         ///< certainly graspable by the method
  no_result,  ///< certainly not
  either,     ///< too close to call
  mostly_ok,  ///< graspable, though a single view may hide what the method needs: counted
};

/// Over `seeds` random objects (seed s draws the object from Rng(s) and runs with seed s): the
/// status `expect` says, no grasp with a fault on the true object (first_grasp_fault), and at
/// least floor(mostly_ok_fraction x the mostly_ok objects) results with grasps.
struct Property {
  std::string name;  ///< CamelCase, the test's parameter name: the objects drawn
  int seeds = 20;
  std::function<ObjectFrameSpec(Rng&, std::uint64_t seed)> random_spec;
  std::function<Expect(const ObjectFrameSpec&, const GripperModel&)> expect;
  double mostly_ok_fraction = 0.5;
};

/// A synthesiser and what it must do. The defaults are what any parallel-jaw synthesiser owes a
/// Franka-like 8 cm jaw; a plugin adds its Closes and Property cases.
struct GraspContract {
  RunOnFrame run;
  std::string grippers_dir;                  ///< folder of the gripper files (configs/grippers)
  std::string gripper = "franka_hand_like";  ///< parallel jaw, 8 cm opening
  /// Every grasp's approach axis has a world z below this (-0.999: straight down; 1: any).
  double max_approach_z = 1.0;
  std::vector<Refusal> refusals{{"lacquey_fetch", "parallel_jaw"}};
  std::vector<TooWide> too_wide{{"Box10x12x8cm", box_spec({0.10, 0.12, 0.08}, 0.2, 0.3), "exceeds the opening"}};
  std::vector<Closes> closes;
  std::vector<Property> properties;
};

/// The contract of a synthesiser function over its Config with the defaults above, run as
/// synthesize_on runs it, the gripper files in `grippers_dir`.
template <class Config>
GraspContract function_contract(GraspResult (*synthesize)(const Config&, const GraspRequest&, Rng&), Config config,
                                std::string grippers_dir) {
  GraspContract c;
  c.run = [synthesize, config](const ObjectFrame& f, const GripperModel& g, std::uint64_t seed) {
    return synthesize_on(synthesize, config, f, g, seed);
  };
  c.grippers_dir = std::move(grippers_dir);
  return c;
}

inline std::function<double(const GripperModel&)> within_deg(double tol_deg) {
  return [tol_deg](const GripperModel&) { return tol_deg * M_PI / 180.0; };
}

/// A 5 x 12 x 10 cm box standing yawed by 0.4 rad, seen from azimuth 0.3 rad: within an 8 cm
/// opening the only pair of faces a jaw can close on is the 5 cm one (along the object's x).
inline Closes narrow_box(std::function<double(const GripperModel&)> tol_rad, CheckBest check_best = {}) {
  return {"ABoxAcrossItsNarrowSide", box_spec({0.05, 0.12, 0.10}, 0.4, 0.3), Eigen::Vector3d::UnitX(),
          Closing::along, std::move(tol_rad), std::move(check_best)};
}

/// A 5 cm cylinder 20 cm long lying yawed by -0.7 rad: a jaw closes across its axis (object x).
inline Closes lying_cylinder(std::function<double(const GripperModel&)> tol_rad, CheckBest check_best = {}) {
  return {"ALyingCylinderAcrossItsAxis", cylinder_spec(0.05, 0.20, true, -0.7), Eigen::Vector3d::UnitX(),
          Closing::across, std::move(tol_rad), std::move(check_best)};
}

/// A top-down grasp's pads reach 1 cm below the top of an object `top_m` tall and stop above the table.
inline void expect_pads_between_table_and_top(const Grasp& best, double top_m, const GripperModel& g) {
  const double tip_z = best.centre_world().z() - (g.finger_depth_m - g.palm_offset_m);
  EXPECT_LT(tip_z, top_m - 0.01);
  EXPECT_GT(tip_z, 0.0);
}

/// Boxes (odd seeds) and cylinders (even seeds), x in [3, 7] cm, y in [5, 15] cm, z in [6, 18] cm,
/// yaw and azimuth uniform, elevation in [0.4, 1.2] rad, drawn with uniform01 in the order z, y, x,
/// yaw, azimuth, elevation (one statement each: argument order is unspecified in C++).
inline ObjectFrameSpec random_box_or_cylinder_spec(Rng& rng, std::uint64_t seed) {
  ObjectFrameSpec s;
  s.shape = seed % 2 ? ObjectFrameSpec::Shape::box : ObjectFrameSpec::Shape::cylinder;
  const double z = 0.06 + 0.12 * uniform01(rng);
  const double y = 0.05 + 0.1 * uniform01(rng);
  const double x = 0.03 + 0.04 * uniform01(rng);
  s.size_m = Eigen::Vector3d(x, y, z);
  s.yaw_rad = 2 * M_PI * uniform01(rng);
  s.azimuth_rad = 2 * M_PI * uniform01(rng);
  s.elevation_rad = 0.4 + 0.8 * uniform01(rng);
  return s;
}

/// A RunOnFrame for a plugin library (libgraspbench_<name>.so) with its declared defaults, for a
/// plugin whose algorithm the test cannot link: a fresh object each run, as each trial makes one.
/// The library is read at the first run, so listing the tests needs no built plugin.
inline RunOnFrame plugin_run(const std::filesystem::path& library) {
  struct Loaded {
    Registry registry{std::vector<std::filesystem::path>{}};  // keeps the library loaded
    PluginInfo info;
  };
  auto loaded = std::make_shared<std::shared_ptr<Loaded>>();
  return [library, loaded](const ObjectFrame& frame, const GripperModel& gripper, std::uint64_t seed) {
    if (!*loaded) {
      auto l = std::make_shared<Loaded>();
      l->info = l->registry.load(library);
      *loaded = l;
    }
    const PluginDescriptor& d = (*loaded)->info.descriptor;
    std::unique_ptr<Plugin> object(d.create(default_params(d.params)));
    auto* synthesizer = dynamic_cast<GraspSynthesizer*>(object.get());
    if (!synthesizer) throw Error(library.string() + " does not make a grasp synthesiser");
    const GraspRequest request = make_grasp_request(frame, &gripper);
    Rng rng(seed);
    return synthesizer->synthesize(request, rng);
  };
}

/// One case of a contract, the parameter of the suites below.
template <class Case>
struct Param {
  std::shared_ptr<const GraspContract> contract;
  Case c;
  GripperModel gripper(const std::string& name) const { return load_gripper(contract->grippers_dir + "/" + name + ".yaml"); }
};

template <class Case>
void PrintTo(const Param<Case>& p, std::ostream* os) {
  if constexpr (std::is_same_v<Case, Refusal>) *os << p.c.gripper;
  else *os << p.c.name;
}

template <class Case>
std::vector<Param<Case>> params(const GraspContract& contract, std::vector<Case> GraspContract::*cases) {
  auto shared = std::make_shared<const GraspContract>(contract);
  std::vector<Param<Case>> out;
  for (const Case& c : contract.*cases) out.push_back({shared, c});
  return out;
}

template <class Case>
std::string param_name(const ::testing::TestParamInfo<Param<Case>>& info) {
  return ::testing::PrintToString(info.param);
}

inline void expect_says(const std::string& message, const std::string& says) {
  if (says.empty()) {
    EXPECT_FALSE(message.empty());
  } else {
    EXPECT_NE(message.find(says), std::string::npos) << message;
  }
}

inline void expect_approach_below(const GraspResult& r, double max_approach_z, std::uint64_t seed = 1) {
  if (max_approach_z >= 1.0) return;
  for (const Grasp& grasp : r.grasps) EXPECT_LT(grasp.approach_axis_world().z(), max_approach_z) << "seed " << seed;
}

}  // namespace graspbench::contract

class GraspRefusal : public ::testing::TestWithParam<graspbench::contract::Param<graspbench::contract::Refusal>> {};
class GraspTooWide : public ::testing::TestWithParam<graspbench::contract::Param<graspbench::contract::TooWide>> {};
class GraspClosing : public ::testing::TestWithParam<graspbench::contract::Param<graspbench::contract::Closes>> {};
class GraspProperty : public ::testing::TestWithParam<graspbench::contract::Param<graspbench::contract::Property>> {};
// A plugin may leave a list empty (the suite then has no test for it).
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GraspRefusal);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GraspTooWide);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GraspClosing);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GraspProperty);

TEST_P(GraspRefusal, RefusesTheGripper) {
  using namespace graspbench;
  const auto& p = GetParam();
  const GripperModel g = p.gripper(p.c.gripper);
  const GraspResult r = p.contract->run(make_object_frame(p.c.spec), g, 1);
  EXPECT_EQ(r.status, Status::invalid_input);
  contract::expect_says(r.message, p.c.says);
}

TEST_P(GraspTooWide, ReturnsNothingForAnObjectWiderThanTheOpening) {
  using namespace graspbench;
  const auto& p = GetParam();
  const GraspResult r = p.contract->run(make_object_frame(p.c.spec), p.gripper(p.contract->gripper), 1);
  EXPECT_EQ(r.status, Status::no_result);
  EXPECT_TRUE(r.grasps.empty());
  contract::expect_says(r.message, p.c.says);
}

TEST_P(GraspClosing, BestGraspCloses) {
  using namespace graspbench;
  const auto& p = GetParam();
  const GripperModel g = p.gripper(p.contract->gripper);
  const ObjectFrame f = make_object_frame(p.c.spec);
  const GraspResult r = p.contract->run(f, g, 1);
  ASSERT_EQ(best_closing_fault(r, p.c.spec, f, g, p.c.axis_object, p.c.closing, p.c.tol_rad(g)), "");
  contract::expect_approach_below(r, p.contract->max_approach_z);
  if (p.c.check_best) p.c.check_best(r.grasps.front(), p.c.spec, f, g);
}

// The open hand misses the whole true object (seen and unseen faces) and the table, and the object
// lies between the pads, for every grasp of every random object.
TEST_P(GraspProperty, HandClearsTheObjectAndHoldsItOverSeeds) {
  using namespace graspbench;
  using contract::Expect;
  const auto& p = GetParam();
  const GripperModel g = p.gripper(p.contract->gripper);
  int found = 0, mostly_ok = 0;
  for (std::uint64_t seed = 1; seed <= std::uint64_t(p.c.seeds); ++seed) {
    Rng rng(seed);
    const ObjectFrameSpec spec = p.c.random_spec(rng, seed);
    const ObjectFrame f = make_object_frame(spec);
    const GraspResult r = p.contract->run(f, g, seed);
    ASSERT_NE(r.status, Status::invalid_input) << "seed " << seed << " " << r.message;
    const Expect expect = p.c.expect(spec, g);
    if (expect == Expect::ok) {
      ASSERT_EQ(r.status, Status::ok) << "seed " << seed << " " << r.message;
    }
    if (expect == Expect::no_result) {
      ASSERT_EQ(r.status, Status::no_result) << "seed " << seed;
    }
    mostly_ok += expect == Expect::mostly_ok ? 1 : 0;
    found += r.grasps.empty() ? 0 : 1;
    EXPECT_EQ(first_grasp_fault(r, spec, f, g), "") << "seed " << seed;
    contract::expect_approach_below(r, p.contract->max_approach_z, seed);
  }
  EXPECT_GE(found, int(std::floor(p.c.mostly_ok_fraction * mostly_ok)));
}

/// Instantiates the four suites for the GraspContract `contract_function()` returns, under
/// `Prefix` (the plugin's CamelCase name: `ctest -R Prefix` runs them).
#define GRASPBENCH_GRASP_CONTRACT(Prefix, contract_function)                                                   \
  INSTANTIATE_TEST_SUITE_P(Prefix, GraspRefusal,                                                               \
                           ::testing::ValuesIn(::graspbench::contract::params(                                 \
                               contract_function(), &::graspbench::contract::GraspContract::refusals)),        \
                           ::graspbench::contract::param_name<::graspbench::contract::Refusal>);               \
  INSTANTIATE_TEST_SUITE_P(Prefix, GraspTooWide,                                                               \
                           ::testing::ValuesIn(::graspbench::contract::params(                                 \
                               contract_function(), &::graspbench::contract::GraspContract::too_wide)),        \
                           ::graspbench::contract::param_name<::graspbench::contract::TooWide>);               \
  INSTANTIATE_TEST_SUITE_P(Prefix, GraspClosing,                                                               \
                           ::testing::ValuesIn(::graspbench::contract::params(                                 \
                               contract_function(), &::graspbench::contract::GraspContract::closes)),          \
                           ::graspbench::contract::param_name<::graspbench::contract::Closes>);                \
  INSTANTIATE_TEST_SUITE_P(Prefix, GraspProperty,                                                              \
                           ::testing::ValuesIn(::graspbench::contract::params(                                 \
                               contract_function(), &::graspbench::contract::GraspContract::properties)),      \
                           ::graspbench::contract::param_name<::graspbench::contract::Property>)
