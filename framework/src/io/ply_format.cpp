// PLY 1.0 (Greg Turk's description): a text header of elements and their properties, then the
// rows of each element in header order, ascii (whitespace-separated) or binary of either byte
// order; a list property is a count followed by that many items. The cloud is the `vertex`
// element; elements before it are walked over, those after it are not read. An organized cloud's
// size comes from `obj_info num_cols / num_rows`, as PCL's PLY writer records it.
#include "io/cloud_format.hpp"

#include <limits>
#include <map>

namespace graspbench::detail {

namespace fs = std::filesystem;

namespace {

struct PlyProperty {
  std::string name;
  ScalarType type;
  bool list = false;
  ScalarType count_type;  ///< of a list's length
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  /// Fewest body bytes one row can take: binary, fixed sizes and list counts; ascii, one
  /// character and one separator per property.
  std::uint64_t min_row_bytes(bool ascii) const {
    std::uint64_t b = 0;
    for (const auto& p : properties) b += ascii ? 2 : (p.list ? p.count_type.size : p.type.size);
    return b;
  }
};

struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::uint64_t cols = 0, rows = 0;  ///< obj_info num_cols / num_rows, 0 when absent
  std::size_t body = 0;
  bool ascii() const { return format == "ascii"; }
  bool big_endian() const { return format == "binary_big_endian"; }
};

bool scalar_type(const std::string& name, ScalarType* t) {
  static const std::map<std::string, ScalarType> types = {
      {"char", {'I', 1}},  {"int8", {'I', 1}},   {"uchar", {'U', 1}},  {"uint8", {'U', 1}},   {"short", {'I', 2}},
      {"int16", {'I', 2}}, {"ushort", {'U', 2}}, {"uint16", {'U', 2}}, {"int", {'I', 4}},     {"int32", {'I', 4}},
      {"uint", {'U', 4}},  {"uint32", {'U', 4}}, {"float", {'F', 4}},  {"float32", {'F', 4}}, {"double", {'F', 8}},
      {"float64", {'F', 8}}};
  const auto it = types.find(name);
  if (it == types.end()) return false;
  *t = it->second;
  return true;
}

void parse_property(const fs::path& file, int line, const HeaderLine& l, PlyHeader* h) {
  if (h->elements.empty()) fail(file, line, "PLY property before any element");
  PlyElement& e = h->elements.back();
  PlyProperty p;
  if (l.words.size() == 5 && l.words[1] == "list") {
    if (!scalar_type(l.words[2], &p.count_type) || p.count_type.kind == 'F' || !scalar_type(l.words[3], &p.type)) {
      fail(file, line, "PLY list property needs an integer count type and a scalar item type");
    }
    p.list = true;
    p.name = l.words[4];
  } else if (l.words.size() == 3 && scalar_type(l.words[1], &p.type)) {
    p.name = l.words[2];
  } else {
    fail(file, line, "PLY property line must be 'property <type> <name>' or 'property list <type> <type> <name>'");
  }
  if (e.properties.size() >= kMaxCloudFields) fail(file, line, "PLY element has more than 1024 properties");
  e.properties.push_back(p);
}

void parse_obj_info(const HeaderLine& l, PlyHeader* h) {
  std::uint64_t v = 0;
  if (l.words.size() != 3 || !parse_count(l.words[2], std::numeric_limits<std::uint32_t>::max(), &v)) return;
  if (l.words[1] == "num_cols") h->cols = v;
  if (l.words[1] == "num_rows") h->rows = v;
}

void parse_header_line(const fs::path& file, int line, const HeaderLine& l, PlyHeader* h) {
  const std::string& key = l.words[0];
  if (key == "comment") return;
  if (key == "obj_info") return parse_obj_info(l, h);
  if (key == "format") {
    if (l.words.size() != 3 || l.words[2] != "1.0" ||
        (l.words[1] != "ascii" && l.words[1] != "binary_little_endian" && l.words[1] != "binary_big_endian")) {
      fail(file, line, "PLY format must be 'ascii|binary_little_endian|binary_big_endian 1.0'");
    }
    h->format = l.words[1];
  } else if (key == "element") {
    PlyElement e;
    if (l.words.size() != 3 || !parse_count(l.words[2], std::numeric_limits<std::uint32_t>::max(), &e.count)) {
      fail(file, line, "PLY element line must be 'element <name> <count below 2^32>'");
    }
    e.name = l.words[1];
    if (h->elements.size() >= kMaxCloudFields) fail(file, line, "PLY header has more than 1024 elements");
    h->elements.push_back(e);
  } else if (key == "property") {
    parse_property(file, line, l, h);
  } else {
    fail(file, line, "unknown PLY header line '" + l.text.substr(0, 40) + "'");
  }
}

PlyHeader parse_header(const fs::path& file, const std::string& bytes) {
  PlyHeader h;
  HeaderLine l;
  int line = 0;
  std::size_t pos = 0;
  while (next_header_line(bytes, pos, &l)) {
    ++line;
    pos = l.end;
    if (!printable(l.text)) fail(file, line, "not a PLY header line (control bytes before end_header)");
    if (line == 1) {
      if (l.text != "ply") fail(file, line, "not a PLY cloud (first line is not 'ply')");
      continue;
    }
    if (l.words.empty()) continue;
    if (l.words[0] == "end_header") {
      if (h.format.empty()) fail(file, 0, "PLY header has no format line");
      h.body = l.end;
      return h;
    }
    parse_header_line(file, line, l, &h);
  }
  fail(file, 0, "not a PLY cloud: the header has no end_header line");
}

/// Which properties of a vertex row become x y z (slots 0-2) and the normal (3-5).
struct Targets {
  int property[6] = {-1, -1, -1, -1, -1, -1};
  bool normals() const { return property[3] >= 0 && property[4] >= 0 && property[5] >= 0; }
};

Targets find_targets(const fs::path& file, const PlyElement& vertex) {
  static const char* const kNames[6] = {"x", "y", "z", "normal_x", "normal_y", "normal_z"};
  static const char* const kShort[6] = {"x", "y", "z", "nx", "ny", "nz"};
  Targets t;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i)
    for (int k = 0; k < 6; ++k)
      if (vertex.properties[i].name == kNames[k] || vertex.properties[i].name == kShort[k]) t.property[k] = int(i);
  if (t.property[0] < 0 || t.property[1] < 0 || t.property[2] < 0) fail(file, 0, "cloud has no x/y/z fields");
  for (int k = 0; k < (t.normals() ? 6 : 3); ++k) {
    const PlyProperty& p = vertex.properties[static_cast<std::size_t>(t.property[k])];
    if (p.list || p.type.kind != 'F') fail(file, 0, "PLY vertex property '" + p.name + "' must be a float or double");
  }
  return t;
}

