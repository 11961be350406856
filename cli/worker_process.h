#pragma once
// A child process that `run` supervises (docs/reliability.md, "Crash isolation"): requests go to its
// stdin, it answers one JSON line at a time on its fd 3, and what it prints on stdout and stderr is
// passed on to our stderr, its last lines kept to say what it was doing when it died. It runs in a
// process group of its own, so a Ctrl-C reaches the supervisor only, which decides what to keep.
#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace sb::cli {

struct WorkerEvent {
  enum class Kind { Answer, Exited, TimedOut, Interrupted };
  Kind kind = Kind::Answer;
  std::string answer;  // Kind::Answer: one line, without its newline
  int status = 0;      // Kind::Exited: waitpid's status
  int signal = 0;      // Kind::Interrupted: SIGINT or SIGTERM, received by the supervisor
  static WorkerEvent of(Kind k) {
    WorkerEvent e;
    e.kind = k;
    return e;
  }
};

class WorkerProcess {
 public:
  // Starts argv[0] with argv; throws std::runtime_error when it cannot be started.
  explicit WorkerProcess(const std::vector<std::string>& argv);
  ~WorkerProcess();  // kills and reaps it if it still runs
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  // One request line; false when the worker no longer reads (it died: next() says how).
  bool send(const std::string& line);
  // The next answer, or why there is none by `deadline`: the worker ended, the time ran out, or an
  // InterruptGuard caught a signal.
  WorkerEvent next(std::chrono::steady_clock::time_point deadline);
  void kill();
  // Closes its stdin, the sign to exit, and waits that long for it to; then kills it.
  void finish(std::chrono::steady_clock::duration grace);
  // Its last lines of stdout and stderr, at most a few kilobytes.
  std::string lastOutput() const;

 private:
  void readOutput();
  void readAnswers();
  void drain();
  void reap(int& status);

  pid_t mPid = -1;
  int mRequests = -1, mAnswers = -1, mOutput = -1;
  std::string mAnswerBuffer;
  std::string mTail;
  bool mReaped = false;
  int mStatus = 0;
};

// While one lives, SIGINT and SIGTERM wake WorkerProcess::next (Kind::Interrupted) instead of ending
// the process, and SIGPIPE from a dead worker's stdin is ignored.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  // The signal caught so far, 0 if none.
  static int caught();
};

// "killed by signal 11 (SIGSEGV)", "exited with code 3".
std::string describeExit(int status);

}  // namespace sb::cli
