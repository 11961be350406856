#include "worker_process.h"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

extern char** environ;

namespace sb::cli {

namespace {

constexpr size_t kTailBytes = 4096;
constexpr int kAnswerFd = 3;

volatile sig_atomic_t gCaught = 0;
int gSignalPipe[2] = {-1, -1};
struct sigaction gOldInt, gOldTerm, gOldPipe;

void onSignal(int sig) {
  gCaught = sig;
  const char c = static_cast<char>(sig);
  [[maybe_unused]] ssize_t n = ::write(gSignalPipe[1], &c, 1);
}

void pipeOrThrow(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

WorkerProcess::WorkerProcess(const std::vector<std::string>& argv) {
  int requests[2], answers[2], output[2];
  pipeOrThrow(requests);
  pipeOrThrow(answers);
  pipeOrThrow(output);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // dup2 clears close-on-exec on the copies: the worker keeps exactly fds 0 to 3.
  posix_spawn_file_actions_adddup2(&actions, requests[0], 0);
  posix_spawn_file_actions_adddup2(&actions, output[1], 1);
  posix_spawn_file_actions_adddup2(&actions, output[1], 2);
  posix_spawn_file_actions_adddup2(&actions, answers[1], kAnswerFd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setpgroup(&attr, 0);
  // The supervisor ignores SIGPIPE; the worker must not inherit that, nor a blocked signal.
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int err = ::posix_spawn(&mPid, args[0], &actions, &attr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(requests[0]);
  ::close(answers[1]);
  ::close(output[1]);
  mRequests = requests[1];
  mAnswers = answers[0];
  mOutput = output[0];
  if (err != 0) {
    closeFd(mRequests), closeFd(mAnswers), closeFd(mOutput);
    mReaped = true;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(err));
  }
}

WorkerProcess::~WorkerProcess() {
  kill();
  closeFd(mRequests), closeFd(mAnswers), closeFd(mOutput);
}

bool WorkerProcess::send(const std::string& line) {
  const std::string text = line + "\n";
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(mRequests, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // EPIPE: it stopped reading
    done += static_cast<size_t>(n);
  }
  return true;
}

void WorkerProcess::readOutput() {
  char buf[4096];
  const ssize_t n = ::read(mOutput, buf, sizeof buf);
  if (n < 0 && errno == EINTR) return;
  if (n <= 0) {
    closeFd(mOutput);
    return;
  }
  [[maybe_unused]] ssize_t w = ::write(STDERR_FILENO, buf, static_cast<size_t>(n));
  mTail.append(buf, static_cast<size_t>(n));
  if (mTail.size() > 2 * kTailBytes) mTail.erase(0, mTail.size() - kTailBytes);
}

void WorkerProcess::reap(int& status) {
  if (!mReaped) {
    while (::waitpid(mPid, &mStatus, 0) < 0 && errno == EINTR) {
    }
    mReaped = true;
  }
  status = mStatus;
}

void WorkerProcess::readAnswers() {
  char buf[65536];
  const ssize_t n = ::read(mAnswers, buf, sizeof buf);
  if (n > 0) mAnswerBuffer.append(buf, static_cast<size_t>(n));
  else if (n == 0 || errno != EINTR) closeFd(mAnswers);
}

// After the worker ended: what it wrote is in the pipes now or never (a process it started may hold
// them open long after).
void WorkerProcess::drain() {
  for (;;) {
    pollfd fds[2] = {{mAnswers, POLLIN, 0}, {mOutput, POLLIN, 0}};
    if ((mAnswers < 0 && mOutput < 0) || ::poll(fds, 2, 50) <= 0) return;
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) readAnswers();
    if (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) readOutput();
  }
}

WorkerEvent WorkerProcess::next(std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    if (const size_t eol = mAnswerBuffer.find('\n'); eol != std::string::npos) {
      WorkerEvent e = WorkerEvent::of(WorkerEvent::Kind::Answer);
      e.answer = mAnswerBuffer.substr(0, eol);
      mAnswerBuffer.erase(0, eol + 1);
      return e;
    }
    if (gCaught != 0) {
      WorkerEvent e = WorkerEvent::of(WorkerEvent::Kind::Interrupted);
      e.signal = gCaught;
      return e;
    }
    if (mReaped) {
      WorkerEvent e = WorkerEvent::of(WorkerEvent::Kind::Exited);
      e.status = mStatus;
      return e;
    }
    // Its pipes' end is not its end: it is polled for, as a process it started may hold them open.
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(mPid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == mPid) {
      // What it left behind goes with it, while its unreaped pid still names the group.
      ::kill(-mPid, SIGKILL);
      int status;
      reap(status);
      drain();
      continue;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return WorkerEvent::of(WorkerEvent::Kind::TimedOut);
    pollfd fds[3] = {{mAnswers, POLLIN, 0}, {mOutput, POLLIN, 0}, {gSignalPipe[0], POLLIN, 0}};
    // Both pipes closed: only the exit is left to see.
    const int wait = mAnswers < 0 && mOutput < 0 ? 20 : 200;
    const int ready = ::poll(fds, 3, static_cast<int>(std::min<long long>(left, wait)));
    if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    if (ready <= 0) continue;
    if (fds[2].revents & POLLIN) {
      char c;
      [[maybe_unused]] ssize_t n = ::read(gSignalPipe[0], &c, 1);
    }
    if (fds[1].revents & (POLLIN | POLLHUP | POLLERR)) readOutput();
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) readAnswers();
  }
}

void WorkerProcess::kill() {
  if (mPid <= 0 || mReaped) return;
  // The whole group: a process the worker started would otherwise live on and hold its pipes open.
  ::kill(-mPid, SIGKILL);
  ::kill(mPid, SIGKILL);
  int status;
  reap(status);
  drain();  // what it wrote before it died is still worth showing
}

void WorkerProcess::finish(std::chrono::steady_clock::duration grace) {
  closeFd(mRequests);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (;;) {
    const WorkerEvent e = next(deadline);
    if (e.kind == WorkerEvent::Kind::Answer) continue;
    if (e.kind != WorkerEvent::Kind::Exited) kill();
    return;
  }
}

std::string WorkerProcess::lastOutput() const {
  std::string tail = mTail.size() > kTailBytes ? mTail.substr(mTail.size() - kTailBytes) : mTail;
  // From a line's start, without the trailing newline.
  if (mTail.size() > kTailBytes) {
    if (const size_t nl = tail.find('\n'); nl != std::string::npos) tail.erase(0, nl + 1);
  }
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r')) tail.pop_back();
  return tail;
}

InterruptGuard::InterruptGuard() {
  gCaught = 0;
  pipeOrThrow(gSignalPipe);
  ::fcntl(gSignalPipe[1], F_SETFL, O_NONBLOCK);
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, &gOldInt);
  ::sigaction(SIGTERM, &sa, &gOldTerm);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, &gOldPipe);
}

InterruptGuard::~InterruptGuard() {
  ::sigaction(SIGINT, &gOldInt, nullptr);
  ::sigaction(SIGTERM, &gOldTerm, nullptr);
  ::sigaction(SIGPIPE, &gOldPipe, nullptr);
  closeFd(gSignalPipe[0]);
  closeFd(gSignalPipe[1]);
}

int InterruptGuard::caught() { return gCaught; }

std::string describeExit(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = ::sigabbrev_np(sig);
    return "killed by signal " + std::to_string(sig) + (abbrev ? " (SIG" + std::string(abbrev) + ")" : std::string());
  }
  if (WIFEXITED(status)) return "exited with code " + std::to_string(WEXITSTATUS(status));
  return "ended with status " + std::to_string(status);
}

}  // namespace sb::cli
