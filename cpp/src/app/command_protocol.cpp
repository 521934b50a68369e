#include "pivotplan/app/command_protocol.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "pivotplan/io/io_status.hpp"
#include "pivotplan/io/wsg_command.hpp"

namespace pivotplan {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool number(const std::string& s, double* v) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return errno == 0 && *end == '\0' && std::isfinite(*v);
}

bool integer(const std::string& s, long lo, long hi, int* v) {
  double d = 0;
  if (!number(s, &d) || d != std::floor(d) || d < lo || d > hi) return false;
  *v = static_cast<int>(d);
  return true;
}

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

const char* const kKnown =
    "grasp, hold, slip_avoidance, slip_avoidance_dynamic, pivot, release, open, ack, rebias, "
    "status, object, events, fire, q, shutdown";

bool parseCommandWord(const std::vector<std::string>& w, ParsedLine* out, std::string* error) {
  GraspCommand c;
  if (!parseGraspCommand(w[0].c_str(), &c)) return false;
  RtRequest& r = out->request;
  r.kind = RtRequestKind::Command;
  r.command = c;
  const bool takes = c == GraspCommand::Grasp || c == GraspCommand::Hold;
  const std::size_t want = c == GraspCommand::Hold ? 2 : 1;
  if (w.size() > (takes ? 2u : 1u) || w.size() < want)
    return fail(error, w[0] + (takes ? ": expected one force [N]" : ": takes no argument"));
  if (w.size() == 2) {
    if (!number(w[1], &r.value))
      return fail(error, w[0] + ": force '" + w[1] + "' is not a number");
    r.has_value = true;
  }
  return true;
}

bool parseOther(const std::vector<std::string>& w, ParsedLine* out, std::string* error) {
  RtRequest& r = out->request;
  const std::string& c = w[0];
  auto noArgs = [&](RtRequestKind k) {
    r.kind = k;
    return w.size() == 1 ? true : fail(error, c + ": takes no argument");
  };
  if (c == "ack") return noArgs(RtRequestKind::Ack);
  if (c == "rebias") return noArgs(RtRequestKind::Rebias);
  if (c == "status") return noArgs(RtRequestKind::Status);
  if (c == "shutdown") {
    out->kind = ParsedKind::Shutdown;
    return w.size() == 1 ? true : fail(error, c + ": takes no argument");
  }
  if (c == "object") {
    if (w.size() != 2) return fail(error, "object: expected a name or mu=<value>");
    out->kind = ParsedKind::Object;
    if (w[1].rfind("mu=", 0) == 0) {
      if (!number(w[1].substr(3), &out->mu) || !(out->mu > 0))
        return fail(error, "object: mu '" + w[1].substr(3) + "' is not a number > 0");
    } else {
      out->object_name = w[1];
    }
    return true;
  }
  if (c == "fire") {
    r.kind = RtRequestKind::Fire;
    if (w.size() == 2 && w[1] == "joints")
      r.fire = FireMode::Joints;
    else if (w.size() == 2 && w[1] == "time")
      r.fire = FireMode::Time;
    else if (w.size() == 2 && w[1] == "off")
      r.fire = FireMode::Off;
    else
      return fail(error, "fire: expected joints, time or off");
    return true;
  }
  if (c == "events") {
    out->kind = ParsedKind::Events;
    if (w.size() != 4 || !integer(w[1], 1, 1000000, &out->n_samples) ||
        !integer(w[2], 1, kRtMaxJoints, &out->n_joints) ||
        !integer(w[3], 0, 100000, &out->n_events))
      return fail(error, "events: expected <n_samples 1..1000000> <n_joints 1.." +
                             std::to_string(kRtMaxJoints) + "> <n_events 0..100000>");
    return true;
  }
  if (c == "q") {
    r.kind = RtRequestKind::JointState;
    if (w.size() < 2) return fail(error, "q: expected <t> <q_1> ... <q_n>");
    if (w.size() - 2 > static_cast<std::size_t>(kRtMaxJoints))
      return fail(error, "q: more than " + std::to_string(kRtMaxJoints) + " joints");
    if (!number(w[1], &r.t)) return fail(error, "q: time '" + w[1] + "' is not a number");
    r.n_joints = static_cast<int>(w.size() - 2);
    for (int i = 0; i < r.n_joints; ++i)
      if (!number(w[i + 2], &r.q[i]))
        return fail(error, "q: q_" + std::to_string(i + 1) + " '" + w[i + 2] + "' is not a number");
    return true;
  }
  return fail(error, "unknown command '" + c + "' (known: " + kKnown + ")");
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

}  // namespace

