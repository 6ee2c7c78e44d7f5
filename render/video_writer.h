#pragma once
// Background video recording: frames go into a bounded queue that a worker thread drains into an
// FfmpegEncoder, so a training loop does not wait on x264. All checks of FfmpegEncoder run in the
// constructor, on the caller's thread, before any work.
//
//   VideoWriter video({.path = "ep.mp4", .width = 640, .height = 480, .fps = 60});
//   video.Push(frame);   // blocks only while the queue is full; TryPush never blocks
//   video.Close();       // drains, finishes and renames the file; rethrows encoder errors
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "render/ffmpeg_encoder.h"
#include "render/image.h"

namespace sb::render {

struct VideoWriterStats {
  int pushed = 0;      // frames accepted into the queue
  int encoded = 0;     // frames sent to ffmpeg
  int dropped = 0;     // frames TryPush refused because the queue was full
  int max_queued = 0;  // deepest the queue got
};

class VideoWriter {
 public:
  // Starts ffmpeg (throwing InputError as FfmpegEncoder does) and the worker thread.
  // queue_capacity: frames held at most (each width x height x 3 bytes), >= 1.
  explicit VideoWriter(const VideoOptions& options, int queue_capacity = 16);
  // Without Close(): discards the queue, stops ffmpeg and leaves no file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues a frame, blocking while the queue is full. Throws InputError for a wrong frame size,
  // or the encoder's error if it has failed.
  void Push(Image frame);
  // Queues a frame if there is room; returns false (and counts a drop) if the queue is full.
  bool TryPush(Image frame);
  // Waits for the queue to drain, then finishes the video. Rethrows the encoder's error.
  void Close();

  VideoWriterStats stats() const;
  const VideoOptions& options() const { return encoder_->options(); }

 private:
  void CheckFrame(const Image& frame) const;
  void Run();

  std::unique_ptr<FfmpegEncoder> encoder_;
  const int capacity_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<Image> queue_;
  bool closing_ = false;   // no more frames: drain then stop
  bool aborting_ = false;  // stop now, discard the queue
  bool closed_ = false;
  std::exception_ptr error_;
  VideoWriterStats stats_;
  std::thread worker_;  // last member: starts after the others exist
};

}  // namespace sb::render
