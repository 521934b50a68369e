#include "pivotplan/sim/gripper_emulator.hpp"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>
#include <netinet/in.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <sys/socket.h>
#include <unistd.h>

#include "pivotplan/io/fd_stream.hpp"
#include "pivotplan/io/serial_port.hpp"

namespace pivotplan {

namespace {
long long nowUs() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000LL + ts.tv_nsec / 1000;
}
constexpr double kMm = 1000.0;             // [mm/m]
constexpr double kGraspTolerance = 0.010;  // nominal width vs. the object [m]
}  // namespace

struct GripperEmulator::Reply {
  std::uint8_t id = 0;
  WsgStatus status = WsgStatus::Success;
  std::uint8_t data[40] = {};
  std::size_t size = 0;
  void f32(float v) noexcept {
    wsgPutF32(data + size, v);
    size += 4;
  }
  void u16(std::uint16_t v) noexcept {
    wsgPutU16(data + size, v);
    size += 2;
  }
  void u8(std::uint8_t v) noexcept { data[size++] = v; }
};

GripperEmulator::GripperEmulator(GripperPlant& plant, const GripperEmulatorOptions& options)
    : plant_(plant),
      opt_(options),
      dec_(options.max_payload),
      force_limit_(options.force_limit_n) {}

GripperEmulator::~GripperEmulator() { stop(); }

void GripperEmulator::inject(const GripperFaults& faults) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  faults_ = faults;
}

WsgGraspState GripperEmulator::graspState() const noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  if (faulted_) return WsgGraspState::Error;
  if (grasp_ == WsgGraspState::Holding && !plant_.holding()) return WsgGraspState::PartLost;
  return grasp_;
}

void GripperEmulator::linkOpened() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  announced_ = false;
  dec_.reset();
}

void GripperEmulator::linkLost() noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!announced_) faulted_ = true;
  announced_ = false;
}

void GripperEmulator::handleBytes(const std::uint8_t* data, std::size_t size,
                                  ByteStream& out) noexcept {
  std::size_t pos = 0;
  WsgFrame frame;
  for (;;) {
    std::size_t used = 0;
    const IoStatus s = dec_.feed(data + pos, size - pos, &used, &frame);
    pos += used;
    if (s == IoStatus::Ok)
      handleFrame(frame, out);
    else if (s == IoStatus::Timeout)
      break;
  }
}

void GripperEmulator::handleFrame(const WsgFrame& frame, ByteStream& out) noexcept {
  std::lock_guard<std::mutex> lock(mutex_);
  const GripperFaults faults = faults_;
  faults_ = GripperFaults{};
  ++served_;
  if (faults.part_lost && plant_.holding()) plant_.loseObject();
  if (faults.close_line) {
    out.close();
    return;  // the serving loop sees the closed stream and reports the lost link
  }
  if (faults.silent) return;
  if (faults.replay) {
    std::size_t written = 0;
    if (last_stream_size_ > 0) out.write(last_stream_frame_, last_stream_size_, &written, 100000);
    return;
  }
  Reply reply;
  reply.id = frame.id;
  bool pending = false;
  dispatch(frame, &reply, &pending);
  if (faults.error_status != 0) reply.status = static_cast<WsgStatus>(faults.error_status);
  if (pending) {
    Reply interim;
    interim.id = frame.id;
    interim.status = WsgStatus::CmdPending;
    sendReply(interim, out, GripperFaults{});
  }
  sendReply(reply, out, faults);
}