/// Reads the body value by value; the one place that knows ascii from binary.
class BodyReader {
 public:
  BodyReader(const fs::path& file, const std::string& bytes, const PlyHeader& h)
      : file_(file), bytes_(bytes), pos_(h.body), ascii_(h.ascii()), big_endian_(h.big_endian()) {}

  /// Where an error happened: "vertex 12" (element and row), built only when one is raised.
  struct Where {
    const std::string& element;
    std::uint64_t row;
    std::string text() const { return element + " " + std::to_string(row); }
  };

  double scalar(ScalarType t, const Where& where) {
    if (ascii_) return token(where);
    if (t.size > bytes_.size() - pos_) fail(file_, 0, "PLY body ends inside " + where.text() + " (truncated)");
    const double v = read_scalar(reinterpret_cast<const unsigned char*>(bytes_.data()) + pos_, t, big_endian_);
    pos_ += t.size;
    return v;
  }

  /// Walks over one list property's count and items.
  void skip_list(const PlyProperty& p, const Where& where) {
    const double n = scalar(p.count_type, where);
    // The range test first: converting a double beyond 2^64 (an ascii "1e300") is undefined.
    if (!(n >= 0 && n <= 4294967295.0) || n != static_cast<double>(static_cast<std::uint64_t>(n))) {
      fail(file_, 0, "PLY list length in " + where.text() + " is not a count");
    }
    const auto items = static_cast<std::uint64_t>(n);
    if (!ascii_) {
      if (items > (bytes_.size() - pos_) / p.type.size) fail(file_, 0, "PLY body ends inside " + where.text() + " (truncated)");
      pos_ += items * p.type.size;
      return;
    }
    for (std::uint64_t i = 0; i < items; ++i) token(where);
  }

 private:
  double token(const Where& where) {
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (pos_ < bytes_.size() && blank(bytes_[pos_])) ++pos_;
    const std::size_t first = pos_;
    while (pos_ < bytes_.size() && !blank(bytes_[pos_])) ++pos_;
    if (first == pos_) fail(file_, 0, "PLY body ends inside " + where.text() + " (truncated)");
    double v = 0;
    if (!parse_number(bytes_.data() + first, bytes_.data() + pos_, &v)) {
      fail(file_, 0, "PLY value '" + bytes_.substr(first, std::min<std::size_t>(pos_ - first, 40)) + "' in " + where.text() +
                         " is not a number");
    }
    return v;
  }

