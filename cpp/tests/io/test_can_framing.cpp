// The byte stream on CAN: fragmentation into 8-byte frames, reassembly, the CanStream over an
// in-memory bus, and SocketCAN on this kernel.
#include <cerrno>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "pivotplan/io/can_frame_queue.hpp"
#include "pivotplan/io/can_framing.hpp"
#include "pivotplan/io/can_stream.hpp"
#include "pivotplan/io/socket_can.hpp"

#ifndef PF_CAN
#define PF_CAN 29
#endif

namespace pivotplan {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(CanFraming, SplitsIntoEightByteFramesAndReassembles) {
  for (std::size_t size : {0u, 1u, 7u, 8u, 9u, 16u, 17u, 73u}) {
    Bytes msg(size);
    for (std::size_t i = 0; i < size; ++i) msg[i] = static_cast<std::uint8_t>(i * 37 + 1);
    CanFragmenter frag(0x100);
    frag.begin(msg.data(), msg.size());
    CanReassembler re(0x100);
    CanFrame f;
    std::size_t frames = 0, covered = 0;
    while (frag.next(&f)) {
      EXPECT_EQ(f.id, 0x100u);
      EXPECT_FALSE(f.extended);
      // every frame full except the last: dlc = min(8, bytes left)
      EXPECT_EQ(f.dlc, std::min<std::size_t>(8, size - covered));
      covered += f.dlc;
      ++frames;
      re.push(f);
    }
    EXPECT_EQ(frames, (size + 7) / 8);
    EXPECT_EQ(frames, CanFragmenter::frameCount(size));
    Bytes back(size + 4);
    ASSERT_EQ(re.read(back.data(), back.size()), size);
    back.resize(size);
    EXPECT_EQ(back, msg);
  }
}

TEST(CanFraming, IgnoresOtherIdsAndBadFrames) {
  CanReassembler re(0x101);
  CanFrame mine;
  mine.id = 0x101;
  mine.dlc = 2;
  mine.data[0] = 0xAA;
  mine.data[1] = 0x55;
  CanFrame other = mine;
  other.id = 0x100;
  CanFrame bad = mine;
  bad.dlc = 9;
  re.push(other);
  re.push(bad);
  re.push(mine);
  EXPECT_EQ(re.available(), 2u);
  EXPECT_EQ(re.stats().foreign_frames, 1u);
  EXPECT_EQ(re.stats().bad_frames, 1u);
  CanFragmenter ext(0x18FF0001);
  const std::uint8_t b = 1;
  ext.begin(&b, 1);
  CanFrame f;
  ASSERT_TRUE(ext.next(&f));
  EXPECT_TRUE(f.extended);
}

TEST(CanStream, BytesCrossAnInMemoryBus) {
  CanFrameQueue a_to_b(64), b_to_a(64);
  MemoryCanBus bus_a(a_to_b, b_to_a), bus_b(b_to_a, a_to_b);
  CanStream a(bus_a, 0x100, 0x101), b(bus_b, 0x101, 0x100);
  Bytes msg(21);
  for (std::size_t i = 0; i < msg.size(); ++i) msg[i] = static_cast<std::uint8_t>(0xF0 ^ i);
  std::size_t n = 0;
  ASSERT_EQ(a.write(msg.data(), msg.size(), &n, 1000), IoStatus::Ok);
  EXPECT_EQ(n, msg.size());
  EXPECT_EQ(a_to_b.size(), 3u);  // 8 + 8 + 5
  Bytes got(64);
  std::size_t total = 0, k = 0;
  while (total < msg.size() &&
         b.read(got.data() + total, got.size() - total, &k, 1000) == IoStatus::Ok)
    total += k;
  got.resize(total);
  EXPECT_EQ(got, msg);
  EXPECT_EQ(b.read(got.data(), 1, &k, 0), IoStatus::Timeout);
  bus_a.close();
  EXPECT_EQ(a.write(msg.data(), 1, &n, 0), IoStatus::Closed);
}

/// A bus flooded with frames for another id: every receive returns one at once (the first
/// `ours` of them for id 0x101, 3 bytes 0x42 ...).
class FloodedBus final : public CanBus {
 public:
  explicit FloodedBus(int ours = 0) : ours_(ours) {}
  IoStatus send(const CanFrame&, int) noexcept override { return IoStatus::Ok; }
  IoStatus receive(CanFrame* frame, int) noexcept override {
    *frame = CanFrame{};
    frame->id = received++ < ours_ ? 0x101 : 0x555;
    frame->dlc = 3;
    frame->data[0] = 0x42;
    return IoStatus::Ok;
  }
  bool isOpen() const noexcept override { return true; }
  void close() noexcept override {}
  long received = 0;

