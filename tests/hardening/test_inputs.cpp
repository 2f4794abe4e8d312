// Readers: random, truncated or oversized files, folders in place of files, and the object
// part checks. Each case must end in an Error naming the file (CLI: exit 2), never a signal.
#include "test_support.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/grasp_io.hpp>
#include <graspbench/gripper.hpp>
#include <graspbench/mesh.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace graspbench {
namespace {

namespace fs = std::filesystem;
using test::run_command;

/// `count` bytes of a fixed-seed generator (the test must see the same bytes every run).
std::string random_bytes(std::size_t count, unsigned seed) {
  std::mt19937 gen(seed);
  std::string bytes(count, '\0');
  for (auto& b : bytes) b = static_cast<char>(gen() & 0xff);
  return bytes;
}

using test::message_of;

/// The CLI's answer to an experiment whose sensor replays `cloud`.
int validate_cloud(const test::TempDir& dir, const fs::path& cloud, std::string* out) {
  const auto exp = dir.write("c.yaml", "name: c\npipeline:\n  sensor: {plugin: pcd_file, params: {path: " +
                                           cloud.string() + "}}\n");
  return run_command(test::graspbench_exe() + " validate " + exp.string(), out);
}

TEST(HardenedInputs, RandomBytesAsPcdAreAnErrorNamingTheFile) {
  test::TempDir dir;
  const std::string valid_first_line = "# .PCD v0.7 - Point Cloud Data file format\n";
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (const std::string& prefix : {std::string(), valid_first_line}) {
      const auto file = dir.write("noise.pcd", prefix + random_bytes(4096, seed));
      EXPECT_NE(message_of([&] { read_cloud(file); }).find("noise.pcd"), std::string::npos) << "seed " << seed;
    }
  }
  std::string out;
  EXPECT_EQ(validate_cloud(dir, dir.write("noise.pcd", valid_first_line + random_bytes(4096, 7)), &out), 2) << out;
  EXPECT_NE(out.find("noise.pcd"), std::string::npos) << out;
}

TEST(HardenedInputs, RandomBytesAsPlyAreAnError) {
  test::TempDir dir;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto file = dir.write("noise.ply", "ply\nformat binary_little_endian 1.0\n" + random_bytes(2048, seed));
    EXPECT_NE(message_of([&] { read_cloud(file); }).find("noise.ply"), std::string::npos) << "seed " << seed;
  }
}

