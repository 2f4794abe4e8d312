#pragma once
// Helpers shared by the framework tests: temporary folders, files, the test plugin search path.
#include <graspbench/registry.hpp>
#include <graspbench/types.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace graspbench::test {

/// A fresh empty folder under the system temp dir, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// build/tests/plugins then build/plugins.
std::vector<std::filesystem::path> test_plugin_path();
/// A gripper file (under-actuated, Lacquey-Fetch-like numbers) in `dir`.
std::filesystem::path write_test_gripper(const TempDir& dir);
/// A 640x480 table frame with a box on it, written as PCD in `dir`.
std::filesystem::path write_table_cloud(const TempDir& dir);
/// Runs a shell command; returns its exit code and fills `output` with stdout+stderr.
int run_command(const std::string& command, std::string* output);
/// The graspbench executable of this build, with the test plugins on its search path.
std::string graspbench_exe();
/// What `f` throws as graspbench::Error; "" when it throws none.
std::string message_of(const std::function<void()>& f);
/// The records of a JSON-lines file (results.jsonl), one per non-empty line.
std::vector<nlohmann::json> read_jsonl(const std::filesystem::path& file);

}  // namespace graspbench::test
