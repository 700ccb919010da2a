// A small pool of threads for the work inside one replica (EnergyModel::set_threads): run(k, fn)
// calls fn(0) .. fn(k - 1), each once, on the pool's threads and the caller, and returns when
// all have returned. Which thread runs a task is not fixed, so a task must write only what is
// its own (a block of particles, a block's partial result): then the results do not depend on
// the number of threads. Waiting threads spin briefly and then sleep, so that a pool on a busy
// machine does not take cores from the threads doing the work (OpenMP's default spinning
// barrier made two threads slower than one there; bench/bench_threads measures).
//
// Not shared: a copy is a new, empty slot that starts its own threads when first used, and one
// pool is driven by one thread at a time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace jam {

class ThreadPool {
  public:
    explicit ThreadPool(int threads);  // threads - 1 workers; the caller is the last thread
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int threads() const { return static_cast<int>(workers_.size()) + 1; }
    void run(int tasks, const std::function<void(int)>& fn);

  private:
    void work(const std::function<void(int)>& fn, long generation, int tasks);
    void worker_loop();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    // Guarded by mutex_: the current run. A worker joins the newest run it finds, so a run
    // never waits for a worker that has not woken (only for the tasks to be done).
    long generation_ = 0;
    bool stop_ = false;
    const std::function<void(int)>* fn_ = nullptr;
    int tasks_ = 0;
    std::atomic<long> gen_seen_{0};  // generation_, for spinning without the lock
    // The next task, tagged with its run's generation (high 32 bits), so that a worker late
    // from one run can never take a task of the next.
    std::atomic<std::uint64_t> next_{0};
    std::atomic<int> done_{0};  // tasks of the current run finished
};

// An EnergyModel's or NeighborList's pool: made on first use with the thread count asked for,
// never copied (a copied model or list makes its own).
class PoolSlot {
  public:
    PoolSlot() = default;
    PoolSlot(const PoolSlot&) {}
    PoolSlot& operator=(const PoolSlot&) { return *this; }
    ThreadPool& get(int threads) {
        if (!pool_ || pool_->threads() != threads) pool_ = std::make_unique<ThreadPool>(threads);
        return *pool_;
    }

  private:
    std::unique_ptr<ThreadPool> pool_;
};

}  // namespace jam