 private:
  int ours_;
};

TEST(CanStream, AReadOnABusBusyWithOtherIdsEndsAtItsDeadline) {
  // Before, a read only looked at its deadline after a receive failed, so a bus that never went
  // quiet held it forever.
  FloodedBus bus;
  CanStream s(bus, 0x100, 0x101);
  std::uint8_t buf[8];
  std::size_t got = 99;
  EXPECT_EQ(s.read(buf, sizeof buf, &got, 2000), IoStatus::Timeout);
  EXPECT_EQ(got, 0u);
  EXPECT_GT(bus.received, 0);
}

TEST(CanStream, AReadWithBytesReturnsThemOnABusBusyWithOtherIds) {
  // Our frame first, then the flood: the read returns our bytes after a bounded number of
  // frames, not at its 10 s deadline (before, it held them until the deadline).
  FloodedBus bus(1);
  CanStream s(bus, 0x100, 0x101);
  std::uint8_t buf[16];
  std::size_t got = 0;
  ASSERT_EQ(s.read(buf, sizeof buf, &got, 10000000), IoStatus::Ok);
  EXPECT_EQ(got, 3u);
  EXPECT_EQ(buf[0], 0x42);
  EXPECT_LE(bus.received, 1 + 65);
}

TEST(CanStream, APollStillTakesAFrameQueuedBehindOthers) {
  CanFrameQueue in(64), out(64);
  MemoryCanBus bus(out, in);
  CanFrame other;
  other.id = 0x555;
  other.dlc = 8;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(in.push(other));
  CanFrame mine;
  mine.id = 0x101;
  mine.dlc = 2;
  mine.data[0] = 0xAB;
  mine.data[1] = 0xCD;
  ASSERT_TRUE(in.push(mine));
  CanStream s(bus, 0x100, 0x101);
  std::uint8_t buf[8];
  std::size_t got = 0;
  ASSERT_EQ(s.read(buf, sizeof buf, &got, 0), IoStatus::Ok);
  ASSERT_EQ(got, 2u);
  EXPECT_EQ(buf[0], 0xAB);
  EXPECT_EQ(buf[1], 0xCD);
}

/// A bus that takes 20 ms per frame; a send given less time than that times out.
class SlowBus final : public CanBus {
 public:
  IoStatus send(const CanFrame&, int timeout_us) noexcept override {
    if (timeout_us < kFrameUs) {
      std::this_thread::sleep_for(std::chrono::microseconds(timeout_us));
      return IoStatus::Timeout;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(kFrameUs));
    return IoStatus::Ok;
  }
  IoStatus receive(CanFrame*, int) noexcept override { return IoStatus::Timeout; }
  bool isOpen() const noexcept override { return true; }
  void close() noexcept override {}
  static constexpr int kFrameUs = 20000;
};

TEST(CanStream, AWriteHasOneDeadlineNotOnePerFrame) {
  // Ten frames at 20 ms each, 50 ms given: with a deadline per frame all ten went out (200 ms).
  SlowBus bus;
  CanStream s(bus, 0x100, 0x101);
  std::uint8_t msg[80] = {};
  std::size_t written = 0;
  EXPECT_EQ(s.write(msg, sizeof msg, &written, 50000), IoStatus::Timeout);
  EXPECT_LT(written, sizeof msg);
  EXPECT_EQ(written % 8, 0u);
}

TEST(SocketCan, OpeningOnThisKernelIsAClearStatus) {
  // What this kernel says about AF_CAN decides the expectation.
  const int probe = ::socket(PF_CAN, SOCK_RAW, 1 /* CAN_RAW */);
  const int probe_errno = errno;
  if (probe >= 0) ::close(probe);
  SocketCanBus bus;
  const IoStatus s = bus.open("nocan0", 0x101);
  if (probe < 0 && probe_errno == EAFNOSUPPORT) {
    EXPECT_EQ(s, IoStatus::Unsupported);
    EXPECT_EQ(bus.errnoValue(), EAFNOSUPPORT);
  } else {
    EXPECT_EQ(s, IoStatus::OpenFailed);  // CAN exists, this interface does not
  }
  EXPECT_FALSE(bus.isOpen());
  CanFrame f;
  EXPECT_EQ(bus.send(f, 0), IoStatus::Closed);
  EXPECT_EQ(bus.receive(&f, 0), IoStatus::Closed);
  EXPECT_EQ(bus.open("a_name_longer_than_15", 1), IoStatus::InvalidArgument);
}

}  // namespace
}  // namespace pivotplan