  const fs::path& file_;
  const std::string& bytes_;
  std::size_t pos_;
  bool ascii_, big_endian_;
};

/// Reads one row of `e`; `values` (one per property, lists give 0) may be null.
void read_row(BodyReader& body, const PlyElement& e, std::uint64_t row, double* values) {
  const BodyReader::Where where{e.name, row};
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const PlyProperty& p = e.properties[i];
    if (p.list) {
      body.skip_list(p, where);
    } else {
      const double v = body.scalar(p.type, where);
      if (values) values[i] = v;
    }
  }
}

/// Refuses a header announcing more rows than the body can hold, before any allocation.
void check_body_size(const fs::path& file, const std::string& bytes, const PlyHeader& h) {
  std::uint64_t need = 0;
  for (const auto& e : h.elements) {
    if (e.properties.empty() && e.count > 0) fail(file, 0, "PLY element '" + e.name + "' has rows but no properties");
    need += e.count * e.min_row_bytes(h.ascii());
  }
  // An ascii body may leave out the separator after its last value.
  if (need > bytes.size() - h.body + (h.ascii() ? 1 : 0)) {
    fail(file, 0, "PLY header announces more rows than its body (" + std::to_string(bytes.size() - h.body) +
                      " bytes) can hold (truncated or corrupt)");
  }
}

/// PCL's PLY writer stores an organized cloud's size as viewportx / viewporty of a `camera`
/// element after the vertices; reads them when there is one (the rows before it are walked).
void read_pcl_camera(BodyReader& body, const PlyHeader& h, std::size_t vertex, std::uint64_t* cols, std::uint64_t* rows) {
  auto index_of = [](const PlyElement& e, const std::string& name) {
    for (std::size_t i = 0; i < e.properties.size(); ++i)
      if (e.properties[i].name == name && !e.properties[i].list) return static_cast<int>(i);
    return -1;
  };
  std::size_t camera = vertex + 1;
  while (camera < h.elements.size() && h.elements[camera].name != "camera") ++camera;
  if (camera == h.elements.size() || h.elements[camera].count == 0) return;
  const PlyElement& e = h.elements[camera];
  const int x = index_of(e, "viewportx"), y = index_of(e, "viewporty");
  if (x < 0 || y < 0) return;
  for (std::size_t k = vertex + 1; k < camera; ++k)
    for (std::uint64_t r = 0; r < h.elements[k].count; ++r) read_row(body, h.elements[k], r, nullptr);
  std::vector<double> row(e.properties.size());
  read_row(body, e, 0, row.data());
  const double c = row[static_cast<std::size_t>(x)], r = row[static_cast<std::size_t>(y)];
  if (c >= 1 && r >= 1 && c <= 4294967295.0 && r <= 4294967295.0) {
    *cols = static_cast<std::uint64_t>(c);
    *rows = static_cast<std::uint64_t>(r);
  }
}

}  // namespace

PointCloud decode_ply(const fs::path& file, const std::string& bytes) {
  const PlyHeader h = parse_header(file, bytes);
  check_body_size(file, bytes, h);
  std::size_t v = 0;
  while (v < h.elements.size() && h.elements[v].name != "vertex") ++v;
  if (v == h.elements.size()) fail(file, 0, "PLY cloud has no vertex element");
  const PlyElement& vertex = h.elements[v];
  const Targets t = find_targets(file, vertex);
  BodyReader body(file, bytes, h);
  for (std::size_t e = 0; e < v; ++e)
    for (std::uint64_t r = 0; r < h.elements[e].count; ++r) read_row(body, h.elements[e], r, nullptr);
  PointCloud cloud;
  cloud.points.resize(vertex.count);
  if (t.normals()) cloud.normals.resize(vertex.count);
  std::vector<double> row(vertex.properties.size());
  auto at = [&](int k) { return static_cast<float>(row[static_cast<std::size_t>(t.property[k])]); };
  for (std::uint64_t i = 0; i < vertex.count; ++i) {
    read_row(body, vertex, i, row.data());
    cloud.points[i] = Eigen::Vector3f(at(0), at(1), at(2));
    if (t.normals()) cloud.normals[i] = Eigen::Vector3f(at(3), at(4), at(5));
  }
  std::uint64_t cols = h.cols, rows = h.rows;
  if (cols == 0 && rows == 0) read_pcl_camera(body, h, v, &cols, &rows);
  const bool organized = rows > 1 && cols * rows == vertex.count;
  cloud.width = static_cast<std::uint32_t>(organized ? cols : vertex.count);
  cloud.height = static_cast<std::uint32_t>(organized ? rows : 1);
  return cloud;
}

}  // namespace graspbench::detail
