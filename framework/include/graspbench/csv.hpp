#pragma once
/// \file csv.hpp
/// The one CSV writer of graspbench (summary.csv, runs.csv, ...): RFC 4180 quoting, so any
/// spreadsheet or `pandas.read_csv` reads every file the same way. Format: docs/results.md.
///   - fields are separated by ',' and records end with '\n' (RFC 4180 allows LF readers);
///   - a field holding ',', '"', '\r' or '\n' (or leading/trailing space) is enclosed in '"',
///     inner '"' doubled; other fields are written as they are;
///   - reals are written in the shortest form that reads back to the same double; a non-finite
///     real is an empty field (missing), never `nan` or `inf`.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace graspbench {

/// `text` as one RFC 4180 field (quoted only when it must be).
std::string csv_field(std::string_view text);
/// A real as a field: shortest round-trip form; "" when not finite.
std::string csv_field(double value);
std::string csv_field(std::int64_t value);
inline std::string csv_field(int value) { return csv_field(static_cast<std::int64_t>(value)); }
std::string csv_field(std::uint64_t value);  ///< counts (std::size_t)
inline std::string csv_field(const char* text) { return csv_field(std::string_view(text)); }
inline std::string csv_field(const std::string& text) { return csv_field(std::string_view(text)); }
inline std::string csv_field(bool value) { return value ? "1" : "0"; }

/// Builds a CSV file row by row and writes it atomically (write_file_atomic) on close(); every
/// row must have as many fields as the header. Throws Error on a row of the wrong width and
/// IoError (path and OS error) when the file cannot be written.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header);

  /// Appends one field to the current row (converted with csv_field).
  template <class T>
  CsvWriter& operator<<(const T& value) {
    row_.push_back(csv_field(value));
    return *this;
  }
  /// Ends the current row.
  void end_row();
  /// Writes the file (temporary file + rename); called by the destructor too, which cannot
  /// throw and writes nothing while an exception unwinds.
  void close();
  ~CsvWriter();

  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

 private:
  void write_row(const std::vector<std::string>& fields);
  std::filesystem::path file_;
  std::string content_;
  std::size_t columns_;
  std::vector<std::string> row_;
  bool closed_ = false;
  int uncaught_at_start_ = 0;
};

}  // namespace graspbench
