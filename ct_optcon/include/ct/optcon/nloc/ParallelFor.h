#pragma once

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ct/core/common/Error.h>

namespace ct {
namespace optcon {

/**
 * @brief A fixed team of worker threads that runs `task(i, worker)` for i = 0..n-1, the indices
 * handed out dynamically; the caller's thread is worker 0. Nothing is allocated per run, and an
 * exception thrown by a task is rethrown by run() after all workers stopped.
 * Usage: `ParallelFor pool(2); auto task = [&](int k, int w) { work(k, w); }; pool.run(K, task);`
 */
class ParallelFor {
public:
    //! Throws ct::Error (after joining the threads it started) if a thread cannot be started.
    explicit ParallelFor(int nThreads) : nThreads_(nThreads < 1 ? 1 : nThreads) {
        workers_.reserve(static_cast<std::size_t>(nThreads_ - 1));
        for (int w = 1; w < nThreads_; ++w) {
            try {
                workers_.emplace_back([this, w] { workerLoop(w); });
            } catch (const std::exception& e) {
                // A joinable std::thread left behind would call std::terminate.
                stopAndJoin();
                throw ct::Error("ParallelFor: cannot start worker thread " + std::to_string(w) +
                                " of " + std::to_string(nThreads_ - 1) + ": " + e.what());
            }
        }
    }
    ParallelFor(const ParallelFor&) = delete;
    ParallelFor& operator=(const ParallelFor&) = delete;
    ~ParallelFor() { stopAndJoin(); }

    int size() const { return nThreads_; }

    template <typename F>
    void run(int n, F& task) {
        if (nThreads_ == 1 || n <= 1) {
            for (int i = 0; i < n; ++i)
                task(i, 0);
            return;
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            object_ = &task;
            invoke_ = [](void* obj, int i, int w) { (*static_cast<F*>(obj))(i, w); };
            n_ = n;
            next_.store(0);
            active_ = nThreads_ - 1;
            error_ = nullptr;
            ++generation_;
        }
        wake_.notify_all();
        work(0);
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return active_ == 0; });
        if (error_)
            std::rethrow_exception(error_);
    }

private:
    void stopAndJoin() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
            ++generation_;
        }
        wake_.notify_all();
        for (auto& t : workers_)
            t.join();
    }
    void work(int w) {
        for (int i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) {
            try {
                invoke_(object_, i, w);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!error_)
                    error_ = std::current_exception();
            }
        }
    }
    void workerLoop(int w) {
        unsigned long seen = 0;
        for (;;) {
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_ != seen; });
                seen = generation_;
                if (stop_)
                    return;
            }
            work(w);
            {
                std::lock_guard<std::mutex> lock(mutex_);
                --active_;
            }
            done_.notify_one();
        }
    }

    int nThreads_;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    unsigned long generation_ = 0;
    bool stop_ = false;
    void* object_ = nullptr;
    void (*invoke_)(void*, int, int) = nullptr;
    int n_ = 0;
    std::atomic<int> next_{0};
    int active_ = 0;
    std::exception_ptr error_;
};

}  // namespace optcon
}  // namespace ct
