#include "test_support.hpp"

#include <graspbench/cloud_io.hpp>
#include <graspbench/error.hpp>
#include <graspbench/synthetic.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <sys/wait.h>

namespace graspbench::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::random_device entropy;  // only names the folder; never feeds a result
  path_ = fs::temp_directory_path() / ("graspbench_test_" + std::to_string(entropy()));
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, const std::string& text) const {
  const fs::path file = path_ / name;
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

std::vector<fs::path> test_plugin_path() {
  return {fs::path(GRASPBENCH_BINARY_DIR) / "tests" / "plugins", fs::path(GRASPBENCH_BINARY_DIR) / "plugins"};
}

fs::path write_test_gripper(const TempDir& dir) {
  return dir.write("gripper.yaml", R"(name: test_fetch
type: under_actuated
provenance: "test numbers"
plugins: {cshape: {r1_m: 0.05, r2_m: 0.08}}
fingers: {count: 2, thickness_m: 0.015, width_m: 0.03, proximal_length_m: 0.05, distal_length_m: 0.04, max_opening_m: 0.10, max_grip_force_n: 40}
palm: {size_m: [0.08, 0.1, 0.05], offset_m: 0.05}
mass_kg: 0.6
mount: {xyz: [0, 0, 0.12]}
)");
}

fs::path write_table_cloud(const TempDir& dir) {
  const fs::path file = dir.path() / "table.pcd";
  write_cloud(file, make_table_frame(TableFrameSpec{}).cloud_camera);
  return file;
}

int run_command(const std::string& command, std::string* output) {
  output->clear();
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) *output += buffer.data();
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string graspbench_exe() {
  return "GRASPBENCH_PLUGIN_PATH=" + std::string(GRASPBENCH_BINARY_DIR) + "/tests/plugins " +
         std::string(GRASPBENCH_BINARY_DIR) + "/bin/graspbench";
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

std::vector<nlohmann::json> read_jsonl(const fs::path& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace graspbench::test
