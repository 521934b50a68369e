// Device specs, the URL-like names of pivotplan.io (python/pivotplan/io/spec.py, which this
// mirrors): serial://DEVICE?baud=N, tcp://HOST:PORT, can://IFACE?id=N. Parsing is an API-edge
// call (allocates, throws).
#pragma once
#include <cstdint>
#include <string>

namespace pivotplan {

enum class DeviceScheme : std::uint8_t { Serial, Tcp, Can };

struct DeviceSpec {
  DeviceScheme scheme = DeviceScheme::Serial;
  std::string target;        ///< device path, host or CAN interface
  int port = 0;              ///< TCP port (0 otherwise)
  int baud = 1000000;        ///< serial rate [bit/s] (the tactile sensor's default)
  bool baud_given = false;   ///< ?baud= was in the spec
  std::uint32_t can_id = 0;  ///< CAN identifier of the requests
  std::string text;          ///< the spec as written
};

/// Parse and check a spec. Throws InputError "device spec '<spec>': <what is wrong>".
DeviceSpec parseDeviceSpec(const std::string& spec);

}  // namespace pivotplan
