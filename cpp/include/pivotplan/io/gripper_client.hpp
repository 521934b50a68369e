// The host side of the WSG gripper protocol over any transport: send a command, wait for its
// reply, reconnect after a lost link.
//
// Behaviour:
//  - a reply with status CmdPending is an interim answer: the client keeps waiting for the
//    final one until the deadline;
//  - a reply whose id differs from the command's is an error (BadFrame, counted);
//  - a streaming reply with an older sequence number is a late answer to an earlier period: it
//    is skipped (counted) and the client keeps waiting;
//  - a non-zero final status is DeviceError (lastStatus() tells which);
//  - a read or write that finds the link closed closes the transport (Closed); the next call
//    reconnects, at most once per backoff interval (doubling from backoff_initial_us up to
//    backoff_max_us, reset by a successful connection);
//  - the gripper faults when the link is lost without the Disconnect announcement (and on
//    FastStop): it then refuses motion with AccessDenied and reports grasp state Error until
//    AckFault. After every reconnection the client asks for the grasp state, so faulted()
//    tells the caller to acknowledge().
//
// Real-time contract: command(), the stream calls and acknowledge() never allocate or throw
// (reconnecting to a TCP host given by name resolves it, which may allocate: pass an address).
// The connect*() calls that choose the transport are set-up calls.
#pragma once
#include <cstdint>
#include <string>

#include "pivotplan/io/can_stream.hpp"
#include "pivotplan/io/fd_stream.hpp"
#include "pivotplan/io/serial_port.hpp"
#include "pivotplan/io/socket_can.hpp"
#include "pivotplan/io/wsg_command.hpp"
#include "pivotplan/io/wsg_decoder.hpp"

namespace pivotplan {

struct GripperClientOptions {
  int reply_timeout_us = 20000;      ///< wait for a streaming reply [us]
  int command_timeout_us = 5000000;  ///< wait for the final reply of other commands [us]
  int connect_timeout_us = 200000;   ///< TCP connect deadline [us]
  int backoff_initial_us = 10000;    ///< first wait between reconnection attempts [us]
  int backoff_max_us = 1000000;      ///< longest wait between attempts [us]
  std::size_t max_payload = 64;      ///< largest reply payload accepted [bytes]
};

/// How many streaming requests back a late reply may answer and still count as alive.
constexpr int kLateReplyWindow = 1000;

/// Counters since construction. late_replies: of the stale replies, those that show a live
/// gripper: each answers a request sent at most kLateReplyWindow requests ago that is newer
/// than every request answered before (on time or late); a gripper replaying an old reply
/// adds none, however often it replays it.
struct GripperClientStats {
  std::uint64_t commands = 0;          ///< requests sent
  std::uint64_t timeouts = 0;          ///< commands without a final reply in time
  std::uint64_t id_mismatches = 0;     ///< replies to another command
  std::uint64_t stale_replies = 0;     ///< streaming replies of an earlier period (skipped)
  std::uint64_t late_replies = 0;      ///< of those, answers from a live gripper (see above)
  std::uint64_t device_errors = 0;     ///< final replies with a non-zero status
  std::uint64_t link_losses = 0;       ///< reads / writes that found the link closed
  std::uint64_t reconnects = 0;        ///< successful reconnections
  std::uint64_t connect_failures = 0;  ///< failed connection attempts
};

enum class GripperTransport : std::uint8_t { None, Tcp, Serial, Can, External };

class GripperClient {
 public:
  explicit GripperClient(const GripperClientOptions& options = {});
  GripperClient(const GripperClient&) = delete;
  GripperClient& operator=(const GripperClient&) = delete;

  // --- choosing the transport (set-up; each connects at once and remembers how to reconnect)
  /// TCP to host:port (the WSG default port is 1000).
  IoStatus connectTcp(const std::string& host, int port);
  /// A serial line at baud [bit/s].
  IoStatus connectSerial(const std::string& device, int baud);
  /// SocketCAN interface `iface`: requests on can_id, replies expected on can_id + 1.
  /// Unsupported on a kernel without CAN.
  IoStatus connectCan(const std::string& iface, std::uint32_t can_id);
  /// An external stream (not owned, must outlive the client); it is never reconnected.
  void attach(ByteStream& stream) noexcept;

