// The supervisor's process machinery (worker_process.h) with /bin/sh as the worker: answers on fd 3,
// output passed on and kept, deaths by signal, the watchdog's deadline, and signals to the
// supervisor caught instead of ending it.
#include "worker_process.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <csignal>

namespace sb::cli {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;
using std::chrono::steady_clock;

WorkerProcess shell(const std::string& script) { return WorkerProcess({"/bin/sh", "-c", script}); }

TEST(WorkerProcess, AnswersComeOnFd3AndOutputIsKept) {
  WorkerProcess w = shell("echo 'to stderr' >&2; echo 'to stdout'; read request; echo \"got $request\" >&3; read more");
  ASSERT_TRUE(w.send("ping"));
  WorkerEvent e = w.next(steady_clock::now() + seconds(10));
  ASSERT_EQ(e.kind, WorkerEvent::Kind::Answer);
  EXPECT_EQ(e.answer, "got ping");
  w.finish(seconds(10));
  EXPECT_NE(w.lastOutput().find("to stderr"), std::string::npos) << w.lastOutput();
  EXPECT_NE(w.lastOutput().find("to stdout"), std::string::npos) << w.lastOutput();
}

TEST(WorkerProcess, ADeathBySignalIsReportedWithItsName) {
  WorkerProcess w = shell("echo 'about to crash'; kill -SEGV $$");
  WorkerEvent e = w.next(steady_clock::now() + seconds(10));
  ASSERT_EQ(e.kind, WorkerEvent::Kind::Exited);
  ASSERT_TRUE(WIFSIGNALED(e.status));
  EXPECT_EQ(WTERMSIG(e.status), SIGSEGV);
  EXPECT_EQ(describeExit(e.status), "killed by signal 11 (SIGSEGV)");
  EXPECT_EQ(w.lastOutput(), "about to crash");
}

TEST(WorkerProcess, ADeathIsSeenWhileAProcessItStartedHoldsItsOutput) {
  const auto start = steady_clock::now();
  WorkerProcess w = shell("sleep 600 & kill -SEGV $$");
  WorkerEvent e = w.next(steady_clock::now() + seconds(30));
  ASSERT_EQ(e.kind, WorkerEvent::Kind::Exited);
  EXPECT_EQ(describeExit(e.status), "killed by signal 11 (SIGSEGV)");
  EXPECT_LT(steady_clock::now() - start, seconds(10));
}

TEST(WorkerProcess, AnExitCodeIsReported) {
  WorkerProcess w = shell("exit 3");
  WorkerEvent e = w.next(steady_clock::now() + seconds(10));
  ASSERT_EQ(e.kind, WorkerEvent::Kind::Exited);
  EXPECT_EQ(describeExit(e.status), "exited with code 3");
}

TEST(WorkerProcess, NoAnswerByTheDeadlineIsATimeoutAndKillEndsIt) {
  WorkerProcess w = shell("sleep 600");
  const auto start = steady_clock::now();
  WorkerEvent e = w.next(start + milliseconds(300));
  EXPECT_EQ(e.kind, WorkerEvent::Kind::TimedOut);
  EXPECT_LT(steady_clock::now() - start, seconds(5));
  w.kill();
  EXPECT_EQ(w.next(steady_clock::now() + seconds(5)).kind, WorkerEvent::Kind::Exited);
}

TEST(WorkerProcess, ClosingItsStdinLetsItFinish) {
  WorkerProcess w = shell("cat >/dev/null; echo done >&3");
  const auto start = steady_clock::now();
  w.finish(seconds(30));
  EXPECT_LT(steady_clock::now() - start, seconds(10)) << "finish() waited out its grace instead of seeing the exit";
}

TEST(WorkerProcess, ARequestToADeadWorkerFailsWithoutSigpipe) {
  InterruptGuard guard;  // ignores SIGPIPE, as the supervisor does
  WorkerProcess w = shell("exit 0");
  EXPECT_EQ(w.next(steady_clock::now() + seconds(10)).kind, WorkerEvent::Kind::Exited);
  bool sent = true;
  for (int i = 0; i < 100 && sent; ++i) sent = w.send(std::string(65536, 'x'));
  EXPECT_FALSE(sent);
}

TEST(WorkerProcess, ASignalToTheSupervisorInterruptsTheWaitNotTheProcess) {
  InterruptGuard guard;
  WorkerProcess w = shell("sleep 600");
  std::raise(SIGTERM);
  WorkerEvent e = w.next(steady_clock::now() + seconds(30));
  ASSERT_EQ(e.kind, WorkerEvent::Kind::Interrupted);
  EXPECT_EQ(e.signal, SIGTERM);
  EXPECT_EQ(InterruptGuard::caught(), SIGTERM);
  w.kill();
}

TEST(WorkerProcess, AStartThatFailsSaysWhy) {
  try {
    WorkerProcess w({"/nonexistent/shadowbench"});
    // posix_spawn may report the failed exec as the child's exit 127 instead.
    WorkerEvent e = w.next(steady_clock::now() + seconds(10));
    ASSERT_EQ(e.kind, WorkerEvent::Kind::Exited);
    EXPECT_EQ(describeExit(e.status), "exited with code 127");
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/shadowbench"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sb::cli
