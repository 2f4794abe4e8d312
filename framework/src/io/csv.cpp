#include <graspbench/csv.hpp>
#include <graspbench/safe_io.hpp>

#include <exception>
#include <graspbench/error.hpp>

#include <charconv>
#include <cmath>

namespace graspbench {

std::string csv_field(std::string_view text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string_view::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string csv_field(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round trip
  return std::string(buffer, result.ptr);
}

std::string csv_field(std::int64_t value) { return std::to_string(value); }
std::string csv_field(std::uint64_t value) { return std::to_string(value); }

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header)
    : file_(file), columns_(header.size()), uncaught_at_start_(std::uncaught_exceptions()) {
  std::vector<std::string> fields;
  for (const auto& h : header) fields.push_back(csv_field(h));
  write_row(fields);
}

void CsvWriter::end_row() {
  throw_unless(row_.size() == columns_, file_.string() + ": a row of " + std::to_string(row_.size()) +
                                            " fields under a header of " + std::to_string(columns_));
  write_row(row_);
  row_.clear();
}

void CsvWriter::write_row(const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) content_ += ',';
    content_ += fields[i];
  }
  content_ += '\n';
}

void CsvWriter::close() {
  if (closed_) return;
  closed_ = true;
  // The whole file or the old one: a full disk or a crash never leaves a torn CSV behind.
  write_file_atomic(file_, content_);
}

CsvWriter::~CsvWriter() {
  // A writer abandoned by an exception writes nothing; otherwise it writes what it holds.
  if (closed_ || std::uncaught_exceptions() > uncaught_at_start_) return;
  try {
    close();
  } catch (const std::exception&) {  // a destructor cannot report; callers that care call close()
  }
}

}  // namespace graspbench
