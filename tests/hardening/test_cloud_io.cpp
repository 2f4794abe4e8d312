// graspbench's own PCD / PLY codecs (framework/src/io/cloud_format.hpp). Files are authored here
// byte by byte from the format descriptions (PCD v0.7, PLY 1.0, liblzf), so the expected points
// are the ones written, not what the reader happens to return.
#include "test_support.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>

#include "io/cloud_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>

namespace graspbench {
namespace {

namespace fs = std::filesystem;

using test::message_of;

template <typename T>
std::string le(T v) {  // little-endian bytes of v (the test host is little-endian: x86-64, arm64)
  std::string b(sizeof(T), '\0');
  std::memcpy(&b[0], &v, sizeof(T));
  return b;
}
template <typename T>
std::string be(T v) {
  std::string b = le(v);
  return std::string(b.rbegin(), b.rend());
}

void expect_point(const PointCloud& c, std::size_t i, float x, float y, float z) {
  ASSERT_LT(i, c.size());
  EXPECT_EQ(c.points[i].x(), x) << "point " << i;
  EXPECT_EQ(c.points[i].y(), y) << "point " << i;
  EXPECT_EQ(c.points[i].z(), z) << "point " << i;
}

TEST(CloudCodec, PcdAsciiOrganizedWithExtraFieldsAndNan) {
  test::TempDir dir;
  // rgb between y and z and a 2-value field after z: the reader must pick x y z by name.
  const auto f = dir.write("a.pcd",
                           "# .PCD v0.7\nVERSION 0.7\nFIELDS x y rgb z pair\nSIZE 4 4 4 4 2\nTYPE F F U F I\n"
                           "COUNT 1 1 1 1 2\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n"
                           "0.5 -1 4278190080 2 7 -7\r\n1e-3 0 0 0 1 1\nnan nan 0 nan 0 0\n\n-0 +2.5 1 1 0 0\n");
  const PointCloud c = read_cloud(f);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_FALSE(c.has_normals());
  expect_point(c, 0, 0.5f, -1.f, 2.f);
  expect_point(c, 1, 1e-3f, 0.f, 0.f);
  EXPECT_TRUE(std::isnan(c.points[2].x()) && std::isnan(c.points[2].z()));
  expect_point(c, 3, -0.f, 2.5f, 1.f);
}

TEST(CloudCodec, PcdAsciiRowsMustMatchTheHeader) {
  test::TempDir dir;
  const std::string head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n";
  EXPECT_NE(message_of([&] { read_cloud(dir.write("short.pcd", head + "1 2 3\n4.00 5.00\n")); }).find("short.pcd:8: ascii point has 2 values"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_cloud(dir.write("few.pcd", head + "1 2 3\n\n\n\n\n\n")); }).find("holds 1 points"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_cloud(dir.write("more.pcd", head + "1 2 3\n4 5 6\n7 8 9\n")); }).find("more than the 2 points"),
            std::string::npos);
  EXPECT_NE(message_of([&] { read_cloud(dir.write("word.pcd", head + "1 2 3\n4 five 6\n")); }).find("'five' is not a number"),
            std::string::npos);
}

TEST(CloudCodec, PcdBinaryWithPclPaddingAndDoubleCoordinates) {
  test::TempDir dir;
  // PCL's binary layout of PointXYZ: x y z then 4 bytes of padding, named "_".
  std::string body;
  for (float v : {1.f, 2.f, 3.f}) body += le(v);
  body += std::string(4, '\x7f');
  for (float v : {-4.f, 5.f, 0.25f}) body += le(v);
  body += std::string(4, '\x7f');
  const auto f = dir.write("pad.pcd", "VERSION .7\nFIELDS x y z _\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 4\n"
                                      "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n" + body);
  const PointCloud c = read_cloud(f);
  ASSERT_EQ(c.size(), 2u);
  expect_point(c, 0, 1.f, 2.f, 3.f);
  expect_point(c, 1, -4.f, 5.f, 0.25f);
  // Doubles for x y z and the normal; an int before them.
  std::string d = le(std::int32_t(-9));
  for (double v : {0.125, -0.5, 1.0, 0.0, 0.0, 1.0}) d += le(v);
  const auto g = dir.write("d.pcd", "FIELDS id x y z normal_x normal_y normal_z\nSIZE 4 8 8 8 8 8 8\nTYPE I F F F F F F\n"
                                    "WIDTH 1\nPOINTS 1\nDATA binary\n" + d);
  const PointCloud e = read_cloud(g);
  expect_point(e, 0, 0.125f, -0.5f, 1.f);
  ASSERT_TRUE(e.has_normals());
  EXPECT_EQ(e.normals[0], Eigen::Vector3f(0, 0, 1));
}

