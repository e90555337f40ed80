// Child processes for the launchers (Xvfb, Chromium): each in its own process
// group so that stopping it also stops whatever it forked, and killed on
// destruction unless detached. fork/exec by hand: posix_spawn cannot set the
// parent-death signal that keeps a crashed test from leaving servers behind.
#pragma once
#include <sys/types.h>

#include <string>
#include <utility>
#include <vector>

#include "core/status.h"

namespace star::screen {

struct SpawnDef {
  std::vector<std::string> argv;                            // argv[0] is looked up on PATH
  std::vector<std::pair<std::string, std::string>> env;     // added to / overriding the environment
  std::string output_path = "/dev/null";                    // stdout and stderr go here
  int keep_fd = -1;                                         // an fd the child inherits (Xvfb -displayfd)
  bool die_with_parent = true;                              // SIGTERM the child if we die
};

class ChildProcess {
 public:
  ChildProcess() = default;
  static Result<ChildProcess> spawn(const SpawnDef& def);
  ~ChildProcess();
  ChildProcess(ChildProcess&& o) noexcept { *this = std::move(o); }
  ChildProcess& operator=(ChildProcess&& o) noexcept;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  // Still running (reaps it if it exited; exit_code() then says how).
  bool running();
  int exit_code() const { return exit_code_; }
  // SIGTERM to the whole group, then SIGKILL after grace_s; waits for the child.
  void stop(double grace_s = 2.0);
  // Leaves it running when this object goes (the launch command's children).
  void detach() { detached_ = true; }

 private:
  pid_t pid_ = -1;
  bool detached_ = false;
  int exit_code_ = -1;
};

// The full path of an executable found on PATH (or the path itself if it has a
// slash and is executable); "" if none.
std::string find_executable(const std::string& name);

}  // namespace star::screen
