#pragma once
// A helper thread of the calling thread, made on its first use and kept
// until that thread ends, asleep between tasks: the second core of the
// renderer's two-thread steps and of the PNG's two-core deflate.
//
// A thread started for each task was put by the kernel on the caller's own
// core whenever the other had just run the renderer's rasterizer threads (a
// new thread goes where the recent load is least), so that the two took
// turns on one core: render + PNG took 3 ms more than the two apart. A
// sleeping thread woken is put on an idle core, and costs no clone.

#include <unistd.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace granmovie::render::detail {

class HelperThread {
 public:
  HelperThread() : thread_([this] { serve(); }) {}
  ~HelperThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // Runs task on the helper; wait() returns once it is done. The task must
  // not throw (in_two_parts catches for it).
  void start(std::function<void()> task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = std::move(task);
      done_ = false;
    }
    wake_.notify_one();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return done_; });
  }

 private:
  void serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return quit_ || task_; });
      if (quit_) return;
      const std::function<void()> task = std::move(task_);
      task_ = nullptr;
      lock.unlock();
      task();
      lock.lock();
      done_ = true;
      finished_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::function<void()> task_;
  bool done_ = true, quit_ = false;
  std::thread thread_;  // last: it starts once the members above exist
};

// One of the calling thread's helpers, borrowed for the scope of this
// object: the first not in use (a part that splits in two again while its
// thread's first helper is busy gets a second). A helper's own tasks borrow
// helpers of its own. A forked child (a run of a local sweep) inherits the
// parent's record of its helpers but not their threads: it makes its own,
// and leaves the inherited record alone (destroying it would join threads
// that are not there).
class BorrowedHelper {
 public:
  BorrowedHelper() {
    Helpers& mine = helpers();
    if (mine.owner != getpid()) {
      for (auto& h : mine.list) (void)h.release();
      mine.list.clear();
      mine.in_use = 0;
      mine.owner = getpid();
    }
    if (mine.in_use == mine.list.size()) mine.list.push_back(std::make_unique<HelperThread>());
    helper_ = mine.list[mine.in_use++].get();
  }
  ~BorrowedHelper() { --helpers().in_use; }
  BorrowedHelper(const BorrowedHelper&) = delete;
  BorrowedHelper& operator=(const BorrowedHelper&) = delete;
  HelperThread* operator->() const { return helper_; }

 private:
  struct Helpers {
    std::vector<std::unique_ptr<HelperThread>> list;
    std::size_t in_use = 0;
    pid_t owner = 0;
  };
  static Helpers& helpers() {
    thread_local Helpers mine;
    return mine;
  }
  HelperThread* helper_;
};

}  // namespace granmovie::render::detail