bool GripperEmulator::dispatch(const WsgFrame& f, Reply* r, bool* pending) noexcept {
  const auto id = static_cast<WsgCommand>(f.id);
  switch (id) {
    case WsgCommand::Loop:
      std::memcpy(r->data, f.payload, std::min(f.size, sizeof r->data));
      r->size = std::min(f.size, sizeof r->data);
      return true;
    case WsgCommand::Disconnect: announced_ = true; return true;
    case WsgCommand::Homing:
    case WsgCommand::Move:
    case WsgCommand::Grasp:
    case WsgCommand::Release: return motion(f, r, pending);
    case WsgCommand::Stop: return true;
    case WsgCommand::FastStop: faulted_ = true; return true;
    case WsgCommand::AckFault:
      if (f.size != 3 || std::memcmp(f.payload, "ack", 3) != 0) {
        r->status = WsgStatus::CmdFormatError;
        return false;
      }
      faulted_ = false;
      if (grasp_ == WsgGraspState::Error) grasp_ = WsgGraspState::Idle;
      return true;
    case WsgCommand::SetForceLimit: {
      const float v = f.size == 4 ? wsgGetF32(f.payload) : 0.0f;
      if (f.size != 4)
        r->status = WsgStatus::CmdFormatError;
      else if (!std::isfinite(v) || v <= 0.0f || v > plant_.maxForce())
        r->status = WsgStatus::RangeError;
      else
        force_limit_ = v;
      return r->status == WsgStatus::Success;
    }
    case WsgCommand::GetForceLimit: r->f32(force_limit_); return true;
    case WsgCommand::GetGraspState: {
      WsgGraspState g = faulted_ ? WsgGraspState::Error : grasp_;
      if (g == WsgGraspState::Holding && !plant_.holding()) g = WsgGraspState::PartLost;
      r->u8(static_cast<std::uint8_t>(g));
      return true;
    }
    case WsgCommand::GetWidth: r->f32(static_cast<float>(plant_.width() * kMm)); return true;
    case WsgCommand::GetSpeed: r->f32(static_cast<float>(plant_.speed() * kMm)); return true;
    case WsgCommand::GetForce: r->f32(static_cast<float>(plant_.force())); return true;
    case WsgCommand::StreamForce:
    case WsgCommand::StreamSpeed: streaming(f, r); return true;
  }
  r->status = WsgStatus::CmdUnknown;
  return false;
}

bool GripperEmulator::motion(const WsgFrame& f, Reply* r, bool* pending) noexcept {
  const auto id = static_cast<WsgCommand>(f.id);
  if (faulted_) {
    r->status = WsgStatus::AccessDenied;
    return false;
  }
  const std::size_t need = id == WsgCommand::Homing ? 1 : id == WsgCommand::Move ? 9 : 8;
  if (f.size != need) {
    r->status = WsgStatus::CmdFormatError;
    return false;
  }
  const std::size_t off = id == WsgCommand::Move ? 1 : 0;
  const double w =
      id == WsgCommand::Homing ? plant_.maxOpening() * kMm : wsgGetF32(f.payload + off);
  const double v = id == WsgCommand::Homing ? 1.0 : wsgGetF32(f.payload + off + 4);
  if (!std::isfinite(w) || !std::isfinite(v) || w < 0 || w > plant_.maxOpening() * kMm || v <= 0) {
    r->status = WsgStatus::RangeError;
    return false;
  }
  const bool holding = plant_.holding();
  if (holding && (id == WsgCommand::Move || id == WsgCommand::Grasp)) {
    r->status = WsgStatus::AlreadyRunning;
    return false;
  }
  *pending = true;
  if (id == WsgCommand::Grasp) {
    if (std::abs(w / kMm - plant_.objectWidth()) > kGraspTolerance) {
      plant_.moveTo(std::max(0.0, w / kMm - kGraspTolerance));
      grasp_ = WsgGraspState::NoPartFound;
      r->status = WsgStatus::CmdFailed;
      return false;
    }
    plant_.grasp(force_limit_);
    reference_ = force_limit_;
    speed_control_ = false;
    grasp_ = WsgGraspState::Holding;
    return true;
  }
  if (id == WsgCommand::Move)
    plant_.moveTo(w / kMm);
  else
    plant_.release(w / kMm);
  reference_ = 0.0;
  grasp_ = WsgGraspState::Idle;
  return true;
}

void GripperEmulator::streaming(const WsgFrame& f, Reply* r) noexcept {
  if (f.size != 6) {
    r->status = WsgStatus::CmdFormatError;
    return;
  }
  const std::uint16_t seq = wsgGetU16(f.payload);
  const float value = wsgGetF32(f.payload + 2);
  if (faulted_)
    r->status = WsgStatus::AccessDenied;
  else if (!std::isfinite(value))
    r->status = WsgStatus::RangeError;
  else {
    speed_control_ = static_cast<WsgCommand>(f.id) == WsgCommand::StreamSpeed;
    reference_ = speed_control_ ? value / kMm : std::clamp<double>(value, 0.0, force_limit_);
    if (opt_.lockstep) plant_.step(reference_, speed_control_);
  }
  WsgGraspState g = faulted_ ? WsgGraspState::Error : grasp_;
  if (g == WsgGraspState::Holding && !plant_.holding()) g = WsgGraspState::PartLost;
  r->u16(seq);
  r->f32(static_cast<float>(plant_.width() * kMm));
  r->f32(static_cast<float>(plant_.speed() * kMm));
  r->f32(static_cast<float>(plant_.force()));
  r->u8(static_cast<std::uint8_t>(g));
}