bool parseRequestLine(const std::string& line, ParsedLine* out, std::string* error) {
  *out = ParsedLine{};
  for (unsigned char ch : line)
    if (ch >= 0x80 || (ch < 0x20 && ch != '\t'))
      return fail(error, "request is not printable ASCII");
  const std::vector<std::string> w = split(line);
  if (w.empty()) return fail(error, "empty request (known: " + std::string(kKnown) + ")");
  out->name = w[0];
  std::string err;
  if (parseCommandWord(w, out, &err)) return true;
  if (!err.empty()) return fail(error, err);
  return parseOther(w, out, error);
}

bool parseSampleLine(const std::string& line, int n, double* q, std::string* error) {
  const std::vector<std::string> w = split(line);
  if (static_cast<int>(w.size()) != n)
    return fail(error, "expected " + std::to_string(n) + " joint positions, got " +
                           std::to_string(w.size()));
  for (int i = 0; i < n; ++i)
    if (!number(w[i], &q[i])) return fail(error, "'" + w[i] + "' is not a number");
  return true;
}

bool parseEventLine(const std::string& line, GraspCommandEvent* out, std::string* error) {
  const std::vector<std::string> w = split(line);
  if (w.size() != 4) return fail(error, "expected '<t> <command> <value> <sample>'");
  if (!number(w[0], &out->t)) return fail(error, "time '" + w[0] + "' is not a number");
  if (!parseGraspCommand(w[1].c_str(), &out->command))
    return fail(error, "unknown command '" + w[1] + "'");
  if (!number(w[2], &out->value)) return fail(error, "value '" + w[2] + "' is not a number");
  if (!integer(w[3], -1, 100000000, &out->sample))
    return fail(error, "sample '" + w[3] + "' is not an integer >= -1");
  return true;
}

