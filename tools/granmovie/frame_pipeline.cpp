#include "frame_pipeline.hpp"

namespace granmovie::tools {

FramePipeline::FramePipeline(std::function<void(const Frame&)> consume, std::size_t capacity)
    : consume_(std::move(consume)), capacity_(capacity), worker_([this] { work(); }) {}

FramePipeline::~FramePipeline() {
  try {
    finish();
  } catch (...) {
    // Reported by finish() when the caller calls it; a destructor never throws.
  }
}

void FramePipeline::work() {
  while (true) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;
    Frame frame = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    changed_.notify_all();
    try {
      consume_(frame);
    } catch (...) {
      std::lock_guard guard(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      closing_ = true;
      changed_.notify_all();
      return;
    }
  }
}

void FramePipeline::rethrow() {
  if (error_) {
    auto error = error_;
    error_ = nullptr;
    std::rethrow_exception(error);
  }
}

void FramePipeline::push(Frame frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || closing_; });
  rethrow();
  if (closing_) return;
  queue_.push_back(std::move(frame));
  changed_.notify_all();
}

void FramePipeline::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
  rethrow();
}

}  // namespace granmovie::tools
