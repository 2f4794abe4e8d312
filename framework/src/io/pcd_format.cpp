// PCD v0.7 (pointclouds.org, "The PCD file format"): a text header, then DATA ascii (one point a
// line), binary (records of the fields in header order, little-endian) or binary_compressed
// (u32 compressed size, u32 uncompressed size, then LZF of the fields stored one after another,
// each for all points). Fields named "_" are PCL's padding: sized, never read, and absent from
// the compressed layout, as PCL's writer leaves them out there.
#include "io/cloud_format.hpp"

#include <limits>

namespace graspbench::detail {

namespace fs = std::filesystem;

namespace {

struct PcdField {
  std::string name;
  ScalarType type;
  std::uint64_t count = 1;
  std::uint64_t bytes() const { return type.size * count; }
  bool padding() const { return name == "_"; }
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 0, points = 0;
  std::string data;
  std::size_t body = 0;  ///< offset of the first byte after the DATA line
  int data_line = 0;
};

/// The raw header: one vector per list line, checked against each other afterwards.
struct PcdLists {
  std::vector<std::string> names;
  std::vector<std::uint64_t> sizes, counts;
  std::vector<char> kinds;
  bool has_width = false, has_height = false, has_points = false;
};

void read_list(const fs::path& file, int line, const HeaderLine& l, std::uint64_t max, std::vector<std::uint64_t>* out) {
  out->clear();
  for (std::size_t i = 1; i < l.words.size(); ++i) {
    std::uint64_t v = 0;
    if (!parse_count(l.words[i], max, &v) || v == 0) fail(file, line, l.words[0] + " value '" + l.words[i] + "' is not valid");
    out->push_back(v);
  }
}

void read_dimension(const fs::path& file, int line, const HeaderLine& l, std::uint64_t* value) {
  if (l.words.size() != 2 || !parse_count(l.words[1], std::numeric_limits<std::uint32_t>::max(), value)) {
    fail(file, line, l.words[0] + " must be one count below 2^32");
  }
}

/// Reads header lines up to DATA into `h` and `lists`.
void parse_lines(const fs::path& file, const std::string& bytes, PcdHeader* h, PcdLists* lists) {
  HeaderLine l;
  std::size_t pos = 0;
  int line = 0;
  while (next_header_line(bytes, pos, &l)) {
    ++line;
    pos = l.end;
    if (!printable(l.text)) fail(file, line, "not a PCD header line (control bytes before DATA)");
    if (l.words.empty() || l.words[0][0] == '#') continue;
    const std::string& key = l.words[0];
    const std::size_t n = l.words.size() - 1;
    if (key == "VERSION" || key == "VIEWPOINT") continue;  // the viewpoint is not kept
    if (key == "FIELDS" || key == "COLUMNS") {
      if (n == 0 || n > kMaxCloudFields) fail(file, line, "FIELDS must list 1 to 1024 names");
      lists->names.assign(l.words.begin() + 1, l.words.end());
    } else if (key == "SIZE") {
      read_list(file, line, l, 8, &lists->sizes);
    } else if (key == "COUNT") {
      read_list(file, line, l, 1 << 20, &lists->counts);
    } else if (key == "TYPE") {
      lists->kinds.clear();
      for (std::size_t i = 1; i < l.words.size(); ++i) {
        const std::string& t = l.words[i];
        if (t != "F" && t != "I" && t != "U") fail(file, line, "TYPE '" + t + "' is not F, I or U");
        lists->kinds.push_back(t[0]);
      }
    } else if (key == "WIDTH") {
      read_dimension(file, line, l, &h->width), lists->has_width = true;
    } else if (key == "HEIGHT") {
      read_dimension(file, line, l, &h->height), lists->has_height = true;
    } else if (key == "POINTS") {
      read_dimension(file, line, l, &h->points), lists->has_points = true;
    } else if (key == "DATA") {
      if (n != 1 || (l.words[1] != "ascii" && l.words[1] != "binary" && l.words[1] != "binary_compressed")) {
        fail(file, line, "DATA must be ascii, binary or binary_compressed");
      }
      h->data = l.words[1];
      h->body = l.end;
      h->data_line = line;
      return;
    } else {
      fail(file, line, "unknown PCD header line '" + l.text.substr(0, 40) + "'");
    }
  }
  fail(file, 0, "not a PCD cloud: the header has no DATA line");
}

void build_fields(const fs::path& file, const PcdLists& lists, PcdHeader* h) {
  if (lists.names.empty()) fail(file, 0, "PCD header has no FIELDS line");
  const std::size_t n = lists.names.size();
  const std::vector<std::uint64_t> counts = lists.counts.empty() ? std::vector<std::uint64_t>(n, 1) : lists.counts;
  if (lists.sizes.size() != n || lists.kinds.size() != n || counts.size() != n) {
    fail(file, 0, "PCD header: FIELDS, SIZE, TYPE and COUNT list different numbers of entries");
  }
  std::uint64_t point_bytes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    PcdField f{lists.names[i], ScalarType{lists.kinds[i], static_cast<unsigned>(lists.sizes[i])}, counts[i]};
    const unsigned s = f.type.size;
    if (s != 1 && s != 2 && s != 4 && s != 8) fail(file, 0, "PCD header: SIZE of '" + f.name + "' must be 1, 2, 4 or 8");
    if (f.type.kind == 'F' && s != 4 && s != 8) fail(file, 0, "PCD header: float field '" + f.name + "' must have SIZE 4 or 8");
    for (const auto& g : h->fields)
      if (!f.padding() && g.name == f.name) fail(file, 0, "PCD header: field '" + f.name + "' is listed twice");
    point_bytes += f.bytes();
    h->fields.push_back(f);
  }
  if (point_bytes > (1u << 20)) fail(file, 0, "PCD header: a point of more than 1 MiB (SIZE x COUNT)");
}

void resolve_dimensions(const fs::path& file, const PcdLists& lists, PcdHeader* h) {
  if (!lists.has_width && !lists.has_height) {
    if (!lists.has_points) fail(file, 0, "PCD header has neither WIDTH/HEIGHT nor POINTS");
    h->width = h->points, h->height = 1;
  } else if (!lists.has_width) {
    fail(file, 0, "PCD header has HEIGHT but no WIDTH");
  }
  if (!lists.has_height) h->height = 1;
  if (lists.has_points && h->width * h->height != h->points) {
    fail(file, 0, "PCD header: WIDTH x HEIGHT (" + std::to_string(h->width) + " x " + std::to_string(h->height) +
                      ") differs from POINTS (" + std::to_string(h->points) + ")");
  }
  h->points = h->width * h->height;
  if (h->points > std::numeric_limits<std::uint32_t>::max()) fail(file, 0, "PCD header: more than 2^32 - 1 points");
}

PcdHeader parse_header(const fs::path& file, const std::string& bytes) {
  PcdHeader h;
  PcdLists lists;
  parse_lines(file, bytes, &h, &lists);
  build_fields(file, lists, &h);
  resolve_dimensions(file, lists, &h);
  return h;
}

/// Which values of a point become x y z (slots 0-2) and the normal (3-5).
struct Targets {
  int field[6] = {-1, -1, -1, -1, -1, -1};
  bool normals() const { return field[3] >= 0 && field[4] >= 0 && field[5] >= 0; }
};

Targets find_targets(const fs::path& file, const std::vector<PcdField>& fields) {
  static const char* const kNames[6] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  Targets t;
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (int k = 0; k < 6; ++k)
      if (fields[i].name == kNames[k]) t.field[k] = static_cast<int>(i);
  if (t.field[0] < 0 || t.field[1] < 0 || t.field[2] < 0) fail(file, 0, "cloud has no x/y/z fields");
  const int used = t.normals() ? 6 : 3;
  for (int k = 0; k < used; ++k) {
    const PcdField& f = fields[static_cast<std::size_t>(t.field[k])];
    if (f.type.kind != 'F' || f.count != 1) {
      fail(file, 0, "cloud field '" + f.name + "' must be one float (PCD: SIZE 4 or 8, TYPE F, COUNT 1)");
    }
  }
  return t;
}

std::uint64_t point_bytes(const PcdHeader& h, bool with_padding) {
  std::uint64_t b = 0;
  for (const auto& f : h.fields)
    if (with_padding || !f.padding()) b += f.bytes();
  return b;
}

/// Refuses a header announcing more points than the body can hold, before any allocation.
void check_body_size(const fs::path& file, const std::string& bytes, const PcdHeader& h) {
  const std::uint64_t body = bytes.size() - h.body;
  const std::string points = std::to_string(h.points) + " points";
  if (h.data == "ascii") {
    std::uint64_t values = 0;
    for (const auto& f : h.fields) values += f.count;
    // Each value takes at least one character and one separator (or the line end).
    if (h.points * values * 2 > body + 1) {
      fail(file, 0, "PCD header announces " + points + ", the ascii body is too short for them");
    }
  } else if (h.data == "binary") {
    if (h.points * point_bytes(h, true) > body) {
      fail(file, 0, "PCD header announces " + points + " of " + std::to_string(point_bytes(h, true)) +
                        " bytes, the body holds " + std::to_string(body) + " bytes (truncated or corrupt)");
    }
  }
}

void fill_point(const double* v, const Targets& t, std::size_t i, PointCloud* cloud) {
  cloud->points[i] = Eigen::Vector3f(float(v[0]), float(v[1]), float(v[2]));
  if (t.normals()) cloud->normals[i] = Eigen::Vector3f(float(v[3]), float(v[4]), float(v[5]));
}

void allocate(const Targets& t, std::uint64_t points, PointCloud* cloud) {
  cloud->points.resize(points);
  if (t.normals()) cloud->normals.resize(points);
}

/// The ascii body: one point a line, every value a number (PCL writes nan for a missing point).
void decode_ascii(const fs::path& file, const std::string& bytes, const PcdHeader& h, const Targets& t, PointCloud* cloud) {
  std::vector<int> slot;  // per value of a line: which target it fills, or -1
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    for (std::uint64_t c = 0; c < h.fields[i].count; ++c) {
      int s = -1;
      for (int k = 0; k < 6; ++k)
        if (t.field[k] == static_cast<int>(i) && (k < 3 || t.normals())) s = k;
      slot.push_back(s);
    }
  }
  allocate(t, h.points, cloud);
  std::uint64_t point = 0;
  int line = h.data_line;
  std::size_t pos = h.body;
  while (pos < bytes.size()) {
    ++line;
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    const char* p = bytes.data() + pos;
    const char* end = bytes.data() + eol;
    pos = eol + 1;
    double v[6] = {0, 0, 0, 0, 0, 0};
    std::size_t values = 0;
    while (true) {
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p == end) break;
      const char* token = p;
      while (p < end && *p != ' ' && *p != '\t' && *p != '\r') ++p;
      double value = 0;
      if (!parse_number(token, p, &value)) {
        fail(file, line, "ascii value '" + std::string(token, std::min<std::size_t>(p - token, 40)) + "' is not a number");
      }
      if (values < slot.size() && slot[values] >= 0) v[slot[values]] = value;
      ++values;
    }
    if (values == 0) continue;  // a blank line
    if (values != slot.size()) {
      fail(file, line, "ascii point has " + std::to_string(values) + " values, FIELDS/COUNT announce " + std::to_string(slot.size()));
    }
    if (point == h.points) fail(file, line, "ascii body holds more than the " + std::to_string(h.points) + " points announced");
    fill_point(v, t, point++, cloud);
  }
  if (point != h.points) {
    fail(file, 0, "ascii body holds " + std::to_string(point) + " points, the header announces " + std::to_string(h.points));
  }
}

