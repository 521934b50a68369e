#include "pivotplan/app/device_spec.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <set>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {

[[noreturn]] void fail(const std::string& spec, const std::string& what) {
  throw InputError("device spec '" + spec + "': " + what);
}

long long toInt(const std::string& spec, const std::string& name, const std::string& v) {
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(v.c_str(), &end, 0);
  if (v.empty() || errno != 0 || *end != '\0') fail(spec, name + "='" + v + "' is not an integer");
  return x;
}

// The query "a=1&b=2" into spec fields; names allowed per scheme as in spec.py.
void parseQuery(const std::string& query, DeviceSpec* out) {
  const std::string allowed = out->scheme == DeviceScheme::Serial ? "baud"
                              : out->scheme == DeviceScheme::Tcp  ? "none"
                                                                  : "id";
  std::set<std::string> seen;
  std::size_t pos = 0;
  while (pos <= query.size() && !query.empty()) {
    std::size_t amp = query.find('&', pos);
    if (amp == std::string::npos) amp = query.size();
    const std::string item = query.substr(pos, amp - pos);
    pos = amp + 1;
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    // (No timeout option: the per-period and command deadlines are the config's
    // reply_timeout_ms and command_timeout_ms.)
    const bool ok = (key == "baud" && out->scheme == DeviceScheme::Serial) ||
                    (key == "id" && out->scheme == DeviceScheme::Can);
    if (!ok) fail(out->text, "unknown option '" + key + "' (allowed: " + allowed + ")");
    if (!seen.insert(key).second) fail(out->text, "option '" + key + "' given twice");
    const long long x = toInt(out->text, key, value);
    if (key == "baud") {
      if (x <= 0 || x > 100000000) fail(out->text, "baud must be > 0");
      out->baud = static_cast<int>(x);
      out->baud_given = true;
    } else {
      if (x < 0 || x > 0x1FFFFFFF) fail(out->text, "id is outside 0-0x1FFFFFFF");
      out->can_id = static_cast<std::uint32_t>(x);
    }
    if (amp == query.size()) break;
  }
  if (out->scheme == DeviceScheme::Can && !seen.count("id"))
    fail(out->text, "missing id (the CAN identifier)");
}

void parseTcp(const std::string& rest, DeviceSpec* out) {
  const std::size_t colon = rest.rfind(':');
  const std::string host = rest.substr(0, colon);
  if (host.empty()) fail(out->text, "missing host");
  if (colon == std::string::npos || colon + 1 == rest.size())
    fail(out->text, "missing port (the WSG default is 1000)");
  const std::string port = rest.substr(colon + 1);
  for (char c : port)
    if (c < '0' || c > '9') fail(out->text, "port is not a number in 0-65535");
  const long long p = port.size() > 5 ? 70000 : std::atoll(port.c_str());
  if (p > 65535) fail(out->text, "port is not a number in 0-65535");
  if (p == 0) fail(out->text, "missing port (the WSG default is 1000)");
  out->target = host;
  out->port = static_cast<int>(p);
}

}  // namespace

DeviceSpec parseDeviceSpec(const std::string& spec) {
  DeviceSpec out;
  out.text = spec;
  const std::size_t sep = spec.find("://");
  if (sep == std::string::npos)
    fail(spec, "expected serial://DEVICE?baud=N, tcp://HOST:PORT or can://IFACE?id=N");
  std::string scheme = spec.substr(0, sep);
  for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (scheme == "serial")
    out.scheme = DeviceScheme::Serial;
  else if (scheme == "tcp")
    out.scheme = DeviceScheme::Tcp;
  else if (scheme == "can")
    out.scheme = DeviceScheme::Can;
  else
    fail(spec, "unknown scheme '" + spec.substr(0, sep) + "' (serial, tcp, can)");
  std::string rest = spec.substr(sep + 3);
  const std::size_t q = rest.find('?');
  const std::string query = q == std::string::npos ? "" : rest.substr(q + 1);
  rest = rest.substr(0, q);
  parseQuery(query, &out);
  if (out.scheme == DeviceScheme::Serial) {
    if (rest.empty() || rest[0] != '/')
      fail(spec, "expected an absolute device path, e.g. serial:///dev/ttyUSB0");
    out.target = rest;
  } else if (out.scheme == DeviceScheme::Tcp) {
    parseTcp(rest, &out);
  } else {
    if (rest.empty() || (rest.find('/') != std::string::npos && rest.find('/') + 1 != rest.size()))
      fail(spec, "expected can://IFACE?id=N");
    if (rest.back() == '/') rest.pop_back();
    out.target = rest;
  }
  return out;
}

}  // namespace pivotplan