TEST(HardenedInputs, AFolderNamedLikeAFileIsRefusedAtOnce) {
  test::TempDir dir;
  for (const char* name : {"x.pcd", "x.ply", "mesh.obj", "grasps.json"}) fs::create_directories(dir.path() / name);
  EXPECT_NE(message_of([&] { read_cloud(dir.path() / "x.pcd"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(message_of([&] { read_cloud(dir.path() / "x.ply"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(message_of([&] { load_mesh(dir.path() / "mesh.obj"); }).find("is a folder"), std::string::npos);
  EXPECT_NE(message_of([&] { read_grasp_file(dir.path() / "grasps.json"); }).find("is a folder"), std::string::npos);
  std::string out;
  EXPECT_EQ(validate_cloud(dir, dir.path() / "x.pcd", &out), 2) << out;  // was an endless loop
  EXPECT_NE(out.find("is a folder"), std::string::npos) << out;
}

TEST(HardenedInputs, HeaderAnnouncingMorePointsThanTheBodyHolds) {
  test::TempDir dir;
  const std::string header = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  // 4e9 points of 12 bytes cannot be in a 48-byte body: refused before any allocation.
  const auto huge = dir.write("huge.pcd", header + "WIDTH 4000000000\nHEIGHT 1\nPOINTS 4000000000\nDATA binary\n" +
                                              std::string(48, '\0'));
  const std::string why = message_of([&] { read_cloud(huge); });
  EXPECT_NE(why.find("huge.pcd"), std::string::npos) << why;
  EXPECT_NE(why.find("4000000000 points"), std::string::npos) << why;
  // The same header with a body of exactly 4 points of 12 bytes is read.
  const auto four = dir.write("four.pcd", header + "WIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary\n" + std::string(48, '\0'));
  EXPECT_EQ(read_cloud(four).size(), 4u);
  // A coordinate stored in one byte would be read past its end by the conversion.
  const auto narrow = dir.write("narrow.pcd", "FIELDS x y z\nSIZE 1 1 1\nTYPE U U U\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                              "POINTS 2\nDATA binary\n" + std::string(6, '\0'));
  EXPECT_NE(message_of([&] { read_cloud(narrow); }).find("must be one float"), std::string::npos);
}

TEST(HardenedInputs, AListOrMappingAsAKeyIsAnErrorNamingFileAndLine) {
  // Fuzz finding (tests/fuzz/regressions/gripper): yaml-cpp's own bad-conversion exception
  // escaped from the unknown-key check, naming no file.
  test::TempDir dir;
  const auto list_key = dir.write("g.yaml", "name: g\nmount: {xyz: [0, 0, 0.18], [0, 0, 1], rpy: [0, 0, 0]}\n");
  const std::string why = message_of([&] { load_gripper(list_key); });
  EXPECT_NE(why.find("g.yaml:2"), std::string::npos) << why;
  EXPECT_NE(why.find("a key must be a plain name"), std::string::npos) << why;
  const auto map_key = dir.write("o.yaml", "name: o\n? {a: 1}\n: 2\n");
  EXPECT_NE(message_of([&] { load_object(map_key); }).find("o.yaml:2"), std::string::npos);
  // Aliases of aliases: 9 levels of 10 make 10^9 values out of a few hundred bytes.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 10; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) bomb += ", " + p;
    bomb += "]\n";
  }
  EXPECT_NE(message_of([&] { load_object(dir.write("bomb.yaml", bomb)); }).find("more than 10^6 values"), std::string::npos);
}

TEST(HardenedInputs, AMeshThatMakesAssimpAbortIsAnErrorNotADeadHost) {
  // Fuzz finding (tests/fuzz/regressions/mesh): this 40-byte OFF trips an assertion in assimp's
  // triangulation, which aborts the process. Meshes are read in a child process now.
  test::TempDir dir;
  const auto off = dir.write("tri.off", "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 5 1\n3 03");
  const std::string why = message_of([&] { load_mesh(off); });
  EXPECT_NE(why.find("tri.off"), std::string::npos) << why;
  EXPECT_NE(why.find("assimp crashed reading it (signal 6"), std::string::npos) << why;
  // The same reader still reads a good mesh, groups included, after the failure.
  const auto tet = dir.write("tet.obj", "o body\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const Mesh mesh = load_mesh(tet);
  EXPECT_EQ(mesh.vertices_m.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 4u);
}

/// A closed tetrahedron in one OBJ group `o body` (1 m edges).
fs::path write_tetrahedron(const test::TempDir& dir) {
  return dir.write("tet.obj", "o body\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
}

TEST(HardenedInputs, ObjectPartsMustNameMeshGroupsFromTheFirstOn) {
  test::TempDir dir;
  write_tetrahedron(dir);
  const std::string head = "name: tet\nmesh: tet.obj\nmass_kg: 0.1\nfriction: 0.5\n";
  const auto typo = dir.write("typo.yaml", head + "parts:\n  - {name: bodyy}\n");
  EXPECT_NE(message_of([&] { load_object(typo); }).find("part 'bodyy' names no group"), std::string::npos);
  const auto hidden = dir.write("hidden.yaml", head + "parts:\n  - {name: body, transparent_to_depth: true}\n");
  EXPECT_NE(message_of([&] { load_object(hidden); }).find("every part is transparent_to_depth"), std::string::npos);
  const auto good = dir.write("good.yaml", head + "parts:\n  - {name: body}\n");
  EXPECT_EQ(load_object(good).parts.size(), 1u);
}

}  // namespace
}  // namespace graspbench