TEST(CloudCodec, PcdCoordinatesMustBeOneFloatEach) {
  test::TempDir dir;
  const auto u8 = dir.write("u8.pcd", "FIELDS x y z\nSIZE 1 1 1\nTYPE U U U\nWIDTH 1\nPOINTS 1\nDATA binary\nabc");
  EXPECT_NE(message_of([&] { read_cloud(u8); }).find("'x' must be one float"), std::string::npos);
  const auto two = dir.write("two.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 2 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n");
  EXPECT_NE(message_of([&] { read_cloud(two); }).find("'x' must be one float"), std::string::npos);
  const auto dup = dir.write("dup.pcd", "FIELDS x y x z\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3 4\n");
  EXPECT_NE(message_of([&] { read_cloud(dup); }).find("'x' is listed twice"), std::string::npos);
  const auto none = dir.write("none.pcd", "FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n");
  EXPECT_NE(message_of([&] { read_cloud(none); }).find("no x/y/z fields"), std::string::npos);
}

TEST(CloudCodec, LzfLiteralsAndBackReferences) {
  using detail::lzf_decompress;
  // "abc" as a literal run (control 2 = 3 bytes), then 6 bytes copied from 3 back:
  // control (6 - 2) << 5 = 0x80, offset byte 3 - 1.
  const unsigned char short_ref[] = {2, 'a', 'b', 'c', 0x80, 2};
  unsigned char out[9];
  ASSERT_TRUE(lzf_decompress(short_ref, sizeof short_ref, out, 9));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), 9), "abcabcabc");
  // A long reference: length 7 + 91 + 2 = 100 copies of the byte 1 back (overlapping copy).
  const unsigned char long_ref[] = {0, 'z', 0xE0, 91, 0};
  unsigned char run[101];
  ASSERT_TRUE(lzf_decompress(long_ref, sizeof long_ref, run, 101));
  EXPECT_EQ(std::string(reinterpret_cast<char*>(run), 101), std::string(101, 'z'));
  // A reference before the start, a stream that stops short of the size, one that overflows it.
  const unsigned char before[] = {0, 'a', 0x80, 5};
  EXPECT_FALSE(lzf_decompress(before, sizeof before, out, 7));
  EXPECT_FALSE(lzf_decompress(short_ref, sizeof short_ref, out, 8));
  EXPECT_FALSE(lzf_decompress(short_ref, 4, out, 9));  // cut inside the reference
  const unsigned char literal_past_end[] = {5, 'a', 'b'};
  EXPECT_FALSE(lzf_decompress(literal_past_end, sizeof literal_past_end, out, 6));
}

/// A binary_compressed PCD of `points` x y z (fields one after another), LZF as literal runs.
std::string compressed_pcd(const std::vector<Eigen::Vector3f>& points) {
  std::string soa;
  for (int k = 0; k < 3; ++k)
    for (const auto& p : points) soa += le(p[k]);
  std::string lzf;
  for (std::size_t at = 0; at < soa.size(); at += 32) {
    const std::size_t n = std::min<std::size_t>(32, soa.size() - at);
    lzf += char(n - 1) + soa.substr(at, n);
  }
  return "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " + std::to_string(points.size()) + "\nHEIGHT 1\nPOINTS " +
         std::to_string(points.size()) + "\nDATA binary_compressed\n" + le(std::uint32_t(lzf.size())) +
         le(std::uint32_t(soa.size())) + lzf;
}