/// Records of `h.points` points: field f of point i at `data + column[f] + i * step[f]`.
void decode_columns(const unsigned char* data, const PcdHeader& h, const Targets& t, const std::vector<std::uint64_t>& column,
                    const std::vector<std::uint64_t>& step, PointCloud* cloud) {
  allocate(t, h.points, cloud);
  const int used = t.normals() ? 6 : 3;
  for (std::uint64_t i = 0; i < h.points; ++i) {
    double v[6];
    for (int k = 0; k < used; ++k) {
      const auto f = static_cast<std::size_t>(t.field[k]);
      v[k] = read_scalar(data + column[f] + i * step[f], h.fields[f].type, false);
    }
    fill_point(v, t, i, cloud);
  }
}

void decode_binary(const std::string& bytes, const PcdHeader& h, const Targets& t, PointCloud* cloud) {
  std::vector<std::uint64_t> column, step(h.fields.size(), point_bytes(h, true));
  std::uint64_t offset = 0;
  for (const auto& f : h.fields) column.push_back(offset), offset += f.bytes();
  decode_columns(reinterpret_cast<const unsigned char*>(bytes.data()) + h.body, h, t, column, step, cloud);
}

std::uint32_t read_u32_le(const std::string& bytes, std::size_t at) {
  return static_cast<std::uint32_t>(read_scalar(reinterpret_cast<const unsigned char*>(bytes.data()) + at, {'U', 4}, false));
}

