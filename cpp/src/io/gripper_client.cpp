#include "pivotplan/io/gripper_client.hpp"

#include <algorithm>
#include <cmath>

#include "monotonic_us.hpp"
#include "pivotplan/io/tcp_client.hpp"

namespace pivotplan {

using detail::monotonicUs;

GripperClient::GripperClient(const GripperClientOptions& options)
    : opt_(options),
      dec_(options.max_payload),
      can_stream_(can_bus_, 0, 1),
      backoff_us_(std::max(0, options.backoff_initial_us)) {}

IoStatus GripperClient::connectTcp(const std::string& host, int port) {
  kind_ = GripperTransport::Tcp;
  address_ = host;
  port_or_baud_ = port;
  stream_ = &tcp_;
  return openTransport();
}

IoStatus GripperClient::connectSerial(const std::string& device, int baud) {
  kind_ = GripperTransport::Serial;
  address_ = device;
  port_or_baud_ = baud;
  stream_ = &serial_;
  return openTransport();
}

IoStatus GripperClient::connectCan(const std::string& iface, std::uint32_t can_id) {
  if (can_id >= kCanMaxExtendedId) return IoStatus::InvalidArgument;
  kind_ = GripperTransport::Can;
  address_ = iface;
  can_id_ = can_id;
  can_stream_.setIds(can_id, can_id + 1);
  stream_ = &can_stream_;
  return openTransport();
}

void GripperClient::attach(ByteStream& stream) noexcept {
  kind_ = GripperTransport::External;
  stream_ = &stream;
  dec_.reset();
  rx_pos_ = rx_len_ = 0;
}

// (Re)open the remembered transport; a fresh connection starts with an empty decoder.
IoStatus GripperClient::openTransport() noexcept {
  IoStatus s = IoStatus::InvalidArgument;
  errno_ = 0;
  switch (kind_) {
    case GripperTransport::Tcp:
      s = ::pivotplan::connectTcp(address_.c_str(), port_or_baud_, opt_.connect_timeout_us, &tcp_,
                                  &errno_);
      break;
    case GripperTransport::Serial:
      s = serial_.open(address_, port_or_baud_);
      errno_ = serial_.errnoValue();
      break;
    case GripperTransport::Can:
      s = can_bus_.open(address_.c_str(), can_id_ + 1);
      errno_ = can_bus_.errnoValue();
      break;
    case GripperTransport::External: s = stream_->isOpen() ? IoStatus::Ok : IoStatus::Closed; break;
    case GripperTransport::None: break;
  }
  dec_.reset();
  rx_pos_ = rx_len_ = 0;
  if (s == IoStatus::Ok) {
    backoff_us_ = std::max(0, opt_.backoff_initial_us);
    next_attempt_us_ = 0;
  } else {
    ++stats_.connect_failures;
    next_attempt_us_ = monotonicUs() + backoff_us_;
    backoff_us_ = std::min(std::max(1, backoff_us_ * 2), std::max(1, opt_.backoff_max_us));
  }
  return s;
}

IoStatus GripperClient::reconnect() noexcept {
  if (kind_ == GripperTransport::None || kind_ == GripperTransport::External)
    return stream_ && stream_->isOpen() ? IoStatus::Ok : IoStatus::Closed;
  if (monotonicUs() < next_attempt_us_) return IoStatus::Timeout;
  if (stream_->isOpen()) stream_->close();
  const IoStatus s = openTransport();
  if (s != IoStatus::Ok) return s;
  ++stats_.reconnects;
  WsgGraspState g;
  const IoStatus q = graspState(&g);  // surfaces a fault left by the lost link
  return (q == IoStatus::Ok || q == IoStatus::DeviceError) ? IoStatus::Ok : q;
}

void GripperClient::linkLost() noexcept {
  ++stats_.link_losses;
  if (stream_) {
    errno_ = stream_->errnoValue();
    stream_->close();
  }
  dec_.reset();
  rx_pos_ = rx_len_ = 0;
  next_attempt_us_ = monotonicUs() + backoff_us_;
}

IoStatus GripperClient::send(const WsgRequest& request) noexcept {
  if (!stream_) return IoStatus::Closed;
  if (!stream_->isOpen()) {
    const IoStatus r = reconnect();
    if (r != IoStatus::Ok) return r == IoStatus::Timeout ? IoStatus::Closed : r;
  }
  std::size_t n = 0, written = 0;
  const IoStatus e = request.encode(tx_, sizeof tx_, &n);
  if (e != IoStatus::Ok) return e;
  const IoStatus w = stream_->write(tx_, n, &written, opt_.reply_timeout_us);
  ++stats_.commands;
  if (w == IoStatus::Closed || w == IoStatus::IoError) {
    linkLost();
    return IoStatus::Closed;
  }
  return w;
}

// The next whole frame before the deadline: Ok, Timeout, Closed.
IoStatus GripperClient::nextFrame(long long deadline_us, WsgFrame* frame) noexcept {
  for (;;) {
    while (rx_pos_ < rx_len_ || dec_.pending()) {
      std::size_t used = 0;
      const IoStatus d = dec_.feed(rx_ + rx_pos_, rx_len_ - rx_pos_, &used, frame);
      rx_pos_ += used;
      if (d == IoStatus::Ok) return IoStatus::Ok;
      if (d == IoStatus::Timeout) break;  // BadCrc / TooLong: counted, keep going
    }
    const long long left = deadline_us - monotonicUs();
    if (left <= 0) return IoStatus::Timeout;
    const IoStatus r = stream_->read(rx_, sizeof rx_, &rx_len_, static_cast<int>(left));
    rx_pos_ = 0;
    if (r == IoStatus::Timeout) continue;
    if (r != IoStatus::Ok) {
      rx_len_ = 0;
      linkLost();
      return IoStatus::Closed;
    }
  }
}

void GripperClient::noteReply(const WsgReply& reply) noexcept {
  last_status_ = reply.status;
  if (reply.status == WsgStatus::AccessDenied) faulted_ = true;
}

IoStatus GripperClient::awaitReply(std::uint8_t id, int timeout_us, const std::uint16_t* seq,
                                   WsgReply* reply) noexcept {
  const long long deadline = monotonicUs() + std::max(0, timeout_us);
  const WsgDecoderStats before = dec_.stats();
  WsgFrame frame;
  for (;;) {
    const IoStatus f = nextFrame(deadline, &frame);
    if (f == IoStatus::Timeout) {  // say why nothing valid came, if something invalid did
      ++stats_.timeouts;
      if (dec_.stats().bad_crc != before.bad_crc) return IoStatus::BadCrc;
      if (dec_.stats().too_long != before.too_long) return IoStatus::TooLong;
    }
    if (f != IoStatus::Ok) return f;
    if (parseWsgReply(frame, reply) != IoStatus::Ok) return IoStatus::BadFrame;
    if (reply->id != id) {
      ++stats_.id_mismatches;
      return IoStatus::BadFrame;
    }
    if (reply->status == WsgStatus::CmdPending) continue;
    if (seq && reply->size >= 2 && wsgGetU16(reply->data) != *seq) {
      ++stats_.stale_replies;
      noteLateReply(*seq, wsgGetU16(reply->data));
      continue;
    }
    if (seq && *seq == seq_) {  // the answer to this client's own streaming request
      newest_seq_ = *seq;
      have_newest_ = true;
    }
    noteReply(*reply);
    if (reply->status != WsgStatus::Success) {
      ++stats_.device_errors;
      return IoStatus::DeviceError;
    }
    return IoStatus::Ok;
  }
}

// Sequence numbers wrap at 2^16: a - b as a signed distance.
static int seqAhead(std::uint16_t a, std::uint16_t b) noexcept {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(a - b));
}

