#pragma once
// graspbench's own PCD and PLY codecs (cloud_io.cpp calls them). Strict by construction: the
// header is parsed into a layout, every count is checked against the bytes actually present
// before anything is allocated, and each value is read with a bounds-checked copy. They replace
// PCL's readers, which trust the header (a fuzzed PCD made pcl::PCDReader::read fault) and whose
// library pulls VTK into every graspbench process (~70 ms of loading before `main`).
#include <graspbench/types.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace graspbench::detail {

/// The largest cloud file read (2 GiB): far above a 4K depth frame with normals (~280 MB).
constexpr std::uintmax_t kMaxCloudFileBytes = std::uintmax_t(2) << 30;
/// At most this many fields (PCD) or properties per element (PLY).
constexpr std::size_t kMaxCloudFields = 1024;

/// One scalar column of a record: 'F' float, 'I' signed, 'U' unsigned; `size` bytes.
struct ScalarType {
  char kind = 'F';
  unsigned size = 4;
};

/// Reads one scalar of type `t` stored at `at` (little- or big-endian) as a double.
double read_scalar(const unsigned char* at, ScalarType t, bool big_endian);

/// A header line without its line end ('\n', '\r\n' or a lone '\r' counts as blank), split at
/// blanks; `end` is the offset of the next line.
struct HeaderLine {
  std::string text;
  std::vector<std::string> words;
  std::size_t end = 0;
};
/// The line starting at `pos`; false past the end of `bytes` or of the header limit (1 MiB).
bool next_header_line(const std::string& bytes, std::size_t pos, HeaderLine* out);
/// False when `text` holds control bytes other than tab (binary data read as a header line).
bool printable(const std::string& text);
/// A decimal count without sign, exponent or junk; false when not one or above `max`.
bool parse_count(const std::string& text, std::uint64_t max, std::uint64_t* value);
/// A number as an ascii body holds it ("-0.5", "1e-3", "nan", "inf"); false when not one.
bool parse_number(const char* first, const char* last, double* value);

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& problem);

/// LZF (liblzf's format, as PCD binary_compressed stores its body) into exactly `out_size` bytes;
/// false when the stream is corrupt, references before its start or does not fill `out` exactly.
bool lzf_decompress(const unsigned char* in, std::size_t in_size, unsigned char* out, std::size_t out_size);

/// The whole file `file` (`bytes`) as a cloud; Error naming the file (and the header line) when it
/// is not a well-formed PCD v0.7 / PLY 1.0 cloud with float x/y/z.
PointCloud decode_pcd(const std::filesystem::path& file, const std::string& bytes);
PointCloud decode_ply(const std::filesystem::path& file, const std::string& bytes);

/// Binary little-endian PCD / PLY of `cloud` (x y z [normal_x normal_y normal_z] as floats).
std::string encode_pcd(const PointCloud& cloud);
std::string encode_ply(const PointCloud& cloud);

}  // namespace graspbench::detail
