// The bounded drop-oldest hand-over queue between a frame source and the pipeline.
#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "util/dropoldestqueue.h"

namespace spectramap {
namespace {

TEST(DropOldestQueue, KeepsTheNewestItemsAndHandsBackTheOldest) {
    DropOldestQueue<int> queue(2);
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

TEST(DropOldestQueue, CloseLetsTheConsumerFinishWhatIsLeft) {
    DropOldestQueue<std::unique_ptr<int>> queue(3);  // move-only items, like frames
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

TEST(DropOldestQueue, APopWithATimeoutReturnsEmptyHanded) {
    DropOldestQueue<int> queue(1);
    EXPECT_FALSE(queue.pop(std::chrono::milliseconds(1)).has_value());
    EXPECT_FALSE(queue.closed());
}

TEST(DropOldestQueue, AWaitingConsumerWakesForAPushAndForClose) {
    DropOldestQueue<int> queue(1);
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

TEST(DropOldestQueue, DrainTakesEverythingAndCapacityZeroIsRefused) {
    DropOldestQueue<int> queue(4);
    for (int i = 0; i < 6; ++i) queue.push(i);
    EXPECT_EQ(queue.drain(), (std::vector<int>{2, 3, 4, 5}));
    EXPECT_EQ(queue.droppedCount(), 2u);
    EXPECT_THROW(DropOldestQueue<int>(0), std::invalid_argument);
}

}  // namespace
}  // namespace spectramap
