#pragma once
// A bounded hand-over queue between one producer and one consumer that never blocks the producer: when it
// is full, push() removes the oldest item to make room and hands it back, so a live camera is never held up
// by a slow pipeline, memory stays bounded and the newest frames win. Thread-safe.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace spectramap {

template <class T>
class DropOldestQueue {
  public:
    explicit DropOldestQueue(std::size_t capacity) : capacity_(capacity) {
        if (capacity == 0) throw std::invalid_argument("DropOldestQueue: capacity must be at least 1");
    }

    // Adds item. Returns the item it dropped to make room (the oldest), if any. After close() the item
    // itself is handed back, unqueued.
    std::optional<T> push(T item) {
        std::optional<T> dropped;
        {
            std::lock_guard lock(mutex_);
            if (closed_) return std::optional<T>(std::move(item));
            if (items_.size() == capacity_) {
                dropped.emplace(std::move(items_.front()));
                items_.pop_front();
                ++droppedCount_;
            }
            items_.push_back(std::move(item));
        }
        ready_.notify_one();
        return dropped;
    }

    // The oldest item; waits until there is one or the queue is closed and empty (nullopt).
    std::optional<T> pop() {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return !items_.empty() || closed_; });
        return takeFront();
    }
    // The same, waiting at most `timeout` (nullopt on timeout too).
    std::optional<T> pop(std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        ready_.wait_for(lock, timeout, [&] { return !items_.empty() || closed_; });
        return takeFront();
    }

    // No more pushes; pop() returns what is left, then nullopt.
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        ready_.notify_all();
    }
    // Removes and returns everything queued, oldest first.
    std::vector<T> drain() {
        std::lock_guard lock(mutex_);
        std::vector<T> all;
        for (T& item : items_) all.push_back(std::move(item));
        items_.clear();
        return all;
    }

    std::size_t capacity() const { return capacity_; }
    std::size_t size() const {
        std::lock_guard lock(mutex_);
        return items_.size();
    }
    // Items push() dropped so far.
    std::size_t droppedCount() const {
        std::lock_guard lock(mutex_);
        return droppedCount_;
    }
    bool closed() const {
        std::lock_guard lock(mutex_);
        return closed_;
    }

  private:
    std::optional<T> takeFront() {
        if (items_.empty()) return std::nullopt;
        std::optional<T> item(std::move(items_.front()));
        items_.pop_front();
        return item;
    }

    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<T> items_;
    std::size_t droppedCount_ = 0;
    bool closed_ = false;
};

}  // namespace spectramap
