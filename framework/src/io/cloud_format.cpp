// Pieces shared by the PCD and PLY codecs (cloud_format.hpp): header lines, counts, numbers,
// scalars, LZF, and the writers.
#include "io/cloud_format.hpp"

#include <graspbench/error.hpp>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>
#include <sstream>

namespace graspbench::detail {

namespace fs = std::filesystem;

namespace {
constexpr std::size_t kMaxHeaderBytes = 1 << 20;

bool host_is_big_endian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

template <typename T>
double as_double(const unsigned char* bytes) {
  T v;
  std::memcpy(&v, bytes, sizeof(T));
  return static_cast<double>(v);
}
}  // namespace

void fail(const fs::path& file, int line, const std::string& problem) {
  throw Error(file.string() + (line > 0 ? ":" + std::to_string(line) : "") + ": " + problem);
}

double read_scalar(const unsigned char* at, ScalarType t, bool big_endian) {
  unsigned char b[8];
  std::memcpy(b, at, t.size);
  if (big_endian != host_is_big_endian()) std::reverse(b, b + t.size);
  switch (t.kind) {
    case 'F': return t.size == 4 ? as_double<float>(b) : as_double<double>(b);
    case 'I':
      switch (t.size) {
        case 1: return as_double<std::int8_t>(b);
        case 2: return as_double<std::int16_t>(b);
        case 4: return as_double<std::int32_t>(b);
        default: return as_double<std::int64_t>(b);
      }
    default:
      switch (t.size) {
        case 1: return as_double<std::uint8_t>(b);
        case 2: return as_double<std::uint16_t>(b);
        case 4: return as_double<std::uint32_t>(b);
        default: return as_double<std::uint64_t>(b);
      }
  }
}

bool next_header_line(const std::string& bytes, std::size_t pos, HeaderLine* out) {
  if (pos >= bytes.size() || pos >= kMaxHeaderBytes) return false;
  std::size_t nl = bytes.find('\n', pos);
  if (nl == std::string::npos) nl = bytes.size();
  if (nl - pos > kMaxHeaderBytes) return false;
  out->text = bytes.substr(pos, nl - pos);
  // A lone '\r' (old Mac line end) is no line end here: the line holds a control byte and is
  // refused by printable(), except a line of only '\r's, which is blank.
  while (!out->text.empty() && out->text.back() == '\r') out->text.pop_back();
  out->end = std::min(nl + 1, bytes.size());
  out->words.clear();
  std::istringstream words(out->text);
  for (std::string w; words >> w;) out->words.push_back(w);
  return true;
}

bool printable(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return c >= 0x20 || c == '\t'; });
}

bool parse_count(const std::string& text, std::uint64_t max, std::uint64_t* value) {
  if (text.empty() || text.size() > 20) return false;
  std::uint64_t v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return false;
    v = v * 10 + digit;
  }
  if (v > max) return false;
  *value = v;
  return true;
}

bool parse_number(const char* first, const char* last, double* value) {
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  // from_chars: locale-independent, no allocation, and it must consume the whole token.
  const auto r = std::from_chars(first, last, *value);
  return r.ec == std::errc() && r.ptr == last;
}

bool lzf_decompress(const unsigned char* in, std::size_t in_size, unsigned char* out, std::size_t out_size) {
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    std::size_t ctrl = in[ip++];
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (len > in_size - ip || len > out_size - op) return false;
      std::memcpy(out + op, in + ip, len);
      op += len;
      ip += len;
      continue;
    }
    // A back reference: length in the top 3 bits (7: one more length byte), offset in 13 bits.
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) return false;
      len += in[ip++];
    }
    len += 2;
    if (ip >= in_size) return false;
    const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
    if (back > op || len > out_size - op) return false;
    for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];  // may overlap itself
  }
  return op == out_size;
}

namespace {
void put_float(std::string* out, float v) {
  unsigned char b[4];
  std::memcpy(b, &v, 4);
  if (host_is_big_endian()) std::reverse(b, b + 4);
  out->append(reinterpret_cast<const char*>(b), 4);
}

std::string float_body(const PointCloud& cloud) {
  const bool normals = cloud.has_normals();
  std::string body;
  body.reserve(cloud.size() * (normals ? 24 : 12));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (int k = 0; k < 3; ++k) put_float(&body, cloud.points[i][k]);
    if (normals)
      for (int k = 0; k < 3; ++k) put_float(&body, cloud.normals[i][k]);
  }
  return body;
}

std::uint32_t layout_width(const PointCloud& c) {
  return c.organized() ? c.width : static_cast<std::uint32_t>(c.size());
}
std::uint32_t layout_height(const PointCloud& c) { return c.organized() ? c.height : 1; }
}  // namespace

std::string encode_pcd(const PointCloud& cloud) {
  const bool n = cloud.has_normals();
  std::ostringstream h;
  h << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z" << (n ? " normal_x normal_y normal_z" : "")
    << "\nSIZE 4 4 4" << (n ? " 4 4 4" : "") << "\nTYPE F F F" << (n ? " F F F" : "") << "\nCOUNT 1 1 1"
    << (n ? " 1 1 1" : "") << "\nWIDTH " << layout_width(cloud) << "\nHEIGHT " << layout_height(cloud)
    << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.size() << "\nDATA binary\n";
  return h.str() + float_body(cloud);
}

std::string encode_ply(const PointCloud& cloud) {
  const bool n = cloud.has_normals();
  std::ostringstream h;
  // obj_info num_cols / num_rows: how PCL's PLY writer records an organized cloud.
  h << "ply\nformat binary_little_endian 1.0\ncomment graspbench\nobj_info num_cols " << layout_width(cloud)
    << "\nobj_info num_rows " << layout_height(cloud) << "\nelement vertex " << cloud.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n"
    << (n ? "property float normal_x\nproperty float normal_y\nproperty float normal_z\n" : "") << "end_header\n";
  return h.str() + float_body(cloud);
}

}  // namespace graspbench::detail
