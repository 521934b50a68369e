// A serial line (termios, raw 8N1, no flow control) as a ByteStream. Works on USB serial
// adapters (/dev/ttyUSB*, /dev/ttyACM*) and on pseudo-terminals (the tests' emulated devices).
#pragma once
#include <string>

#include "pivotplan/io/byte_stream.hpp"

namespace pivotplan {

class SerialPort final : public ByteStream {
 public:
  SerialPort() = default;
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Open `device` at `baud` [bit/s]. Standard rates up to 4,000,000 are accepted (the
  /// tactile sensor runs at 1,000,000). Returns InvalidArgument for a rate termios does not
  /// know, OpenFailed (errnoValue()) if the device cannot be opened or configured. Allocates
  /// nothing after it returns.
  IoStatus open(const std::string& device, int baud);
  IoStatus read(std::uint8_t* buf, std::size_t capacity, std::size_t* got,
                int timeout_us) noexcept override;
  IoStatus write(const std::uint8_t* buf, std::size_t size, std::size_t* written,
                 int timeout_us) noexcept override;
  bool isOpen() const noexcept override { return fd_ >= 0; }
  void close() noexcept override;
  /// Discard bytes received and not read yet.
  void flushInput() noexcept;
  int fd() const noexcept { return fd_; }

 private:
  int fd_ = -1;
};

/// True if `baud` [bit/s] is a rate SerialPort::open can set (the standard rates it lists).
bool serialBaudSupported(int baud) noexcept;

/// Wait until fd is readable (events POLLIN) or writable (POLLOUT) for at most timeout_us [us]
/// (ppoll: to the microsecond, a signal does not restart the wait);
/// Ok, Timeout, Closed (POLLHUP/POLLERR) or IoError. Shared by the fd-based transports.
IoStatus pollFd(int fd, short events, int timeout_us, int* err) noexcept;
/// ByteStream::read on a non-blocking fd (serial line, pty, socket): waits up to timeout_us
/// for the first byte; EIO (a pty whose other end closed) and ECONNRESET read as Closed.
IoStatus fdRead(int fd, std::uint8_t* buf, std::size_t capacity, std::size_t* got, int timeout_us,
                int* err) noexcept;
/// ByteStream::write on a non-blocking fd: everything or what fit before timeout_us; sockets
/// are written with send(MSG_NOSIGNAL), so a closed peer is Closed (EPIPE), not SIGPIPE.
IoStatus fdWrite(int fd, const std::uint8_t* buf, std::size_t size, std::size_t* written,
                 int timeout_us, int* err) noexcept;

}  // namespace pivotplan
