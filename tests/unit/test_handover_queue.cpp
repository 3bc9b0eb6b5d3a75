// The bounded hand-over queue between a frame source and the pipeline: drop-oldest (live) and wait-for-room
// (batch).
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <thread>

#include "util/handoverqueue.h"

namespace spectramap {
namespace {

TEST(HandoverQueue, KeepsTheNewestItemsAndHandsBackTheOldest) {
    HandoverQueue<int> queue(2);
    EXPECT_FALSE(queue.push(1).has_value());
    EXPECT_FALSE(queue.push(2).has_value());
    const std::optional<int> dropped = queue.push(3);
    ASSERT_TRUE(dropped.has_value());
    EXPECT_EQ(*dropped, 1);
    EXPECT_EQ(*queue.push(4), 2);
    EXPECT_EQ(queue.size(), 2u);
    EXPECT_EQ(queue.droppedCount(), 2u);
    EXPECT_EQ(*queue.pop(), 3);
    EXPECT_EQ(*queue.pop(), 4);
    EXPECT_EQ(queue.size(), 0u);
}

TEST(HandoverQueue, CloseLetsTheConsumerFinishWhatIsLeft) {
    HandoverQueue<std::unique_ptr<int>> queue(3);  // move-only items, like frames
    queue.push(std::make_unique<int>(7));
    queue.close();
    const auto refused = queue.push(std::make_unique<int>(8));
    ASSERT_TRUE(refused.has_value());
    EXPECT_EQ(**refused, 8) << "a push after close hands the item back";
    auto item = queue.pop();
    ASSERT_TRUE(item.has_value());
    EXPECT_EQ(**item, 7);
    EXPECT_FALSE(queue.pop().has_value()) << "closed and empty";
    EXPECT_EQ(queue.droppedCount(), 0u);
}

TEST(HandoverQueue, APopWithATimeoutReturnsEmptyHanded) {
    HandoverQueue<int> queue(1);
    EXPECT_FALSE(queue.pop(std::chrono::milliseconds(1)).has_value());
    EXPECT_FALSE(queue.closed());
}

TEST(HandoverQueue, AWaitingConsumerWakesForAPushAndForClose) {
    HandoverQueue<int> queue(1);
    std::optional<int> got;
    std::thread consumer([&] { got = queue.pop(); });
    queue.push(42);
    consumer.join();
    ASSERT_TRUE(got.has_value());
    EXPECT_EQ(*got, 42);
    std::thread waiting([&] { got = queue.pop(); });
    queue.close();
    waiting.join();
    EXPECT_FALSE(got.has_value());
}

TEST(HandoverQueue, DrainTakesEverythingAndCapacityZeroIsRefused) {
    HandoverQueue<int> queue(4);
    for (int i = 0; i < 6; ++i) queue.push(i);
    EXPECT_EQ(queue.drain(), (std::vector<int>{2, 3, 4, 5}));
    EXPECT_EQ(queue.droppedCount(), 2u);
    EXPECT_THROW(HandoverQueue<int>(0), std::invalid_argument);
}

TEST(HandoverQueue, WaitForRoomNeverDropsAndHoldsTheProducerAtCapacity) {
    HandoverQueue<int> queue(1, QueueOverflow::WaitForRoom);
    std::atomic<int> pushed{0};
    std::thread producer([&] {
        for (int i = 0; i < 50; ++i) {
            EXPECT_FALSE(queue.push(i).has_value()) << "nothing is dropped";
            ++pushed;
        }
        queue.close();
    });
    // The producer cannot run ahead: with one slot it has pushed at most one more than was taken.
    std::vector<int> got;
    while (std::optional<int> item = queue.pop()) {
        EXPECT_LE(pushed.load(), static_cast<int>(got.size()) + 2);
        got.push_back(*item);
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    producer.join();
    std::vector<int> expected(50);
    for (int i = 0; i < 50; ++i) expected[i] = i;
    EXPECT_EQ(got, expected) << "every item, in order";
    EXPECT_EQ(queue.droppedCount(), 0u);
}

TEST(HandoverQueue, CloseReleasesAProducerWaitingForRoom) {
    HandoverQueue<int> queue(1, QueueOverflow::WaitForRoom);
    queue.push(1);
    std::optional<int> handedBack;
    bool roomSeen = true;
    std::thread producer([&] {
        roomSeen = queue.waitForRoom();
        handedBack = queue.push(2);
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    queue.close();
    producer.join();
    EXPECT_FALSE(roomSeen) << "waitForRoom reports the close";
    ASSERT_TRUE(handedBack.has_value()) << "a push after close hands the item back";
    EXPECT_EQ(*handedBack, 2);
    EXPECT_EQ(*queue.pop(), 1) << "what was queued is still delivered";
}

}  // namespace
}  // namespace spectramap
