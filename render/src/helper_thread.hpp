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
#include <exception>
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

  // Runs task on the helper; wait() returns once it is done, with what the
  // task threw (or null).
  void start(std::function<void()> task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = std::move(task);
      failed_ = nullptr;
      done_ = false;
    }
    wake_.notify_one();
  }
  std::exception_ptr wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return done_; });
    return failed_;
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
      std::exception_ptr failed;
      try {
        task();
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      failed_ = failed;
      done_ = true;
      finished_.notify_one();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::function<void()> task_;
  std::exception_ptr failed_;
  bool done_ = true, quit_ = false;
  std::thread thread_;  // last: it starts once the members above exist
};

// One of the calling thread's helpers, borrowed for the scope of this
// object: the first not in use (a part that splits in two again while its
// thread's first helper is busy gets a second). A helper's own tasks borrow
// helpers of its own. A task started is waited for before the helper is
// handed back, also when the borrower leaves by an exception. A forked child
// (a run of a local sweep) inherits the parent's record of its helpers but
// not their threads: it makes its own, and leaves the inherited record alone
// (destroying it would join threads that are not there). Forking while a
// helper is borrowed is not supported: the child would wait for a task
// running in the parent.
class BorrowedHelper {
 public:
  BorrowedHelper() : pid_(getpid()) {
    Helpers& mine = helpers();
    if (mine.owner != pid_) mine.adopt(pid_);
    if (mine.in_use == mine.list.size()) mine.list.push_back(std::make_unique<HelperThread>());
    helper_ = mine.list[mine.in_use++].get();
  }
  ~BorrowedHelper() {
    if (started_) (void)helper_->wait();
    Helpers& mine = helpers();
    if (mine.owner == pid_) --mine.in_use;
  }
  BorrowedHelper(const BorrowedHelper&) = delete;
  BorrowedHelper& operator=(const BorrowedHelper&) = delete;

  void start(std::function<void()> task) {
    helper_->start(std::move(task));
    started_ = true;
  }
  // Once the task is done: what it threw, or null.
  std::exception_ptr wait() {
    started_ = false;
    return helper_->wait();
  }

 private:
  struct Helpers {
    std::vector<std::unique_ptr<HelperThread>> list;
    std::size_t in_use = 0;
    pid_t owner = 0;
    // A forked child's record: its parent's helpers are not its threads.
    // They are kept where a leak checker finds them, never destroyed.
    void adopt(pid_t pid) {
      static auto* const inherited = new std::vector<HelperThread*>;
      for (auto& h : list) inherited->push_back(h.release());
      list.clear();
      in_use = 0;
      owner = pid;
    }
    ~Helpers() {
      if (owner != getpid()) adopt(getpid());  // a child that never borrowed, ending by exit()
    }
  };
  static Helpers& helpers() {
    thread_local Helpers mine;
    return mine;
  }
  pid_t pid_;
  HelperThread* helper_;
  bool started_ = false;
};

}  // namespace granmovie::render::detail
