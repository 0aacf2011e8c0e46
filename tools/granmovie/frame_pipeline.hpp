#pragma once
// FramePipeline: hands frames from the simulation to a second thread that
// renders and encodes them, so that on two cores drawing overlaps simulating
// (measured: 44 -> 54 frames/s end to end at 1024^2, tools/bench/bench_movie).
// The queue is bounded, so memory does not grow with the movie's length; an
// exception on the worker is rethrown on the caller's next push() or finish().

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "granmovie/frame.hpp"

namespace granmovie::tools {

class FramePipeline {
 public:
  // `consume` runs on the worker thread, in order, once per frame.
  FramePipeline(std::function<void(const Frame&)> consume, std::size_t capacity = 4);
  ~FramePipeline();  // finishes (and swallows a worker error) if finish() was not called
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  void push(Frame frame);  // blocks while the queue is full
  void finish();           // waits for every frame to be consumed; rethrows a worker error

 private:
  void work();
  void rethrow();
  std::function<void(const Frame&)> consume_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Frame> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace granmovie::tools
