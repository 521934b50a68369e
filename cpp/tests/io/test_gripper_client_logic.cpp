// GripperClient's reply logic against a scripted stream (no emulator): pending replies are
// waited through, stale streaming replies skipped, a reply to another command is an error,
// non-finite values are refused, a closed stream is Closed.
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "pivotplan/io/gripper_client.hpp"

namespace pivotplan {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Answers every write with the next scripted chunk of bytes; records what was written.
class ScriptedStream final : public ByteStream {
 public:
  std::vector<Bytes> replies;  // one per write
  std::vector<Bytes> written;
  Bytes pending;
  bool open = true;
  IoStatus read(std::uint8_t* buf, std::size_t cap, std::size_t* got, int) noexcept override {
    *got = 0;
    if (!open) return IoStatus::Closed;
    if (pending.empty()) return IoStatus::Timeout;
    const std::size_t n = std::min(cap, pending.size());
    std::memcpy(buf, pending.data(), n);
    pending.erase(pending.begin(), pending.begin() + static_cast<long>(n));
    *got = n;
    return IoStatus::Ok;
  }
  IoStatus write(const std::uint8_t* buf, std::size_t size, std::size_t* n, int) noexcept override {
    if (!open) return IoStatus::Closed;
    written.emplace_back(buf, buf + size);
    if (written.size() <= replies.size()) {
      const Bytes& r = replies[written.size() - 1];
      pending.insert(pending.end(), r.begin(), r.end());
    }
    *n = size;
    return IoStatus::Ok;
  }
  bool isOpen() const noexcept override { return open; }
  void close() noexcept override { open = false; }
};

Bytes frame(std::uint8_t id, const Bytes& payload) {
  Bytes out(payload.size() + kWsgOverhead);
  std::size_t n = 0;
  encodeWsgFrame(id, payload.data(), payload.size(), out.data(), out.size(), &n);
  return out;
}

Bytes streamReply(std::uint16_t seq, float width, float force, std::uint16_t status = 0) {
  Bytes p(kWsgStreamReplySize, 0);
  wsgPutU16(p.data(), status);
  wsgPutU16(p.data() + 2, seq);
  wsgPutF32(p.data() + 4, width);
  wsgPutF32(p.data() + 12, force);
  p[16] = static_cast<std::uint8_t>(WsgGraspState::Holding);
  return frame(0xB0, p);
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& b : parts) out.insert(out.end(), b.begin(), b.end());
  return out;
}

// Waits long enough that a loaded machine does not turn a reply already there into a timeout
// (a read starts only before the deadline): for tests that count replies across many calls.
GripperClientOptions patient() {
  GripperClientOptions o;
  o.reply_timeout_us = 100000;
  o.command_timeout_us = 100000;
  return o;
}

GripperClientOptions fast() {
  GripperClientOptions o;
  o.reply_timeout_us = 2000;
  o.command_timeout_us = 2000;
  return o;
}

TEST(GripperClientLogic, PendingThenFinal) {
  ScriptedStream s;
  s.replies = {cat({frame(0x21, {26, 0}), frame(0x21, {26, 0}), frame(0x21, {0, 0})})};
  GripperClient c(fast());
  c.attach(s);
  EXPECT_EQ(c.command(WsgRequest::move(0, 10.0f, 10.0f), nullptr), IoStatus::Ok);
  ASSERT_EQ(s.written.size(), 1u);
  EXPECT_EQ(s.written[0][3], 0x21);
}

TEST(GripperClientLogic, StaleStreamingRepliesAreSkipped) {
  ScriptedStream s;
  // The first request (seq 1) is answered late: its reply arrives with the second's (seq 2).
  s.replies = {{}, cat({streamReply(1, 50.0f, 1.0f), streamReply(2, 49.0f, 2.0f)})};
  GripperClient c(fast());
  c.attach(s);
  WsgStreamState st;
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);
  ASSERT_EQ(c.streamForce(2.0f, &st), IoStatus::Ok);
  EXPECT_EQ(st.seq, 2);
  EXPECT_EQ(st.force_n, 2.0f);
  EXPECT_EQ(c.stats().stale_replies, 1u);
  // The requests carried the sequence numbers 1 and 2 (u16 LE after the header).
  EXPECT_EQ(s.written[0][6], 1);
  EXPECT_EQ(s.written[1][6], 2);
}

