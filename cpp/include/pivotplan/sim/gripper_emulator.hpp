// A WSG gripper emulator: the server side of the protocol in io/ (wsg_frame.hpp,
// wsg_command.hpp) over TCP on 127.0.0.1, a pseudo-terminal (serial) or any ByteStream (e.g.
// the CAN framing over an in-memory bus), driving a GripperPlant (GraspSim + tool motion).
//
// Behaviour modelled on the WSG:
//  - motion commands (Homing, Move, Grasp, Release) answer CmdPending at once and their final
//    status after the motion (which completes at once here);
//  - Grasp finds the object if the nominal width is within 10 mm of it (else NoPartFound and
//    CmdFailed), then holds it at the force limit;
//  - the link lost without the Disconnect announcement (or FastStop, or stop()) puts the
//    gripper in its fault state: grasp state Error, motion and streaming refused with
//    AccessDenied, until AckFault "ack";
//  - the streaming commands (our extension, wsg_command.hpp) set the force / speed reference
//    and answer the state; with lockstep each one advances the plant one sensor period,
//    otherwise the plant runs on the wall clock at the sensor rate.
// Fault injection (GripperFaults) acts once, on the next reply.
#pragma once
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "pivotplan/io/byte_stream.hpp"
#include "pivotplan/io/wsg_command.hpp"
#include "pivotplan/io/wsg_decoder.hpp"
#include "pivotplan/sim/gripper_plant.hpp"

namespace pivotplan {

/// Faults applied to the next reply (each once; several may be combined).
struct GripperFaults {
  int garbage_bytes = 0;           ///< pseudo-random bytes sent before the reply
  bool truncate = false;           ///< send only the first half of the reply frame
  bool corrupt = false;            ///< flip one payload bit (the CRC field is left as computed)
  bool bad_crc = false;            ///< send the reply with its CRC field altered
  bool silent = false;             ///< do not answer
  bool close_line = false;         ///< close the connection instead of answering
  std::uint16_t error_status = 0;  ///< answer with this status instead (0: none)
  bool part_lost = false;          ///< drop the held object now (grasp state PartLost)
  bool replay = false;  ///< send the last streaming reply again instead (a gripper stuck on it)
};

struct GripperEmulatorOptions {
  bool lockstep = false;         ///< streaming commands advance the plant one period each
  float force_limit_n = 40.0f;   ///< initial grasp force limit [N]
  std::size_t max_payload = 64;  ///< largest request payload accepted [bytes]
};

class GripperEmulator {
 public:
  /// plant: not owned, must outlive the emulator.
  GripperEmulator(GripperPlant& plant, const GripperEmulatorOptions& options = {});
  ~GripperEmulator();
  GripperEmulator(const GripperEmulator&) = delete;
  GripperEmulator& operator=(const GripperEmulator&) = delete;

  /// Listen on 127.0.0.1:port (0: a free port) and serve one connection at a time in a
  /// thread; returns the port, or -1 (errno in *err) if it cannot listen.
  int startTcp(int port = 0, int* err = nullptr);
  /// Serve a new pseudo-terminal in a thread; returns the path of its slave side (the
  /// gripper's serial device), empty on failure.
  std::string startPty();
  /// Serve `stream` (not owned; e.g. a CanStream over a MemoryCanBus) in a thread.
  void startStream(ByteStream& stream);
  /// Stop serving ("kill"): the thread ends, the connection and the listener close. A client
  /// that did not announce its disconnect leaves the gripper in its fault state.
  void stop();
  bool running() const noexcept { return running_; }

  /// Handle the bytes of one read from the host and answer on `out` (what the threads do;
  /// public for single-threaded use and tests).
  void handleBytes(const std::uint8_t* data, std::size_t size, ByteStream& out) noexcept;
  /// The link was lost: without a Disconnect announcement before it, the gripper faults.
  void linkLost() noexcept;
  /// A new connection starts (the announcement is cleared).
  void linkOpened() noexcept;

  void inject(const GripperFaults& faults) noexcept;
  bool faulted() const noexcept { return faulted_; }
  WsgGraspState graspState() const noexcept;
  float forceLimit() const noexcept { return force_limit_; }
  /// The finger wrench the plant produces now (GripperPlant::fingerWrench).
  bool fingerWrench(int finger, Wrench* w) const noexcept { return plant_.fingerWrench(finger, w); }
  GripperPlant& plant() noexcept { return plant_; }
  const WsgDecoderStats& decoderStats() const noexcept { return dec_.stats(); }
  std::uint64_t commandsServed() const noexcept { return served_; }

 private:
  struct Reply;
  void handleFrame(const WsgFrame& frame, ByteStream& out) noexcept;
  bool dispatch(const WsgFrame& frame, Reply* reply, bool* pending) noexcept;
  bool motion(const WsgFrame& frame, Reply* reply, bool* pending) noexcept;
  void streaming(const WsgFrame& frame, Reply* reply) noexcept;
  void sendReply(const Reply& reply, ByteStream& out, const GripperFaults& faults) noexcept;
  void serveLoop(ByteStream& stream) noexcept;
  void tcpLoop() noexcept;
  void stepWallClock() noexcept;
  void join();

  GripperPlant& plant_;
  GripperEmulatorOptions opt_;
  WsgDecoder dec_;
  mutable std::mutex mutex_;  // protocol state (handleBytes vs. the inspectors)
  GripperFaults faults_;
  std::atomic<bool> faulted_{false};
  bool announced_ = false;
  WsgGraspState grasp_ = WsgGraspState::Idle;
  float force_limit_;
  double reference_ = 0.0;  // force [N] or speed [m/s]
  bool speed_control_ = false;
  std::uint32_t rng_ = 0x12345678u;
  std::uint8_t last_stream_frame_[96] = {};  // the last streaming reply sent, encoded
  std::size_t last_stream_size_ = 0;
  std::atomic<std::uint64_t> served_{0};
  long long t0_us_ = 0, steps_ = 0;
  std::thread thread_;
  std::atomic<bool> running_{false}, stop_{false};
  int listen_fd_ = -1, pty_master_ = -1, pty_slave_ = -1;
};

}  // namespace pivotplan