TEST(CloudCodec, PcdBinaryCompressedStoresFieldsOneAfterAnother) {
  test::TempDir dir;
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 5; ++i) pts.emplace_back(0.1f * i, -0.2f * i, 1.f + i);
  const PointCloud c = read_cloud(dir.write("c.pcd", compressed_pcd(pts)));
  ASSERT_EQ(c.size(), 5u);
  for (int i = 0; i < 5; ++i) expect_point(c, i, pts[i].x(), pts[i].y(), pts[i].z());
  // The size prefix must agree with the header, and the stream must decode.
  std::string bad = compressed_pcd(pts);
  bad[bad.size() - 1] ^= 0x40;  // still a literal byte: decodes, different value
  EXPECT_EQ(read_cloud(dir.write("flip.pcd", bad)).size(), 5u);
  std::string cut = compressed_pcd(pts);
  cut.resize(cut.size() - 3);
  EXPECT_NE(message_of([&] { read_cloud(dir.write("cut.pcd", cut)); }).find("exceeds the body"), std::string::npos);
  std::string claim = compressed_pcd(pts);
  claim[claim.find("POINTS 5") + 7] = '6';
  claim[claim.find("WIDTH 5") + 6] = '6';
  EXPECT_NE(message_of([&] { read_cloud(dir.write("claim.pcd", claim)); }).find("uncompressed size 60 differs"),
            std::string::npos);
}

