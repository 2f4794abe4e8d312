// Slurm job-array scripts for a sharded sweep (graspbench/slurm.hpp, docs/cluster.md).
#include <graspbench/slurm.hpp>

#include <graspbench/error.hpp>
#include <graspbench/safe_io.hpp>

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstring>
#include <sstream>
#include <vector>

extern char** environ;

namespace graspbench {

namespace fs = std::filesystem;

namespace {

/// `text` as one word for bash, whatever it holds.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Slurm's option values go into "#SBATCH --x=value" lines, which sbatch does not unquote.
void check_directive_value(const std::string& flag, const std::string& value) {
  for (char c : value) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.' || c == ',')) {
      throw Error(flag + " '" + value + "': only letters, digits and - _ : . , are allowed");
    }
  }
}

std::string common_directives(const SlurmOptions& o) {
  std::ostringstream s;
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time_limit.empty()) s << "#SBATCH --time=" << o.time_limit << "\n";
  return s.str();
}

std::string run_flags(const SlurmOptions& o) {
  std::string flags;
  if (o.seed) flags += " --seed " + std::to_string(*o.seed);
  if (o.trials) flags += " --trials " + std::to_string(*o.trials);
  return flags;
}

std::string array_script(const SlurmOptions& o) {
  const std::string n = std::to_string(o.array_tasks);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `graspbench slurm` (docs/cluster.md): task K of the array runs shard K/" << n << " of\n"
    << "# " << o.experiment_file.string() << " into shards/K. A requeued or resubmitted task resumes its\n"
    << "# shard (run --resume): resubmit failed tasks with `sbatch --array=3,7 <this script>`.\n"
    << "#SBATCH --job-name=" << o.job_name << "-shards\n"
    << "#SBATCH --array=1-" << n << "\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --requeue\n"
    << "#SBATCH --output=" << (o.out_dir / "slurm" / "logs" / "shard-%a.out").string() << "\n"
    << common_directives(o);
  if (!o.memory.empty()) s << "#SBATCH --mem=" << o.memory << "\n";
  s << "set -u\n"
    << "k=${SLURM_ARRAY_TASK_ID:?submit this script with sbatch: it is a job array}\n"
    << "jobs=${SLURM_CPUS_PER_TASK:-" << o.cpus_per_task << "}\n"
    << "echo \"graspbench shard $k/" << n << " on $(hostname) with $jobs job(s), started $(date +%s.%N)\"\n"
    << shell_quote(o.graspbench_exe.string()) << " run " << shell_quote(o.experiment_file.string()) << " --shard \"$k/"
    << n << "\" --jobs \"$jobs\" --out " << shell_quote((o.out_dir / "shards").string()) << "/\"$k\" --resume"
    << run_flags(o) << "\n"
    << "rc=$?\n"
    << "echo \"graspbench shard $k/" << n << " ended $(date +%s.%N) with exit $rc\"\n"
    << "# Exit 1 means some records are failures (crash, timeout, error): they are written, and the\n"
    << "# merge counts them like any other record. Anything else failed the task.\n"
    << "[ \"$rc\" -le 1 ] && exit 0\n"
    << "exit \"$rc\"\n";
  return s.str();
}

std::string merge_script(const SlurmOptions& o) {
  const std::string exe = shell_quote(o.graspbench_exe.string());
  const std::string out = shell_quote(o.out_dir.string());
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `graspbench slurm` (docs/cluster.md): merges the " << o.array_tasks << " shards into the\n"
    << "# results folder once the whole array succeeded (submitted with --dependency=afterok:<array>).\n"
    << "#SBATCH --job-name=" << o.job_name << "-merge\n"
    << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << (o.out_dir / "slurm" / "logs" / "merge.out").string() << "\n"
    << common_directives(o) << (o.merge_memory.empty() ? "" : "#SBATCH --mem=" + o.merge_memory + "\n")
    << "set -euo pipefail\n"
    << "shards=()\n"
    << "for k in $(seq 1 " << o.array_tasks << "); do shards+=(" << shell_quote((o.out_dir / "shards").string())
    << "/\"$k\"); done\n"
    << exe << " merge \"${shards[@]}\" --out " << out << " --overwrite\n"
    << exe << " report " << out << "\n";
  return s.str();
}

void write_script(const fs::path& file, const std::string& text) {
  write_file_atomic(file, text);
  if (::chmod(file.c_str(), 0755) != 0) throw IoError(os_error(file, "making the script executable"));
}

/// Runs `argv` (looked up on PATH) and returns its standard output; throws Error with its
/// output when it cannot start or exits non-zero.
std::string run_program(const std::vector<std::string>& argv) {
  int out_pipe[2];
  if (::pipe(out_pipe) != 0) throw Error("cannot create a pipe to run " + argv.front());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_pipe[1]);
  std::string output;
  char buffer[4096];
  for (ssize_t n; (n = ::read(out_pipe[0], buffer, sizeof buffer)) > 0;) output.append(buffer, static_cast<std::size_t>(n));
  ::close(out_pipe[0]);
  if (spawned != 0) throw Error(argv.front() + " could not be started (" + std::strerror(spawned) + "): is Slurm's client on PATH?");
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw Error(argv.front() + " failed: " + output);
  return output;
}

/// The job id in `sbatch --parsable` output ("<id>" or "<id>;<cluster>").
std::string parsable_job_id(const std::string& output) {
  std::string id = output.substr(0, output.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw Error("sbatch --parsable printed no job id: " + output);
  }
  return id;
}

}  // namespace

SlurmScripts write_slurm_scripts(SlurmOptions o) {
  if (o.array_tasks < 1) throw Error("--array " + std::to_string(o.array_tasks) + ": needs at least one task");
  if (o.cpus_per_task < 1) throw Error("--cpus-per-task " + std::to_string(o.cpus_per_task) + ": needs at least 1");
  check_directive_value("--partition", o.partition);
  check_directive_value("--time", o.time_limit);
  check_directive_value("--mem", o.memory);
  check_directive_value("--merge-mem", o.merge_memory);
  check_directive_value("job name", o.job_name);
  o.experiment_file = fs::absolute(o.experiment_file).lexically_normal();
  o.out_dir = fs::absolute(o.out_dir).lexically_normal();
  // The logs' paths go into #SBATCH lines, which sbatch splits at white space and never unquotes.
  for (char c : o.out_dir.string()) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '"' || c == '\'' || c == '\\') {
      throw Error("--out " + o.out_dir.string() + ": a Slurm output folder cannot hold white space or quotes");
    }
  }
  if (o.graspbench_exe.empty()) o.graspbench_exe = fs::read_symlink("/proc/self/exe");
  std::error_code ec;
  fs::create_directories(o.out_dir / "slurm" / "logs", ec);
  if (ec) throw IoError((o.out_dir / "slurm" / "logs").string() + ": creating the folder failed: " + ec.message());
  SlurmScripts scripts{o.out_dir / "slurm" / "array.sbatch", o.out_dir / "slurm" / "merge.sbatch"};
  write_script(scripts.array_script, array_script(o));
  write_script(scripts.merge_script, merge_script(o));
  return scripts;
}

SlurmSubmission submit_slurm_scripts(const SlurmScripts& scripts) {
  SlurmSubmission s;
  s.array_job_id = parsable_job_id(run_program({"sbatch", "--parsable", scripts.array_script.string()}));
  s.merge_job_id = parsable_job_id(run_program(
      {"sbatch", "--parsable", "--dependency=afterok:" + s.array_job_id, scripts.merge_script.string()}));
  return s;
}

}  // namespace graspbench
