#pragma once
/// \file gripper.hpp
/// Gripper files (configs/grippers/*.yaml), documented in docs/grippers.md.

#include <graspbench/config.hpp>
#include <graspbench/types.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace graspbench {

/// Reads a gripper file strictly (ConfigError on unknown keys or impossible dimensions).
GripperModel load_gripper(const std::filesystem::path& file);

/// The gripper file's `plugins.<plugin>` mapping, for that plugin to read strictly: its errors
/// name the gripper file, the line and `plugins.<plugin>.<key>`. nullopt when there is none.
std::optional<ConfigMap> plugin_section(const GripperModel& gripper, const std::string& plugin);

/// Sets (replaces) `plugin`'s section from YAML text, for grippers built in code (tests, tools).
/// Other copies of the model keep the sections they had.
void set_plugin_section(GripperModel* gripper, const std::string& plugin, const std::string& yaml_mapping);

}  // namespace graspbench
