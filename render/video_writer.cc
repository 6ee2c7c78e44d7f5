#include "render/video_writer.h"

#include <string>

#include "common/error.h"

namespace sb::render {

VideoWriter::VideoWriter(const VideoOptions& options, int queue_capacity)
    : encoder_(std::make_unique<FfmpegEncoder>(options)), capacity_(queue_capacity) {
  if (queue_capacity < 1) {
    throw InputError("video '" + options.path + "' field 'queue_capacity': value '" +
                     std::to_string(queue_capacity) + "': must be >= 1");
  }
  worker_ = std::thread(&VideoWriter::Run, this);
}

VideoWriter::~VideoWriter() {
  if (worker_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      aborting_ = true;
    }
    not_empty_.notify_all();
    not_full_.notify_all();
    worker_.join();
  }
  // encoder_'s destructor removes the unfinished temporary file
}

void VideoWriter::CheckFrame(const Image& frame) const {
  const VideoOptions& o = encoder_->options();
  if (frame.width != o.width || frame.height != o.height) {
    throw InputError("video '" + o.path + "': frame is " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + ", expected " + std::to_string(o.width) + "x" +
                     std::to_string(o.height));
  }
}

void VideoWriter::Push(Image frame) {
  CheckFrame(frame);
  std::unique_lock<std::mutex> lock(mutex_);
  SB_CHECK(!closing_ && !closed_, "Push after Close");
  not_full_.wait(lock, [&] { return error_ || static_cast<int>(queue_.size()) < capacity_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(frame));
  ++stats_.pushed;
  stats_.max_queued = std::max(stats_.max_queued, static_cast<int>(queue_.size()));
  lock.unlock();
  not_empty_.notify_one();
}

bool VideoWriter::TryPush(Image frame) {
  CheckFrame(frame);
  std::unique_lock<std::mutex> lock(mutex_);
  SB_CHECK(!closing_ && !closed_, "TryPush after Close");
  if (error_) std::rethrow_exception(error_);
  if (static_cast<int>(queue_.size()) >= capacity_) {
    ++stats_.dropped;
    return false;
  }
  queue_.push_back(std::move(frame));
  ++stats_.pushed;
  stats_.max_queued = std::max(stats_.max_queued, static_cast<int>(queue_.size()));
  lock.unlock();
  not_empty_.notify_one();
  return true;
}

void VideoWriter::Run() {
  for (;;) {
    Image frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      not_empty_.wait(lock, [&] { return aborting_ || closing_ || !queue_.empty(); });
      if (aborting_ || error_ || queue_.empty()) return;  // empty here means closing
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    not_full_.notify_one();
    try {
      encoder_->AddFrame(frame);
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.encoded;
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
      }
      not_full_.notify_all();
      return;
    }
  }
}

void VideoWriter::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    SB_CHECK(!closed_, "Close called twice");
    closing_ = true;
  }
  not_empty_.notify_all();
  worker_.join();
  closed_ = true;
  if (error_) std::rethrow_exception(error_);
  encoder_->Finish();
}

VideoWriterStats VideoWriter::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

}  // namespace sb::render
