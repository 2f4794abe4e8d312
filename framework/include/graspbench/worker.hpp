#pragma once
/// \file worker.hpp
/// Runs a unit of work in a forked worker process, so that a plugin that segfaults, aborts or
/// hangs cannot take the host down: the host learns `crashed` (with the signal) or `timed_out`
/// and goes on. The worker reports back through text lines (e.g. JSON), each delivered to the
/// host as it arrives, so a long unit can move its deadline stage by stage.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace graspbench {

/// The worker's side of the pipe.
class WorkerChannel {
 public:
  explicit WorkerChannel(int fd) : fd_(fd) {}
  explicit WorkerChannel(std::function<void(const std::string&)> sink) : sink_(std::move(sink)) {}
  /// Sends one line (a trailing newline is added; embedded newlines are replaced by spaces).
  void send(const std::string& line);

 private:
  int fd_ = -1;
  std::function<void(const std::string&)> sink_;  // in-process mode
};

struct WorkerOutcome {
  enum class Kind { exited, crashed, timed_out };
  Kind kind = Kind::exited;
  int exit_code = 0;                  ///< when exited
  int signal = 0;                     ///< when crashed
  std::vector<std::string> messages;  ///< every line the worker sent, in order
  double wall_time_s = 0.0;
};

/// "exited", "crashed", "timed_out"
const char* to_string(WorkerOutcome::Kind kind);
/// "SIGSEGV", "SIGABRT", ...
std::string signal_name(int signal);

/// A forked worker that the caller multiplexes with others (poll() on fd(), then read()), so a
/// host can keep N workers busy. run_in_worker() is one WorkerProcess waited for alone.
class WorkerProcess {
 public:
  using Clock = std::chrono::steady_clock;
  using OnMessage = std::function<std::optional<double>(const std::string&)>;
  /// Forks; the child runs `work` as in run_in_worker().
  WorkerProcess(const std::function<void(WorkerChannel&)>& work, double time_limit_s, OnMessage on_message);
  ~WorkerProcess();  ///< kills and reaps a child still running
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  int fd() const { return fd_; }
  Clock::time_point deadline() const { return deadline_; }
  /// Reads what the pipe holds and delivers complete lines; false once the pipe is closed.
  bool read();
  /// Reaps the child: kills it first when `timed_out` (or when it outlives its deadline after
  /// closing the pipe). Call once, after read() returned false or the deadline passed.
  WorkerOutcome finish(bool timed_out);

 private:
  int pid_ = -1, fd_ = -1;
  Clock::time_point start_, deadline_;
  OnMessage on_message_;
  std::string pending_;
  std::vector<std::string> messages_;
  bool finished_ = false;
};

/// Forks; the child runs `work` and exits 0 (1 when `work` throws; the exception's message is
/// sent as a last line "worker-exception: ..."). The parent enforces `time_limit_s` (wall time
/// from the start, or from the last message whose on_message returned a new limit) and kills the
/// child with SIGKILL when it is exceeded. `on_message` runs in the parent for each line.
/// When `isolate` is false, `work` runs in this process (for debugging; no crash protection).
WorkerOutcome run_in_worker(const std::function<void(WorkerChannel&)>& work, double time_limit_s,
                            const std::function<std::optional<double>(const std::string&)>& on_message = {},
                            bool isolate = true);

}  // namespace graspbench