std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
    } else if (c < 0x20 || c >= 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

std::string errorReply(const std::string& message) {
  return "{\"ok\": false, \"error\": " + jsonString(message) + "}";
}

std::string okReply(const std::string& members) { return "{\"ok\": true" + members + "}"; }

namespace {

std::string errorText(const RtReply& r, const ReplyContext& ctx) {
  const RtStatus& s = r.status;
  const std::string& c = ctx.request;
  switch (r.error) {
    case RtError::None: return c + ": failed";
    case RtError::NotAccepted:
      return c + ": not accepted in mode " + toString(s.mode) +
             (s.mode == GraspMode::Open ? " (grasp first)" : "");
    case RtError::InFault:
      return c + ": the gripper is in fault (" +
             (s.has_fault ? describeEvent(s.last_fault) : std::string("fault")) +
             "): send ack first";
    case RtError::SensorsNotReady:
      return c + ": refused in safe hold (" +
             (s.has_hold ? describeEvent(s.last_hold) : std::string("sensors")) + ")";
    case RtError::NotOpen:
      return c + ": the fingers must be open (mode " + toString(s.mode) + "; send open first)";
    case RtError::NoEvents: return c + ": no events loaded (send events first)";
    case RtError::WrongJointCount: return c + ": wrong number of joint positions for the plan";
    case RtError::BadJointState: return c + ": a joint position or the time is not finite";
    case RtError::GripperFailed:
      return c + ": gripper command failed: " + toString(static_cast<IoStatus>(r.detail)) +
             (static_cast<IoStatus>(r.detail) == IoStatus::DeviceError
                  ? std::string(" (") + toString(static_cast<WsgStatus>(r.detail2)) + ")"
                  : std::string());
    case RtError::AckFailed:
      return c + ": acknowledge failed: " + toString(static_cast<IoStatus>(r.detail));
    case RtError::ForceOutOfRange:
      return c + ": force outside [" + num(s.min_force) + ", " + num(s.max_force) + "] N";
    case RtError::Biasing:
      return c +
             ": the sensors are still taking their bias (rebias): wait until status shows "
             "every sensor biased";
  }
  return c + ": failed";
}

std::string statusMembers(const RtStatus& s, const ReplyContext& ctx) {
  std::ostringstream o;
  o << ", \"t\": " << num(s.t) << ", \"dynamic\": " << (s.dynamic ? "true" : "false")
    << ", \"control_status\": " << jsonString(toString(s.control_status))
    << ", \"force\": " << num(s.force) << ", \"fn_measured\": " << num(s.fn_measured)
    << ", \"fn_sa\": " << num(s.fn_sa) << ", \"fn_gp\": " << num(s.fn_gp)
    << ", \"hold_force\": " << num(s.hold_force) << ", \"periods\": " << s.periods
    << ", \"missed\": " << s.missed << ", \"lateness_us\": {\"p50\": " << num(s.lateness_p50)
    << ", \"p99\": " << num(s.lateness_p99) << ", \"max\": " << num(s.lateness_max) << "}";
  o << ", \"sensors\": [";
  for (int i = 0; i < 2; ++i)
    o << (i ? ", " : "")
      << "{\"status\": " << jsonString(toString(static_cast<IoStatus>(s.sensors[i].status)))
      << ", \"ok\": " << (s.sensors[i].ok ? "true" : "false")
      << ", \"silent_periods\": " << s.sensors[i].silent_periods
      << ", \"valid\": " << s.sensors[i].valid
      << ", \"biased\": " << (s.sensors[i].biased ? "true" : "false") << "}";
  o << "], \"gripper\": {\"status\": "
    << jsonString(toString(static_cast<IoStatus>(s.gripper_status)))
    << ", \"faulted\": " << (s.gripper_faulted ? "true" : "false")
    << ", \"grasp_state\": " << jsonString(toString(static_cast<WsgGraspState>(s.grasp_state)))
    << ", \"force\": " << num(s.gripper_force) << ", \"width_mm\": " << num(s.gripper_width) << "}";
  o << ", \"events\": {\"loaded\": " << s.events_loaded << ", \"fired\": " << s.events_fired
    << ", \"rejected\": " << s.events_rejected << ", \"next\": " << s.events_next
    << ", \"fire\": " << jsonString(toString(s.fire)) << "}";
  o << ", \"pending\": "
    << (s.pending == 255 ? std::string("null")
                         : jsonString(toString(static_cast<GraspCommand>(s.pending))));
  o << ", \"fault\": " << jsonString(s.has_fault ? describeEvent(s.last_fault) : "")
    << ", \"safe_hold\": " << jsonString(s.has_hold ? describeEvent(s.last_hold) : "");
  o << ", \"object\": {\"name\": " << jsonString(ctx.object) << ", \"mu\": " << num(s.mu) << "}";
  o << ", \"realtime\": {\"fifo\": " << (ctx.realtime.fifo ? "true" : "false")
    << ", \"mlockall\": " << (ctx.realtime.mlockall ? "true" : "false")
    << ", \"cpu_dma_latency\": " << (ctx.realtime.dma_latency ? "true" : "false")
    << ", \"note\": " << jsonString(ctx.realtime.note) << "}";
  o << ", \"log_dropped\": " << s.log_dropped;
  return o.str();
}

}  // namespace

std::string formatReply(const RtReply& r, const ReplyContext& ctx) {
  if (!r.ok) return errorReply(errorText(r, ctx));
  const RtStatus& s = r.status;
  std::string m = ", \"state\": " + jsonString(toString(s.state)) +
                  ", \"mode\": " + jsonString(toString(s.mode));
  if (r.deferred) m += ", \"deferred\": true";
  if (ctx.request == "q") {
    m += std::string(", \"fired\": ") + (r.fired ? "true" : "false");
    if (r.fired)
      m += ", \"event\": {\"t\": " + num(r.event.t) +
           ", \"command\": " + jsonString(toString(r.event.command)) +
           ", \"value\": " + num(r.event.value) +
           ", \"sample\": " + std::to_string(r.event.sample) + "}";
  }
  if (ctx.request == "status") m += statusMembers(s, ctx);
  return okReply(m);
}

}  // namespace pivotplan