TEST(CloudCodec, HeaderLinesOfOnlyCarriageReturnsAreBlankAndALoneOneIsRefused) {
  test::TempDir dir;
  // The fuzz finding (tests/fuzz/regressions/pcd): '\r'-only lines before the header made PCL's
  // reader fault. They are blank lines; a '\r' inside a line is a control byte.
  const std::string header = "FIELDS x y z\nSIZE 4 4 8\nTYPE F F F\nWIDTH 2\nPOINTS 2\nDATA ascii\n0 0 1\n0.1 0 1\n";
  const PointCloud c = read_cloud(dir.write("cr.pcd", "#\n\r\n\r\r\n" + header));
  ASSERT_EQ(c.size(), 2u);
  expect_point(c, 1, 0.1f, 0.f, 1.f);
  const std::string why = message_of([&] { read_cloud(dir.write("lone.pcd", "VERSION 0.7\rFIELDS x y z\n" + header)); });
  EXPECT_NE(why.find("lone.pcd:1: not a PCD header line"), std::string::npos) << why;
  std::ifstream in(fs::path(GRASPBENCH_FUZZ_DIR) / "regressions/pcd/cr_lines_before_header.pcd", std::ios::binary);
  ASSERT_TRUE(in) << "the fuzz finding is kept in tests/fuzz/regressions/pcd";
  const std::string finding((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string refused = message_of([&] { read_cloud(dir.write("finding.pcd", finding)); });
  EXPECT_NE(refused.find("finding.pcd:"), std::string::npos) << refused;
}

TEST(CloudCodec, PlyAsciiWalksOverElementsBeforeTheVertices) {
  test::TempDir dir;
  // A face element (with a list) before the vertices, normals as nx ny nz, a camera after them.
  const auto f = dir.write("a.ply", "ply\nformat ascii 1.0\ncomment x\nelement face 2\nproperty list uchar int vertex_indices\n"
                                    "element vertex 3\nproperty float x\nproperty float y\nproperty double z\n"
                                    "property float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
                                    "element camera 1\nproperty float view_px\nend_header\n"
                                    "3 0 1 2\n4 0 1 2 0\n0 0 0 0 0 1 255\n1 0 0 0 1 0 0\n0 1 0.5 1 0 0 9\n0\n");
  const PointCloud c = read_cloud(f);
  ASSERT_EQ(c.size(), 3u);
  expect_point(c, 2, 0.f, 1.f, 0.5f);
  ASSERT_TRUE(c.has_normals());
  EXPECT_EQ(c.normals[1], Eigen::Vector3f(0, 1, 0));
  const auto cut = dir.write("cut.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n"
                                        "property float x\nproperty float y\nproperty float z\nend_header\n200 1 2 3 4 5 6\n");
  EXPECT_NE(message_of([&] { read_cloud(cut); }).find("ends inside face 0"), std::string::npos);
  // PCL's writer keeps an organized size in a camera element after the vertices.
  const auto pcl = dir.write("pcl.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                                        "property float z\nelement face 0\nproperty list uchar int vertex_indices\n"
                                        "element camera 1\nproperty float view_px\nproperty int viewportx\n"
                                        "property int viewporty\nend_header\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n0 2 2\n");
  const PointCloud organized = read_cloud(pcl);
  EXPECT_EQ(organized.width, 2u);
  EXPECT_EQ(organized.height, 2u);
  expect_point(organized, 3, 1.f, 1.f, 1.f);
}

TEST(CloudCodec, PlyBinaryBigEndianOrganized) {
  test::TempDir dir;
  std::string body;
  for (int i = 0; i < 6; ++i) body += be(float(i)) + be(float(-i)) + be(float(2 * i)) + be(std::uint16_t(i));
  const auto f = dir.write("b.ply", "ply\r\nformat binary_big_endian 1.0\r\nobj_info num_cols 3\r\nobj_info num_rows 2\r\n"
                                    "element vertex 6\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
                                    "property ushort label\r\nend_header\r\n" + body);
  const PointCloud c = read_cloud(f);
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c.width, 3u);
  EXPECT_EQ(c.height, 2u);
  expect_point(c, 5, 5.f, -5.f, 10.f);
  std::string cut = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n" + std::string(20, '\0');
  EXPECT_NE(message_of([&] { read_cloud(dir.write("cut.ply", cut)); }).find("more rows than its body (20 bytes)"),
            std::string::npos);
  const auto ints = dir.write("i.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty int x\nproperty int y\n"
                                       "property int z\nend_header\n1 2 3\n");
  EXPECT_NE(message_of([&] { read_cloud(ints); }).find("'x' must be a float or double"), std::string::npos);
}

PointCloud sample_cloud(bool normals) {
  PointCloud c;
  c.width = 2;
  c.height = 3;
  for (int i = 0; i < 6; ++i) {
    c.points.emplace_back(0.01f * i, -0.02f * i, 0.5f + i);
    if (normals) c.normals.emplace_back(0.f, i % 2 ? 1.f : 0.f, i % 2 ? 0.f : 1.f);
  }
  c.points[4] = Eigen::Vector3f::Constant(std::nanf(""));  // a pixel without depth
  return c;
}

TEST(CloudCodec, WrittenCloudsReadBackBitForBit) {
  test::TempDir dir;
  for (const char* ext : {".pcd", ".ply"}) {
    for (bool normals : {false, true}) {
      SCOPED_TRACE(std::string(ext) + (normals ? " with normals" : ""));
      const PointCloud in = sample_cloud(normals);
      const fs::path file = dir.path() / (std::string("out") + ext);
      write_cloud(file, in);
      const PointCloud out = read_cloud(file);
      EXPECT_EQ(out.width, 2u);
      EXPECT_EQ(out.height, 3u);
      ASSERT_EQ(out.size(), in.size());
      EXPECT_EQ(out.has_normals(), normals);
      for (std::size_t i = 0; i < in.size(); ++i) {
        EXPECT_EQ(std::memcmp(in.points[i].data(), out.points[i].data(), 12), 0) << i;
        if (normals) {
          EXPECT_EQ(in.normals[i], out.normals[i]) << i;
        }
      }
    }
  }
  // The PCD writer's header is the PCD v0.7 one, readable by PCL and CloudCompare.
  write_cloud(dir.path() / "h.pcd", sample_cloud(false));
  std::ifstream in(dir.path() / "h.pcd", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.substr(0, text.find("DATA binary\n") + 12),
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
            "COUNT 1 1 1\nWIDTH 2\nHEIGHT 3\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA binary\n");
  EXPECT_EQ(text.size(), text.find("DATA binary\n") + 12 + 6 * 12);
}

TEST(CloudCodec, TheHostLoadsNoVtkNoPclIoAndNoAssimpToGraspACloud) {
  // Issue 10 item 14: PCL's I/O library pulled VTK into every graspbench process (~70 ms of
  // loading), and assimp was linked though only meshes need it. The executable's start path,
  // `grasp` with its plugin included, loads none of them.
  test::TempDir dir;
  PointCloud c;
  for (int i = 0; i < 400; ++i) {
    const float a = 0.0157f * i, h = 0.0002f * i;
    c.points.emplace_back(0.03f * std::cos(a), 0.03f * std::sin(a), 0.6f + h);
  }
  const fs::path cloud = dir.path() / "ring.pcd";
  write_cloud(cloud, c);
  std::string out;
  test::run_command("LD_DEBUG=libs " + test::graspbench_exe() + " grasp --cloud " + cloud.string(), &out);
  ASSERT_NE(out.find("libgraspbench.so"), std::string::npos) << "LD_DEBUG gave no library list:\n" << out.substr(0, 2000);
  EXPECT_EQ(out.find("libvtk"), std::string::npos) << "VTK is loaded at start-up";
  EXPECT_EQ(out.find("libpcl_io"), std::string::npos) << "PCL's I/O is loaded at start-up";
  EXPECT_EQ(out.find("libassimp"), std::string::npos) << "assimp is loaded without a mesh to read";
}

}  // namespace
}  // namespace graspbench