void decode_compressed(const fs::path& file, const std::string& bytes, const PcdHeader& h, const Targets& t, PointCloud* cloud) {
  const std::uint64_t body = bytes.size() - h.body;
  if (body < 8) fail(file, 0, "binary_compressed PCD body is shorter than its 8-byte size prefix");
  const std::uint64_t packed = read_u32_le(bytes, h.body), unpacked = read_u32_le(bytes, h.body + 4);
  const std::uint64_t expected = h.points * point_bytes(h, false);
  if (packed > body - 8) fail(file, 0, "binary_compressed PCD: compressed size exceeds the body (truncated)");
  if (unpacked != expected) {
    fail(file, 0, "binary_compressed PCD: uncompressed size " + std::to_string(unpacked) + " differs from " +
                      std::to_string(h.points) + " points x " + std::to_string(point_bytes(h, false)) + " bytes");
  }
  // One LZF back reference of 3 bytes expands to at most 264: a larger claim is corrupt, and
  // refusing it first keeps a 20-byte file from allocating gigabytes.
  if (unpacked > packed * 88) fail(file, 0, "binary_compressed PCD: uncompressed size is impossible for its compressed size");
  std::vector<unsigned char> soa(unpacked);
  if (unpacked > 0 &&
      !lzf_decompress(reinterpret_cast<const unsigned char*>(bytes.data()) + h.body + 8, packed, soa.data(), soa.size())) {
    fail(file, 0, "binary_compressed PCD: the compressed body is corrupt");
  }
  std::vector<std::uint64_t> column, step;
  std::uint64_t offset = 0;
  for (const auto& f : h.fields) {
    column.push_back(offset);
    step.push_back(f.bytes());
    if (!f.padding()) offset += f.bytes() * h.points;
  }
  decode_columns(soa.data(), h, t, column, step, cloud);
}

}  // namespace

PointCloud decode_pcd(const fs::path& file, const std::string& bytes) {
  const PcdHeader h = parse_header(file, bytes);
  const Targets t = find_targets(file, h.fields);
  check_body_size(file, bytes, h);
  PointCloud cloud;
  if (h.data == "ascii") {
    decode_ascii(file, bytes, h, t, &cloud);
  } else if (h.data == "binary") {
    decode_binary(bytes, h, t, &cloud);
  } else {
    decode_compressed(file, bytes, h, t, &cloud);
  }
  const bool organized = h.height > 1;
  cloud.width = static_cast<std::uint32_t>(organized ? h.width : h.points);
  cloud.height = static_cast<std::uint32_t>(organized ? h.height : 1);
  return cloud;
}

}  // namespace graspbench::detail
