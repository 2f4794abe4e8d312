#include <graspbench/worker.hpp>

#include <poll.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace graspbench {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;  // the host is gone; nothing useful left to do
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}
}  // namespace

void WorkerChannel::send(const std::string& line) {
  std::string text = line;
  for (char& c : text)
    if (c == '\n') c = ' ';
  if (sink_) {
    sink_(text);
    return;
  }
  text += '\n';
  write_all(fd_, text.data(), text.size());
}

const char* to_string(WorkerOutcome::Kind kind) {
  switch (kind) {
    case WorkerOutcome::Kind::exited: return "exited";
    case WorkerOutcome::Kind::crashed: return "crashed";
    case WorkerOutcome::Kind::timed_out: return "timed_out";
  }
  return "unknown";
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGSEGV: return "SIGSEGV";
    case SIGABRT: return "SIGABRT";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGKILL: return "SIGKILL";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

namespace {
WorkerOutcome run_in_process(const std::function<void(WorkerChannel&)>& work,
                             const std::function<std::optional<double>(const std::string&)>& on_message) {
  WorkerOutcome outcome;
  const auto start = Clock::now();
  WorkerChannel channel([&](const std::string& line) {
    outcome.messages.push_back(line);
    if (on_message) on_message(line);
  });
  try {
    work(channel);
  } catch (const std::exception& e) {
    channel.send(std::string("worker-exception: ") + e.what());
    outcome.exit_code = 1;
  }
  outcome.wall_time_s = seconds_since(start);
  return outcome;
}

[[noreturn]] void run_child(const std::function<void(WorkerChannel&)>& work, int fd) {
  // A worker killed for overrunning takes its own forked children with it.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  WorkerChannel channel(fd);
  int code = 0;
  try {
    work(channel);
  } catch (const std::exception& e) {
    channel.send(std::string("worker-exception: ") + e.what());
    code = 1;
  } catch (...) {
    channel.send("worker-exception: unknown exception");
    code = 1;
  }
  std::fflush(nullptr);
  // _exit: the parent's atexit handlers and static destructors must not run twice.
  ::_exit(code);
}
}  // namespace

WorkerProcess::WorkerProcess(const std::function<void(WorkerChannel&)>& work, double time_limit_s,
                             OnMessage on_message)
    : on_message_(std::move(on_message)) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe() failed: ") + std::strerror(errno));
  std::fflush(nullptr);  // buffered output must not be written twice by the child
  start_ = Clock::now();
  deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit_s));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork() failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    run_child(work, fds[1]);
  }
  ::close(fds[1]);
  pid_ = pid;
  fd_ = fds[0];
}

WorkerProcess::~WorkerProcess() {
  if (!finished_) finish(true);
}

bool WorkerProcess::read() {
  char buffer[4096];
  while (true) {
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    pending_.append(buffer, static_cast<std::size_t>(n));
    break;
  }
  for (std::size_t eol; (eol = pending_.find('\n')) != std::string::npos;) {
    std::string line = pending_.substr(0, eol);
    pending_.erase(0, eol + 1);
    if (on_message_) {
      if (auto limit = on_message_(line)) {
        deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*limit));
      }
    }
    messages_.push_back(std::move(line));
  }
  return true;
}

WorkerOutcome WorkerProcess::finish(bool timed_out) {
  finished_ = true;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  if (!timed_out) {
    // The pipe closed: the child is exiting. Wait for it, but not beyond the deadline.
    while (true) {
      const pid_t done = ::waitpid(pid_, &status, WNOHANG);
      if (done == pid_) break;
      if (Clock::now() > deadline_) {
        timed_out = true;
        break;
      }
      ::usleep(1000);
    }
  }
  WorkerOutcome outcome;
  if (timed_out) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, 0);
    outcome.kind = WorkerOutcome::Kind::timed_out;
  } else if (WIFSIGNALED(status)) {
    outcome.kind = WorkerOutcome::Kind::crashed;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.kind = WorkerOutcome::Kind::exited;
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  outcome.messages = std::move(messages_);
  outcome.wall_time_s = seconds_since(start_);
  return outcome;
}

WorkerOutcome run_in_worker(const std::function<void(WorkerChannel&)>& work, double time_limit_s,
                            const std::function<std::optional<double>(const std::string&)>& on_message,
                            bool isolate) {
  if (!isolate) return run_in_process(work, on_message);
  WorkerProcess worker(work, time_limit_s, on_message);
  while (true) {
    const double remaining_ms =
        std::chrono::duration<double, std::milli>(worker.deadline() - Clock::now()).count();
    if (remaining_ms <= 0) return worker.finish(true);
    pollfd p{worker.fd(), POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(remaining_ms + 1.0, 1e9)));
    if (ready <= 0) continue;  // EINTR or the deadline: re-check it
    if (!worker.read()) return worker.finish(false);
  }
}

}  // namespace graspbench