  // --- protocol (real-time) ------------------------------------------------------------
  /// Send `request`, wait up to timeout_us [us] (< 0: the option for its kind) for its final
  /// reply (*reply points into the decoder until the next call). Ok, Timeout (nothing),
  /// BadCrc / TooLong (no valid reply, but a frame with a wrong CRC / an oversized length
  /// came), Closed, BadFrame (id mismatch, malformed reply), DeviceError (lastStatus()),
  /// IoError.
  IoStatus command(const WsgRequest& request, WsgReply* reply, int timeout_us = -1) noexcept;
  /// One period of force control: send the force reference [N], get the gripper's state.
  IoStatus streamForce(float force_n, WsgStreamState* state) noexcept;
  /// One period of speed control: the finger speed reference [mm/s] (> 0 closes).
  IoStatus streamSpeed(float speed_mm_s, WsgStreamState* state) noexcept;
  /// Ask for the grasp state (updates faulted()).
  IoStatus graspState(WsgGraspState* state) noexcept;
  /// Read a float reply (GetWidth [mm], GetSpeed [mm/s], GetForce [N], GetForceLimit [N]).
  IoStatus readValue(WsgCommand id, float* value) noexcept;
  /// AckFault ("ack"): leaves the fault state.
  IoStatus acknowledge() noexcept;
  /// Announce the disconnect (the gripper stays out of its fault state) and close.
  IoStatus disconnect() noexcept;
  /// Reconnect now if the backoff interval has passed (Timeout if not yet due); after a
  /// successful reconnection asks for the grasp state.
  IoStatus reconnect() noexcept;

  bool connected() const noexcept { return stream_ && stream_->isOpen(); }
  /// The gripper reported its fault state (Error / AccessDenied) and was not acknowledged.
  bool faulted() const noexcept { return faulted_; }
  WsgStatus lastStatus() const noexcept { return last_status_; }
  WsgGraspState lastGraspState() const noexcept { return last_grasp_; }
  GripperTransport transport() const noexcept { return kind_; }
  const GripperClientStats& stats() const noexcept { return stats_; }
  const WsgDecoder& decoder() const noexcept { return dec_; }
  const GripperClientOptions& options() const noexcept { return opt_; }
  /// errno of the last transport failure (0 if none).
  int lastErrno() const noexcept { return errno_; }

 private:
  IoStatus openTransport() noexcept;
  IoStatus send(const WsgRequest& request) noexcept;
  IoStatus awaitReply(std::uint8_t id, int timeout_us, const std::uint16_t* seq,
                      WsgReply* reply) noexcept;
  IoStatus nextFrame(long long deadline_us, WsgFrame* frame) noexcept;
  IoStatus stream(const WsgRequest& request, WsgStreamState* state) noexcept;
  void linkLost() noexcept;
  void noteReply(const WsgReply& reply) noexcept;
  void noteLateReply(std::uint16_t expected, std::uint16_t got) noexcept;

  GripperClientOptions opt_;
  WsgDecoder dec_;
  GripperTransport kind_ = GripperTransport::None;
  ByteStream* stream_ = nullptr;
  FdStream tcp_;
  SerialPort serial_;
  SocketCanBus can_bus_;
  CanStream can_stream_;
  std::string address_;  // host, device or interface
  int port_or_baud_ = 0;
  std::uint32_t can_id_ = 0;
  std::uint8_t rx_[256] = {};
  std::size_t rx_pos_ = 0, rx_len_ = 0;
  std::uint8_t tx_[WsgRequest::kCapacity + kWsgOverhead] = {};
  std::uint16_t seq_ = 0;
  std::uint16_t newest_seq_ = 0;  // newest streaming request of seq_'s answered (on time or late)
  bool have_newest_ = false;
  long long next_attempt_us_ = 0;
  int backoff_us_ = 0;
  bool faulted_ = false;
  WsgStatus last_status_ = WsgStatus::Success;
  WsgGraspState last_grasp_ = WsgGraspState::Idle;
  GripperClientStats stats_;
  int errno_ = 0;
};

}  // namespace pivotplan
