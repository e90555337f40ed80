#include "screen/xvfb.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace star::screen {

namespace {
bool display_in_use(int n) {
  struct stat st;
  std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
  std::string sock = "/tmp/.X11-unix/X" + std::to_string(n);
  return stat(lock.c_str(), &st) == 0 || stat(sock.c_str(), &st) == 0;
}
}  // namespace

Result<std::unique_ptr<XvfbServer>> XvfbServer::start(const XvfbDef& def) {
  if (find_executable("Xvfb").empty())
    return Status::error("Xvfb: not found on PATH (expected Debian's xvfb package: apt-get install xvfb)");
  std::string last_failure;
  for (int n = def.first_display; n <= def.last_display; ++n) {
    if (display_in_use(n)) continue;
    // Xvfb writes the display number to this pipe once it accepts clients:
    // readiness without polling, and no confusion with a rival server that
    // raced us for the same number (ours then exits and the pipe closes).
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) return Status::error("Xvfb: pipe failed");
    SpawnDef sd;
    sd.argv = {"Xvfb", ":" + std::to_string(n), "-screen", "0",
               std::to_string(def.width) + "x" + std::to_string(def.height) + "x" + std::to_string(def.depth),
               "-nolisten", "tcp", "-noreset", "-displayfd", std::to_string(fds[1])};
    sd.keep_fd = fds[1];
    sd.die_with_parent = def.die_with_parent;
    auto proc = ChildProcess::spawn(sd);
    close(fds[1]);
    if (!proc) {
      close(fds[0]);
      return proc.status();
    }
    std::string got;
    auto t0 = std::chrono::steady_clock::now();
    bool eof = false;
    while (got.find('\n') == std::string::npos && !eof) {
      double left = def.timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (left <= 0) break;
      pollfd p{fds[0], POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
      char buf[32];
      ssize_t r = read(fds[0], buf, sizeof(buf));
      if (r <= 0) eof = true;
      else got.append(buf, static_cast<size_t>(r));
    }
    close(fds[0]);
    if (got.find('\n') != std::string::npos && proc->running()) {
      auto s = std::unique_ptr<XvfbServer>(new XvfbServer());
      s->proc_ = std::move(*proc);
      s->display_ = ":" + std::to_string(n);
      return s;
    }
    proc->stop(0.5);
    last_failure = eof ? "exited at start" : "did not come up within " + std::to_string(def.timeout_s) + " s";
    if (!eof) break;  // a hang is not a busy display: don't try 100 more
  }
  return Status::error("Xvfb: could not start on displays :" + std::to_string(def.first_display) + " to :" +
                       std::to_string(def.last_display) + (last_failure.empty() ? " (all in use)" : " (" + last_failure + ")"));
}

XvfbServer::~XvfbServer() = default;  // proc_ stops it unless detached

Status ensure_display(const XvfbDef& def, std::unique_ptr<XvfbServer>& server, std::string& display) {
  const char* env = std::getenv("DISPLAY");
  if (env && *env) {
    display = env;
    return Status::ok();
  }
  auto s = XvfbServer::start(def);
  if (!s) return s.status();
  server = std::move(*s);
  display = server->display();
  return Status::ok();
}

}  // namespace star::screen
