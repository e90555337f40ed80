#include "screen/process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

extern char** environ;

namespace star::screen {

std::string find_executable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= p.size()) {
    size_t colon = p.find(':', start);
    if (colon == std::string::npos) colon = p.size();
    std::string dir = p.substr(start, colon - start);
    if (!dir.empty()) {
      std::string full = dir + "/" + name;
      if (access(full.c_str(), X_OK) == 0) return full;
    }
    start = colon + 1;
  }
  return "";
}

Result<ChildProcess> ChildProcess::spawn(const SpawnDef& def) {
  if (def.argv.empty()) return Status::error("spawn: empty command");
  std::string exe = find_executable(def.argv[0]);
  if (exe.empty()) return Status::error(def.argv[0] + ": not found on PATH (expected it installed)");
  // Everything the child needs is built before fork: after it, only
  // async-signal-safe calls.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string s = *e;
    bool overridden = false;
    for (const auto& [k, v] : def.env)
      if (s.rfind(k + "=", 0) == 0) overridden = true;
    if (!overridden) env_strings.push_back(s);
  }
  for (const auto& [k, v] : def.env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp, argv;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = def.argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int out = ::open(def.output_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out < 0) return Status::error(def.output_path + ": cannot open for the child's output");
  int devnull = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    ::close(out);
    ::close(devnull);
    return Status::error("spawn " + def.argv[0] + ": fork failed");
  }
  if (pid == 0) {
    setpgid(0, 0);  // own group: stop() signals everything it forks
    if (def.die_with_parent) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(127);  // the parent died before prctl
    }
    dup2(devnull, 0);
    dup2(out, 1);
    dup2(out, 2);
    if (def.keep_fd >= 0) {
      int flags = fcntl(def.keep_fd, F_GETFD);
      fcntl(def.keep_fd, F_SETFD, flags & ~FD_CLOEXEC);
    }
    execve(exe.c_str(), argv.data(), envp.data());
    _exit(127);
  }
  ::close(out);
  ::close(devnull);
  setpgid(pid, pid);  // also from here, so that it holds before we signal the group
  ChildProcess c;
  c.pid_ = pid;
  return c;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& o) noexcept {
  if (this != &o) {
    if (pid_ > 0 && !detached_) stop();
    pid_ = o.pid_;
    detached_ = o.detached_;
    exit_code_ = o.exit_code_;
    o.pid_ = -1;
  }
  return *this;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !detached_) stop();
}

bool ChildProcess::running() {
  if (pid_ <= 0) return false;
  int status = 0;
  pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == 0) return true;
  if (r == pid_) exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  pid_ = -1;
  return false;
}

void ChildProcess::stop(double grace_s) {
  if (pid_ <= 0) return;
  pid_t pid = pid_;
  kill(-pid, SIGTERM);
  kill(pid, SIGTERM);
  auto t0 = std::chrono::steady_clock::now();
  while (running()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > grace_s) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      int status = 0;
      waitpid(pid, &status, 0);
      pid_ = -1;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // Stragglers of the group (forked helpers) that outlived the leader.
  kill(-pid, SIGKILL);
}

}  // namespace star::screen
