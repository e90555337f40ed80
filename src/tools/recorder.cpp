#include "tools/recorder.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace star::tools {

namespace {

// The last line ffmpeg wrote to stderr (its error), or "".
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

}  // namespace

Recorder::~Recorder() {
  if (is_open()) (void)close();
}

Status Recorder::open(const RecorderDef& def) {
  if (is_open()) return Status::error("recorder: already recording '" + def_.path + "'");
  if (def.path.empty()) return Status::error("--record: empty path (expected an .mp4 file to write)");
  if (def.width <= 0 || def.height <= 0 || def.width % 2 || def.height % 2)
    return Status::error("recorder: frame " + std::to_string(def.width) + "x" + std::to_string(def.height) +
                         " (expected positive even sizes: yuv420p needs them)");
  if (def.fps < 1 || def.fps > 240) return Status::error("recorder: fps " + std::to_string(def.fps) + " (expected 1 to 240)");
  {
    std::ofstream probe(def.path, std::ios::binary | std::ios::trunc);
    if (!probe) return Status::error("--record: cannot write '" + def.path + "' (expected a writable file path)");
  }
  std::string ffmpeg = "ffmpeg";
  if (const char* e = std::getenv("STAR_RT_FFMPEG"); e && *e) ffmpeg = e;
  def_ = def;
  const std::string size = std::to_string(def.width) + "x" + std::to_string(def.height);
  const std::string fps = std::to_string(def.fps), crf = std::to_string(def.crf);
  std::vector<std::string> args = {ffmpeg,   "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                   "-f",     "rawvideo",     "-pixel_format", "rgb24", "-video_size", size,
                                   "-framerate", fps,        "-i",        "-",     "-an",      "-c:v",
                                   "libx264", "-preset",     def.preset,  "-crf",  crf,        "-pix_fmt",
                                   "yuv420p", "-movflags",   "+faststart", def.path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int pipefd[2];
  if (pipe2(pipefd, O_CLOEXEC) != 0) return Status::error(std::string("recorder: pipe: ") + std::strerror(errno));
  err_path_ = def.path + ".ffmpeg.log";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, pipefd[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&fa, pipefd[1]);
  posix_spawn_file_actions_addclose(&fa, pipefd[0]);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(pipefd[0]);
  if (rc != 0) {
    ::close(pipefd[1]);
    std::remove(err_path_.c_str());
    return Status::error("recorder: cannot run '" + ffmpeg + "': " + std::strerror(rc) +
                         " (expected ffmpeg on PATH: apt-get install ffmpeg, or set STAR_RT_FFMPEG)");
  }
  // A dead ffmpeg must give an error from write(), not kill us with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  fd_ = pipefd[1];
  pid_ = pid;
  frames_ = 0;
  return Status::ok();
}

Status Recorder::write(const ImageView& rgb, int repeat) {
  if (!is_open()) return Status::error("recorder: write without open");
  if (rgb.width != def_.width || rgb.height != def_.height)
    return Status::error("recorder: frame " + std::to_string(rgb.width) + "x" + std::to_string(rgb.height) +
                         " (expected " + std::to_string(def_.width) + "x" + std::to_string(def_.height) + ")");
  const size_t row = static_cast<size_t>(rgb.width) * 3;
  for (int k = 0; k < repeat; ++k) {
    for (int y = 0; y < rgb.height; ++y) {
      const uint8_t* p = rgb.row(y);
      size_t left = row;
      while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          const std::string why = std::strerror(errno);
          (void)close();
          const std::string msg = last_line(err_path_);
          return Status::error("recorder: ffmpeg stopped reading (" + why + ")" + (msg.empty() ? "" : ": " + msg));
        }
        p += n;
        left -= static_cast<size_t>(n);
      }
    }
    ++frames_;
  }
  return Status::ok();
}

Status Recorder::close() {
  if (!is_open()) return Status::ok();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int st = 0;
  pid_t r;
  do r = waitpid(pid_, &st, 0);
  while (r < 0 && errno == EINTR);
  pid_ = -1;
  const std::string msg = last_line(err_path_);
  std::remove(err_path_.c_str());
  if (r < 0) return Status::error(std::string("recorder: waiting for ffmpeg: ") + std::strerror(errno));
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
    return Status::error("recorder: ffmpeg failed for '" + def_.path + "' (exit " +
                         (WIFEXITED(st) ? std::to_string(WEXITSTATUS(st)) : std::string("by signal")) + ")" +
                         (msg.empty() ? "" : ": " + msg));
  if (frames_ == 0) return Status::error("recorder: no frames written to '" + def_.path + "'");
  return Status::ok();
}

}  // namespace star::tools