void GripperEmulator::sendReply(const Reply& reply, ByteStream& out,
                                const GripperFaults& faults) noexcept {
  std::uint8_t payload[2 + sizeof reply.data];
  wsgPutU16(payload, static_cast<std::uint16_t>(reply.status));
  std::memcpy(payload + 2, reply.data, reply.size);
  std::uint8_t frame[sizeof payload + kWsgOverhead];
  std::size_t n = 0, written = 0;
  if (encodeWsgFrame(reply.id, payload, reply.size + 2, frame, sizeof frame, &n) != IoStatus::Ok)
    return;
  std::uint8_t garbage[64];
  for (int left = faults.garbage_bytes; left > 0;) {
    const int k = std::min<int>(left, sizeof garbage);
    for (int i = 0; i < k; ++i) {
      rng_ = rng_ * 1664525u + 1013904223u;
      garbage[i] = static_cast<std::uint8_t>(rng_ >> 24);
    }
    out.write(garbage, static_cast<std::size_t>(k), &written, 100000);
    left -= k;
  }
  const auto id = static_cast<WsgCommand>(reply.id);
  if (id == WsgCommand::StreamForce || id == WsgCommand::StreamSpeed) {
    static_assert(sizeof frame <= sizeof last_stream_frame_, "room for a streaming reply");
    std::memcpy(last_stream_frame_, frame, n);
    last_stream_size_ = n;
  }
  if (faults.corrupt) frame[kWsgHeaderSize] ^= 0x01;  // a status bit
  if (faults.bad_crc) frame[n - 1] ^= 0x5A;
  out.write(frame, faults.truncate ? n / 2 : n, &written, 100000);
}

void GripperEmulator::stepWallClock() noexcept {
  if (opt_.lockstep) return;
  const long long due = static_cast<long long>((nowUs() - t0_us_) * 1e-6 / plant_.period());
  if (due - steps_ > 100) steps_ = due - 100;  // do not chase a long stall
  for (; steps_ < due; ++steps_) {
    std::lock_guard<std::mutex> lock(mutex_);
    plant_.step(reference_, speed_control_);
  }
}

void GripperEmulator::serveLoop(ByteStream& stream) noexcept {
  std::uint8_t buf[256];
  while (!stop_ && stream.isOpen()) {
    std::size_t got = 0;
    const IoStatus s = stream.read(buf, sizeof buf, &got, 1000);
    if (s == IoStatus::Ok)
      handleBytes(buf, got, stream);
    else if (s != IoStatus::Timeout)
      break;
    stepWallClock();
  }
  stream.close();
  linkLost();
}

void GripperEmulator::tcpLoop() noexcept {
  while (!stop_) {
    int e = 0;
    if (pollFd(listen_fd_, POLLIN, 10000, &e) != IoStatus::Ok) {
      stepWallClock();
      continue;
    }
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    FdStream conn(fd);
    linkOpened();
    serveLoop(conn);
  }
}

int GripperEmulator::startTcp(int port, int* err) {
  stop();
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  if (fd < 0 || ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0 ||
      ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 1) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    if (err) *err = errno;
    if (fd >= 0) ::close(fd);
    return -1;
  }
  listen_fd_ = fd;
  stop_ = false;
  running_ = true;
  t0_us_ = nowUs();
  steps_ = 0;
  thread_ = std::thread([this] { tcpLoop(); });
  return ntohs(addr.sin_port);
}

std::string GripperEmulator::startPty() {
  stop();
  char name[256] = {};
  if (::openpty(&pty_master_, &pty_slave_, name, nullptr, nullptr) != 0) return {};
  // Raw mode on the line (the host configures its side too; this keeps echo off meanwhile).
  termios tio{};
  if (::tcgetattr(pty_slave_, &tio) == 0) {
    ::cfmakeraw(&tio);
    ::tcsetattr(pty_slave_, TCSANOW, &tio);
  }
  stop_ = false;
  running_ = true;
  t0_us_ = nowUs();
  steps_ = 0;
  const int master = pty_master_;
  thread_ = std::thread([this, master] {
    FdStream line(master);  // owns the master from here on
    linkOpened();
    serveLoop(line);
  });
  pty_master_ = -1;
  return name;
}

void GripperEmulator::startStream(ByteStream& stream) {
  stop();
  stop_ = false;
  running_ = true;
  t0_us_ = nowUs();
  steps_ = 0;
  thread_ = std::thread([this, &stream] {
    linkOpened();
    serveLoop(stream);
  });
}

void GripperEmulator::join() {
  if (thread_.joinable()) thread_.join();
}

void GripperEmulator::stop() {
  stop_ = true;
  join();
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (pty_slave_ >= 0) ::close(pty_slave_);
  listen_fd_ = pty_slave_ = -1;
  running_ = false;
}

}  // namespace pivotplan
