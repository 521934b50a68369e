#include "pivotplan/io/can_stream.hpp"

#include "monotonic_us.hpp"

namespace pivotplan {

using detail::monotonicUs;

namespace {
/// Frames a read takes once it has bytes or its deadline has passed, before it returns (what
/// it has, or Timeout) on a bus busy with other ids.
constexpr int kExtraFrames = 64;
}  // namespace

CanStream::CanStream(CanBus& bus, std::uint32_t tx_id, std::uint32_t rx_id)
    : bus_(&bus), tx_(tx_id), rx_(rx_id, 1024) {}

IoStatus CanStream::read(std::uint8_t* buf, std::size_t capacity, std::size_t* got,
                         int timeout_us) noexcept {
  if (got) *got = 0;
  if (!buf || capacity == 0) return IoStatus::InvalidArgument;
  const long long deadline = monotonicUs() + (timeout_us > 0 ? timeout_us : 0);
  CanFrame frame;
  int extra = 0;
  // Take every frame already waiting, then wait for more only while nothing is buffered.
  for (;;) {
    const long long left = deadline - monotonicUs();
    const int wait = rx_.available() ? 0 : static_cast<int>(left > 0 ? left : 0);
    const IoStatus s = bus_->receive(&frame, wait);
    if (s == IoStatus::Ok) {
      rx_.push(frame);
      if (rx_.available() >= capacity) break;
      // Frames for other ids on a busy bus must not hold the read: once bytes are buffered
      // (the read returns what is waiting) or the deadline has passed, only a bounded number
      // more is taken.
      if ((rx_.available() || left <= 0) && ++extra > kExtraFrames) {
        if (rx_.available()) break;
        return IoStatus::Timeout;
      }
      continue;
    }
    if (rx_.available()) break;
    if (s != IoStatus::Timeout) return s;
    if (left <= 0) return IoStatus::Timeout;
  }
  const std::size_t n = rx_.read(buf, capacity);
  if (got) *got = n;
  return IoStatus::Ok;
}

IoStatus CanStream::write(const std::uint8_t* buf, std::size_t size, std::size_t* written,
                          int timeout_us) noexcept {
  if (written) *written = 0;
  if (!bus_->isOpen()) return IoStatus::Closed;
  tx_.begin(buf, size);
  CanFrame frame;
  std::size_t done = 0;
  // One deadline for the whole write, not one per frame (ByteStream's contract).
  const long long deadline = monotonicUs() + (timeout_us > 0 ? timeout_us : 0);
  while (tx_.next(&frame)) {
    const long long left = deadline - monotonicUs();
    const IoStatus s = bus_->send(frame, static_cast<int>(left > 0 ? left : 0));
    if (s != IoStatus::Ok) {
      if (written) *written = done;
      return s;
    }
    done += frame.dlc;
  }
  if (written) *written = done;
  return IoStatus::Ok;
}

}  // namespace pivotplan
