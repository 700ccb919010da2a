#include "engine/thread_pool.hpp"

namespace jam {

namespace {

// Spins before sleeping (or yielding): long enough to catch the next parallel step of a FIRE
// iteration, microseconds apart, short enough not to hold a core a busy machine needs.
constexpr int kSpins = 2000;

inline void pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
    for (int k = 1; k < threads; ++k) workers_.emplace_back([this] { worker_loop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        ++generation_;
        gen_seen_.store(generation_, std::memory_order_release);
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

void ThreadPool::work(const std::function<void(int)>& fn, long generation, int tasks) {
    const auto gen = static_cast<std::uint64_t>(generation);
    for (;;) {
        std::uint64_t v = next_.load(std::memory_order_relaxed);
        do {
            if ((v >> 32) != gen || static_cast<int>(v & 0xffffffffu) >= tasks) return;
        } while (!next_.compare_exchange_weak(v, v + 1, std::memory_order_relaxed));
        fn(static_cast<int>(v & 0xffffffffu));
        done_.fetch_add(1, std::memory_order_release);
    }
}

void ThreadPool::run(int tasks, const std::function<void(int)>& fn) {
    if (workers_.empty() || tasks <= 1) {
        for (int k = 0; k < tasks; ++k) fn(k);
        return;
    }
    long gen = 0;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        fn_ = &fn;
        tasks_ = tasks;
        gen = ++generation_;
        done_.store(0, std::memory_order_relaxed);
        next_.store(static_cast<std::uint64_t>(gen) << 32, std::memory_order_relaxed);
        gen_seen_.store(gen, std::memory_order_release);
    }
    wake_.notify_all();
    work(fn, gen, tasks);
    for (int s = 0; done_.load(std::memory_order_acquire) != tasks; ++s) {
        if (s < kSpins)
            pause();
        else
            std::this_thread::yield();
    }
}

void ThreadPool::worker_loop() {
    long seen = 0;
    for (;;) {
        for (int s = 0; s < kSpins && gen_seen_.load(std::memory_order_acquire) == seen; ++s)
            pause();
        const std::function<void(int)>* fn = nullptr;
        int tasks = 0;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return generation_ != seen; });
            seen = generation_;
            if (stop_) return;
            fn = fn_;
            tasks = tasks_;
        }
        work(*fn, seen, tasks);
    }
}

}  // namespace jam
