#include "pivotplan/io/serial_port.hpp"

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include "monotonic_us.hpp"

namespace pivotplan {

namespace {
bool baudConstant(int baud, speed_t* out) {
  struct Entry {
    int baud;
    speed_t c;
  };
  static const Entry kRates[] = {{9600, B9600},       {19200, B19200},     {38400, B38400},
                                 {57600, B57600},     {115200, B115200},   {230400, B230400},
                                 {460800, B460800},   {500000, B500000},   {576000, B576000},
                                 {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
                                 {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000},
                                 {3000000, B3000000}, {3500000, B3500000}, {4000000, B4000000}};
  for (const Entry& e : kRates)
    if (e.baud == baud) {
      *out = e.c;
      return true;
    }
  return false;
}
}  // namespace

bool serialBaudSupported(int baud) noexcept {
  speed_t s;
  return baudConstant(baud, &s);
}

IoStatus pollFd(int fd, short events, int timeout_us, int* err) noexcept {
  if (fd < 0) return IoStatus::Closed;
  pollfd p{fd, events, 0};
  // ppoll: the wait to the microsecond (poll's milliseconds rounded a 0.8 ms wait up to 1 ms,
  // half a 500 Hz period); after a signal, only what is left of it.
  const long long deadline = detail::monotonicUs() + (timeout_us > 0 ? timeout_us : 0);
  int r;
  for (;;) {
    const long long left = std::max(0LL, deadline - detail::monotonicUs());
    const timespec ts{static_cast<time_t>(left / 1000000),
                      static_cast<long>(left % 1000000) * 1000};
    r = ::ppoll(&p, 1, &ts, nullptr);
    if (!(r < 0 && errno == EINTR)) break;
  }
  if (r < 0) {
    if (err) *err = errno;
    return IoStatus::IoError;
  }
  if (r == 0) return IoStatus::Timeout;
  if (p.revents & events) return IoStatus::Ok;  // data (even with HUP pending) comes first
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return IoStatus::Closed;
  return IoStatus::Timeout;
}

SerialPort::~SerialPort() { close(); }

IoStatus SerialPort::open(const std::string& device, int baud) {
  close();
  speed_t speed;
  if (!baudConstant(baud, &speed)) return IoStatus::InvalidArgument;
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    errno_ = errno;
    return IoStatus::OpenFailed;
  }
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    errno_ = errno;
    ::close(fd);
    return IoStatus::OpenFailed;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    errno_ = errno;
    ::close(fd);
    return IoStatus::OpenFailed;
  }
  fd_ = fd;
  errno_ = 0;
  return IoStatus::Ok;
}

IoStatus fdRead(int fd, std::uint8_t* buf, std::size_t capacity, std::size_t* got, int timeout_us,
                int* err) noexcept {
  if (got) *got = 0;
  if (fd < 0) return IoStatus::Closed;
  if (!buf || capacity == 0) return IoStatus::InvalidArgument;
  const IoStatus ready = pollFd(fd, POLLIN, timeout_us, err);
  if (ready != IoStatus::Ok) return ready;
  const ssize_t n = ::read(fd, buf, capacity);
  if (n > 0) {
    if (got) *got = static_cast<std::size_t>(n);
    return IoStatus::Ok;
  }
  if (n == 0) return IoStatus::Closed;
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return IoStatus::Timeout;
  if (err) *err = errno;
  return (errno == EIO || errno == ECONNRESET) ? IoStatus::Closed : IoStatus::IoError;
}

IoStatus fdWrite(int fd, const std::uint8_t* buf, std::size_t size, std::size_t* written,
                 int timeout_us, int* err) noexcept {
  std::size_t done = 0;
  if (written) *written = 0;
  if (fd < 0) return IoStatus::Closed;
  // One deadline for the whole write (ByteStream's contract): a peer draining a little at a
  // time must not stretch it chunk by chunk.
  const long long deadline = detail::monotonicUs() + (timeout_us > 0 ? timeout_us : 0);
  while (done < size) {
    const long long left = std::max(0LL, deadline - detail::monotonicUs());
    const IoStatus ready = pollFd(fd, POLLOUT, static_cast<int>(left), err);
    if (ready != IoStatus::Ok) {
      if (written) *written = done;
      return ready;
    }
    ssize_t n = ::send(fd, buf + done, size - done, MSG_NOSIGNAL);
    if (n < 0 && errno == ENOTSOCK) n = ::write(fd, buf + done, size - done);
    if (n < 0) {
      if (errno == EAGAIN || errno == EINTR) {
        if (detail::monotonicUs() < deadline) continue;
        if (written) *written = done;
        return IoStatus::Timeout;
      }
      if (err) *err = errno;
      if (written) *written = done;
      return (errno == EIO || errno == EPIPE || errno == ECONNRESET) ? IoStatus::Closed
                                                                     : IoStatus::IoError;
    }
    done += static_cast<std::size_t>(n);
  }
  if (written) *written = done;
  return IoStatus::Ok;
}

IoStatus SerialPort::read(std::uint8_t* buf, std::size_t capacity, std::size_t* got,
                          int timeout_us) noexcept {
  return fdRead(fd_, buf, capacity, got, timeout_us, &errno_);
}

IoStatus SerialPort::write(const std::uint8_t* buf, std::size_t size, std::size_t* written,
                           int timeout_us) noexcept {
  return fdWrite(fd_, buf, size, written, timeout_us, &errno_);
}

void SerialPort::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void SerialPort::flushInput() noexcept {
  if (fd_ >= 0) ::tcflush(fd_, TCIFLUSH);
}

}  // namespace pivotplan
