// SerialPort over a pseudo-terminal: bytes written on the master arrive on the port and back,
// a read with nothing to read times out, closing the master reads as Closed.
#include <fcntl.h>
#include <pty.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "pivotplan/io/fd_stream.hpp"
#include "pivotplan/io/serial_port.hpp"

namespace pivotplan {
namespace {

TEST(SerialPort, RoundTripOverPty) {
  int master = -1, slave = -1;
  char name[256];
  ASSERT_EQ(openpty(&master, &slave, name, nullptr, nullptr), 0);
  SerialPort port;
  ASSERT_EQ(port.open(name, 1000000), IoStatus::Ok);
  ::close(slave);  // the port holds its own descriptor
  const std::uint8_t msg[3] = {'a', 0x00, 0xFF};
  ASSERT_EQ(::write(master, msg, 3), 3);
  std::uint8_t buf[8];
  std::size_t got = 0, total = 0;
  while (total < 3 && port.read(buf + total, sizeof buf - total, &got, 200000) == IoStatus::Ok)
    total += got;
  ASSERT_EQ(total, 3u);
  EXPECT_EQ(buf[0], 'a');
  EXPECT_EQ(buf[1], 0x00);
  EXPECT_EQ(buf[2], 0xFF);
  std::size_t written = 0;
  ASSERT_EQ(port.write(msg, 3, &written, 200000), IoStatus::Ok);
  EXPECT_EQ(written, 3u);
  std::uint8_t back[3];
  ASSERT_EQ(::read(master, back, 3), 3);
  EXPECT_EQ(back[2], 0xFF);
  EXPECT_EQ(port.read(buf, sizeof buf, &got, 1000), IoStatus::Timeout);
  EXPECT_EQ(got, 0u);
  ::close(master);
  EXPECT_EQ(port.read(buf, sizeof buf, &got, 100000), IoStatus::Closed);
}

TEST(FdStream, AWriteHasOneDeadlineNotOnePerChunk) {
  // The peer drains 512 bytes every 2 ms for up to 5 s. A 4 MB write given 100 ms must give up
  // after about 100 ms; with a deadline per chunk it went on as long as the peer kept reading.
  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  const int small = 4096;
  ::setsockopt(sv[0], SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  FdStream stream;
  stream.adopt(sv[0]);
  std::atomic<bool> stop{false}, reader_done{false};
  std::thread reader([&] {
    std::vector<std::uint8_t> buf(512);
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!stop && std::chrono::steady_clock::now() < end) {
      (void)::read(sv[1], buf.data(), buf.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    reader_done = true;
  });
  std::vector<std::uint8_t> msg(4 << 20, 0x5A);
  std::size_t written = 0;
  const IoStatus s = stream.write(msg.data(), msg.size(), &written, 100000);
  const bool peer_still_reading = !reader_done;
  stop = true;
  stream.close();  // a reader blocked on an empty socket sees the end
  reader.join();
  ::close(sv[1]);
  EXPECT_EQ(s, IoStatus::Timeout);
  EXPECT_LT(written, msg.size());
  EXPECT_TRUE(peer_still_reading);
}

TEST(SerialPort, RefusesUnknownRateAndMissingDevice) {
  SerialPort port;
  EXPECT_EQ(port.open("/dev/null", 12345), IoStatus::InvalidArgument);
  EXPECT_EQ(port.open("/nonexistent/tty", 115200), IoStatus::OpenFailed);
  EXPECT_NE(port.errnoValue(), 0);
  EXPECT_FALSE(port.isOpen());
}

}  // namespace
}  // namespace pivotplan
