// Video recorder: raw RGB frames piped to an ffmpeg child process, which
// encodes them with libx264 into an MP4 (yuv420p, so that every player plays
// it; that needs even sizes). ffmpeg is Debian's ffmpeg package; $STAR_RT_FFMPEG
// names another binary. Frames go to its stdin as they come, nothing is kept.
// open() ignores SIGPIPE for the process, so that an ffmpeg that died makes
// write() fail with its message instead of killing the caller.
#pragma once
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace star::tools {

struct RecorderDef {
  std::string path;  // the .mp4 to write (overwritten)
  int width = 0, height = 0;  // of every frame, both even
  int fps = 60;
  int crf = 23;               // x264 quality (lower: better, bigger)
  std::string preset = "veryfast";
};

class Recorder {
 public:
  Recorder() = default;
  ~Recorder();  // closes (waits for ffmpeg) if still open
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  Status open(const RecorderDef& def);
  // Appends one frame of the def's size; `repeat` > 1 writes it that many times
  // (the agent skipped ticks, the video keeps game time at fps).
  Status write(const ImageView& rgb, int repeat = 1);
  // Ends the stream and waits for ffmpeg; fails if ffmpeg did.
  Status close();
  bool is_open() const { return pid_ > 0; }
  long frames() const { return frames_; }

 private:
  RecorderDef def_;
  int fd_ = -1;  // ffmpeg's stdin
  int pid_ = -1;
  long frames_ = 0;
  std::string err_path_;  // ffmpeg's stderr, for the error message
};

}  // namespace star::tools