void GripperClient::noteLateReply(std::uint16_t expected, std::uint16_t got) noexcept {
  const int age = seqAhead(expected, got);  // requests since the one it answers
  if (age <= 0 || age > kLateReplyWindow) return;
  if (have_newest_ && seqAhead(got, newest_seq_) <= 0) return;  // a replay, not an answer
  newest_seq_ = got;
  have_newest_ = true;
  ++stats_.late_replies;
}

IoStatus GripperClient::command(const WsgRequest& request, WsgReply* reply,
                                int timeout_us) noexcept {
  WsgReply local;
  if (!reply) reply = &local;
  const bool streaming =
      request.id == WsgCommand::StreamForce || request.id == WsgCommand::StreamSpeed;
  if (timeout_us < 0) timeout_us = streaming ? opt_.reply_timeout_us : opt_.command_timeout_us;
  const IoStatus s = send(request);
  if (s != IoStatus::Ok) return s;
  std::uint16_t seq = 0;
  if (streaming) seq = wsgGetU16(request.payload);
  return awaitReply(static_cast<std::uint8_t>(request.id), timeout_us, streaming ? &seq : nullptr,
                    reply);
}

IoStatus GripperClient::stream(const WsgRequest& request, WsgStreamState* state) noexcept {
  WsgReply reply;
  const IoStatus s = command(request, &reply);
  if (s != IoStatus::Ok) return s;
  WsgStreamState st;
  if (parseWsgStreamState(reply, &st) != IoStatus::Ok) return IoStatus::BadFrame;
  last_grasp_ = st.grasp;
  if (st.grasp == WsgGraspState::Error) faulted_ = true;
  if (state) *state = st;
  return IoStatus::Ok;
}

IoStatus GripperClient::streamForce(float force_n, WsgStreamState* state) noexcept {
  if (!std::isfinite(force_n)) return IoStatus::InvalidArgument;
  return stream(WsgRequest::streamForce(++seq_, force_n), state);
}

IoStatus GripperClient::streamSpeed(float speed_mm_s, WsgStreamState* state) noexcept {
  if (!std::isfinite(speed_mm_s)) return IoStatus::InvalidArgument;
  return stream(WsgRequest::streamSpeed(++seq_, speed_mm_s), state);
}

IoStatus GripperClient::graspState(WsgGraspState* state) noexcept {
  WsgReply reply;
  const IoStatus s = command(WsgRequest::simple(WsgCommand::GetGraspState), &reply);
  if (s != IoStatus::Ok) return s;
  if (reply.size < 1 || reply.data[0] > 7) return IoStatus::BadFrame;
  last_grasp_ = static_cast<WsgGraspState>(reply.data[0]);
  faulted_ = last_grasp_ == WsgGraspState::Error;
  if (state) *state = last_grasp_;
  return IoStatus::Ok;
}

IoStatus GripperClient::readValue(WsgCommand id, float* value) noexcept {
  WsgReply reply;
  const IoStatus s = command(WsgRequest::simple(id), &reply);
  if (s != IoStatus::Ok) return s;
  return wsgReplyF32(reply, 0, value);
}

IoStatus GripperClient::acknowledge() noexcept {
  const IoStatus s = command(WsgRequest::acknowledge(), nullptr);
  if (s == IoStatus::Ok) {
    faulted_ = false;
    last_grasp_ = WsgGraspState::Idle;
  }
  return s;
}

IoStatus GripperClient::disconnect() noexcept {
  if (!connected()) return IoStatus::Closed;
  const IoStatus s = command(WsgRequest::simple(WsgCommand::Disconnect), nullptr);
  if (stream_) stream_->close();
  next_attempt_us_ = 0;
  return s;
}

}  // namespace pivotplan
