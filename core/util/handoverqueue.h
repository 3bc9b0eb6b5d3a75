#pragma once
// A bounded hand-over queue between one producer and one consumer, with a choice for when it is full:
// - DropOldest: push() removes the oldest item to make room and hands it back, so a live camera is never
//   held up by a slow pipeline, memory stays bounded and the newest frames win;
// - WaitForRoom: push() waits until the consumer has taken one, so nothing is ever dropped (a replayed flight
//   processed in batch: every frame reaches the map, and the producer reads at most one frame ahead).
// Thread-safe.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

namespace spectramap {

enum class QueueOverflow { DropOldest, WaitForRoom };

template <class T>
class HandoverQueue {
  public:
    explicit HandoverQueue(std::size_t capacity, QueueOverflow overflow = QueueOverflow::DropOldest)
        : capacity_(capacity), overflow_(overflow) {
        if (capacity == 0) throw std::invalid_argument("HandoverQueue: capacity must be at least 1");
    }

    // Adds item. Returns the item it dropped to make room (the oldest; DropOldest only), if any. After
    // close() the item itself is handed back, unqueued (also when close() ends a wait for room).
    std::optional<T> push(T item) {
        std::optional<T> dropped;
        {
            std::unique_lock lock(mutex_);
            if (overflow_ == QueueOverflow::WaitForRoom)
                room_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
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

    // Waits until a push would not have to drop or wait (the producer calls it before it makes the next item,
    // so at most `capacity` items wait while one is at work). Returns false once the queue is closed.
    bool waitForRoom() {
        std::unique_lock lock(mutex_);
        room_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
        return !closed_;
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

    // No more pushes; pop() returns what is left, then nullopt. Wakes a producer waiting for room.
    void close() {
        {
            std::lock_guard lock(mutex_);
            closed_ = true;
        }
        ready_.notify_all();
        room_.notify_all();
    }
    // Removes and returns everything queued, oldest first.
    std::vector<T> drain() {
        std::vector<T> all;
        {
            std::lock_guard lock(mutex_);
            for (T& item : items_) all.push_back(std::move(item));
            items_.clear();
        }
        room_.notify_all();
        return all;
    }

    std::size_t capacity() const { return capacity_; }
    QueueOverflow overflow() const { return overflow_; }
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
    // Called with the lock held.
    std::optional<T> takeFront() {
        if (items_.empty()) return std::nullopt;
        std::optional<T> item(std::move(items_.front()));
        items_.pop_front();
        room_.notify_one();
        return item;
    }

    const std::size_t capacity_;
    const QueueOverflow overflow_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::condition_variable room_;
    std::deque<T> items_;
    std::size_t droppedCount_ = 0;
    bool closed_ = false;
};

}  // namespace spectramap
