#pragma once
// MP4 (H.264, yuv420p) export by piping raw RGB frames into the `ffmpeg` program (Debian package
// ffmpeg). Every check runs before ffmpeg starts; the video is written to a temporary file beside
// the target and renamed into place by Finish(), so a failure never leaves a half file.
//
//   FfmpegEncoder video({.path = "out.mp4", .width = 640, .height = 480, .fps = 30});
//   for (...) video.AddFrame(renderer.Render(scene, camera, &overlay));
//   video.Finish();
#include <sys/types.h>
#include <string>

#include "render/image.h"

namespace sb::render {

struct VideoOptions {
  std::string path;                 // output file; its directory must exist and be writable
  int width = 640;                  // frame width (px), even (yuv420p), 2..8192
  int height = 480;                 // frame height (px), even (yuv420p), 2..8192
  double fps = 30.0;                // frames per second, (0, 1000]
  int crf = 20;                     // x264 constant rate factor, 0 (lossless) .. 51
  std::string preset = "veryfast";  // x264 preset, ultrafast .. placebo
  std::string ffmpeg = "ffmpeg";    // program: a name searched on $PATH, or a path with '/'
};

// Throws InputError naming the field unless sizes, fps, crf and preset are valid. Does not look
// for ffmpeg or at the path.
void CheckVideoOptions(const VideoOptions& options);

// The executable `program` resolves to: itself if it contains '/', else the first executable
// regular file of that name on $PATH. Empty if none.
std::string FindProgram(const std::string& program);

class FfmpegEncoder {
 public:
  // Checks the options (CheckVideoOptions), that ffmpeg is on PATH ("ffmpeg not found on PATH:
  // install the Debian package ffmpeg") and that the path is writable (sb::CheckWritable), all by
  // InputError and before any work; then starts ffmpeg writing to a temporary file.
  explicit FfmpegEncoder(const VideoOptions& options);
  // Without a successful Finish(): stops ffmpeg and removes the temporary file.
  ~FfmpegEncoder();
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  // Sends one frame; it must be width x height. Throws InputError with ffmpeg's message if ffmpeg
  // has failed.
  void AddFrame(const Image& frame);

  // Closes the stream, waits for ffmpeg and renames the file into place. Throws InputError (and
  // leaves no file) if no frame was added or ffmpeg failed.
  void Finish();

  const VideoOptions& options() const { return options_; }
  int frames_written() const { return frames_written_; }
  const std::string& temp_path() const { return temp_path_; }

 private:
  void Fail(const std::string& what);  // cleans up, throws
  void Cleanup();                      // kills ffmpeg if running, removes temporary files
  std::string LogTail() const;

  VideoOptions options_;
  std::string temp_path_;  // video while being written
  std::string log_path_;   // ffmpeg's stderr
  int socket_fd_ = -1;     // our end of ffmpeg's stdin
  pid_t pid_ = -1;
  int frames_written_ = 0;
  bool finished_ = false;
};

}  // namespace sb::render