TEST(GripperClientLogic, OnlyNewerLateRepliesShowALiveGripper) {
  ScriptedStream s;
  // Request 1 gets no answer in time; request 2 finds 1's reply (late: alive) and again 1's
  // reply (a replay) before its own; requests 3 and 4 find only 1's reply replayed.
  s.replies = {
      {},
      cat({streamReply(1, 50.0f, 1.0f), streamReply(1, 50.0f, 1.0f), streamReply(2, 49.0f, 2.0f)}),
      streamReply(1, 50.0f, 1.0f),
      streamReply(1, 50.0f, 1.0f)};
  GripperClient c(patient());
  c.attach(s);
  WsgStreamState st;
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);
  ASSERT_EQ(c.streamForce(2.0f, &st), IoStatus::Ok);
  EXPECT_EQ(c.stats().stale_replies, 2u);
  EXPECT_EQ(c.stats().late_replies, 1u);
  EXPECT_EQ(c.streamForce(3.0f, &st), IoStatus::Timeout);
  EXPECT_EQ(c.streamForce(4.0f, &st), IoStatus::Timeout);
  EXPECT_EQ(c.stats().stale_replies, 4u);
  EXPECT_EQ(c.stats().late_replies, 1u);  // replays of reply 1 are not answers
}

TEST(GripperClientLogic, LateRepliesCountAcrossTheSequenceWrap) {
  ScriptedStream s;
  GripperClient c(patient());
  c.attach(s);
  WsgStreamState st;
  // Run the sequence number up to 65534 with answered requests.
  for (int k = 1; k <= 65534; ++k) {
    s.replies.push_back(streamReply(static_cast<std::uint16_t>(k), 50.0f, 1.0f));
  }
  for (int k = 1; k <= 65534; ++k) ASSERT_EQ(c.streamForce(1.0f, &st), IoStatus::Ok);
  // 65535 is answered late (during request 0, after the wrap), and 0 during request 1.
  s.replies.push_back({});
  s.replies.push_back(streamReply(65535, 50.0f, 1.0f));
  s.replies.push_back(streamReply(0, 50.0f, 1.0f));
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);  // 65535
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);  // 0: finds 65535's reply
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);  // 1: finds 0's reply
  EXPECT_EQ(c.stats().late_replies, 2u);
  // A reply from further back than the window is not taken as an answer.
  s.replies.push_back(
      streamReply(static_cast<std::uint16_t>(2 - kLateReplyWindow - 1), 5.0f, 1.0f));
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::Timeout);  // 2
  EXPECT_EQ(c.stats().stale_replies, 3u);
  EXPECT_EQ(c.stats().late_replies, 2u);
}

TEST(GripperClientLogic, ReplyToAnotherCommandIsAnError) {
  ScriptedStream s;
  s.replies = {frame(0x22, {0, 0})};
  GripperClient c(fast());
  c.attach(s);
  EXPECT_EQ(c.command(WsgRequest::homing(0), nullptr), IoStatus::BadFrame);
  EXPECT_EQ(c.stats().id_mismatches, 1u);
}

TEST(GripperClientLogic, NonFiniteValuesAndShortRepliesAreRefused) {
  ScriptedStream s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  s.replies = {streamReply(1, nan, 1.0f), frame(0x43, {0, 0, 1}), frame(0x41, {0, 0, 9})};
  GripperClient c(fast());
  c.attach(s);
  WsgStreamState st;
  EXPECT_EQ(c.streamForce(1.0f, &st), IoStatus::BadFrame);
  float w = 0;
  EXPECT_EQ(c.readValue(WsgCommand::GetWidth, &w), IoStatus::BadFrame);
  WsgGraspState g;
  EXPECT_EQ(c.graspState(&g), IoStatus::BadFrame);  // 9 is no grasp state
  EXPECT_EQ(c.streamForce(nan, &st), IoStatus::InvalidArgument);
  EXPECT_EQ(s.written.size(), 3u);  // the NaN reference was never sent
}

TEST(GripperClientLogic, DeviceErrorAndClosedStream) {
  ScriptedStream s;
  s.replies = {frame(0x25, {16, 0})};  // AccessDenied
  GripperClient c(fast());
  c.attach(s);
  EXPECT_EQ(c.command(WsgRequest::grasp(60.0f, 50.0f), nullptr), IoStatus::DeviceError);
  EXPECT_EQ(c.lastStatus(), WsgStatus::AccessDenied);
  EXPECT_TRUE(c.faulted());
  s.open = false;
  EXPECT_EQ(c.command(WsgRequest::homing(0), nullptr), IoStatus::Closed);
  EXPECT_EQ(c.reconnect(), IoStatus::Closed);  // an external stream is not reopened
}

}  // namespace
}  // namespace pivotplan
