#pragma once
// TrainControl: how a long training run reports progress and is cancelled. Core runs training on
// the calling thread; the GUI may call it from a worker thread and set `cancel` from the GUI thread.

#include <atomic>
#include <functional>

namespace ts::learn {

struct TrainControl
{
    /// Called now and then with the share done, 0..1 (on the training thread).
    std::function<void(double)> progress;
    /// Set to true (from any thread) to stop; training then fails with "Training was cancelled."
    const std::atomic<bool>* cancel = nullptr;

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    void report(double done) const
    {
        if (progress)
            progress(done);
    }
};

} // namespace ts::learn
