#include "pivotplan/app/rt_config.hpp"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "config_nodes.hpp"
#include "pivotplan/common/error.hpp"
#include "pivotplan/io/can_bus.hpp"
#include "pivotplan/io/serial_port.hpp"

#ifndef PIVOTPLAN_SOURCE_DATA_DIR
#define PIVOTPLAN_SOURCE_DATA_DIR ""
#endif

namespace pivotplan {

namespace {

bool isFile(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool isDir(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string dirName(const std::string& p) {
  const std::size_t slash = p.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : p.substr(0, slash);
}

struct Ctx {
  std::string label;  // the config as given
  std::string base;   // its directory
  std::string resolve(const std::string& p) const {
    return p.empty() || p[0] == '/' ? p : base + "/" + p;
  }
};

// A path field: a non-empty string, resolved against the config's directory.
std::string pathField(detail::YamlFields& f, const Ctx& ctx, const char* key) {
  const std::string v = f.string(key);
  if (v.empty()) f.fail(key, "empty path");
  return ctx.resolve(v);
}

double positiveNumber(detail::YamlFields& f, const char* key, double def, double hi) {
  const double v = f.number(key, def);
  if (!(v > 0) || v > hi)
    f.fail(key, "must be in (0, " + std::to_string(static_cast<long>(hi)) + "], got " +
                    std::to_string(v));
  return v;
}

DeviceSpec deviceField(detail::YamlFields& f, const char* key) {
  DeviceSpec d;
  try {
    d = parseDeviceSpec(f.string(key));
  } catch (const InputError& e) {
    f.fail(key, e.what());
  }
  // What the drivers would refuse only when opening, refused here (with --check too).
  if (d.scheme == DeviceScheme::Serial && !serialBaudSupported(d.baud))
    f.fail(key, "baud " + std::to_string(d.baud) +
                    " is not a rate the serial driver sets (standard rates 9600 .. 4000000)");
  if (d.scheme == DeviceScheme::Can && d.can_id >= kCanMaxExtendedId)
    f.fail(key, "CAN id must be below 0x1FFFFFFF: the replies come on id + 1");
  return d;
}

// A per-period wait [ms]: 0 (not given: the default) or in [0.001, 1000] (the drivers count
// whole microseconds; a smaller value would wait 0 us and read every period as a timeout).
double replyTimeout(detail::YamlFields& f) {
  const double v = f.number("reply_timeout_ms", 0.0);
  if (f.has("reply_timeout_ms") && !(v >= 0.001 && v <= 1000))
    f.fail("reply_timeout_ms", "must be in [0.001, 1000] (1 us .. 1 s), got " + std::to_string(v));
  return v;
}

void parseSensor(detail::YamlFields& f, const Ctx& ctx, RtSensorConfig* s,
                 TactileCalibration* cal) {
  s->device = deviceField(f, "device");
  if (s->device.scheme != DeviceScheme::Serial)
    f.fail("device", "the tactile sensor is a serial device (serial://DEVICE?baud=N), got '" +
                         s->device.text + "'");
  s->mode =
      f.string("mode", "raw", {"raw", "framed"}) == "raw" ? TactileMode::Raw : TactileMode::Framed;
  const std::string given = f.string("calibration");
  s->calibration = ctx.resolve(given);
  if (!isFile(s->calibration)) f.fail("calibration", "file not found: " + given);
  CalibrationError err;
  if (cal->load(s->calibration, &err) != IoStatus::Ok)
    f.fail("calibration", given + ":" + std::to_string(err.line) + ": " + err.message);
  s->reply_timeout_ms = replyTimeout(f);
  s->frozen_limit = f.integer("frozen_limit", 0, 0, 100000);
  f.checkUnknown();
}

void parseSensors(detail::YamlFields& top, const Ctx& ctx, RtConfig* c) {
  const YAML::Node n = top.raw("sensors");
  if (!n.IsDefined()) top.fail("sensors", "missing");
  if (!n.IsSequence() || n.size() != 2)
    top.fail("sensors", "expected a list of exactly two sensors (finger 0, finger 1), got " +
                            detail::describeNode(n) +
                            (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
  for (int i = 0; i < 2; ++i) {
    detail::YamlFields f(n[i], ctx.label, "sensors[" + std::to_string(i) + "]");
    parseSensor(f, ctx, &c->sensors[i], &c->calibrations[i]);
    if (i == 1 && c->sensors[1].device.target == c->sensors[0].device.target)
      f.fail("device", "the same device as sensors[0] (" + c->sensors[0].device.target +
                           "): each finger has its own line");
  }
}

void parseGripper(detail::YamlFields& top, RtConfig* c) {
  detail::YamlFields f = top.mapping("gripper");
  RtGripperConfig& g = c->gripper;
  g.device = deviceField(f, "device");
  for (int i = 0; i < 2; ++i)
    if (g.device.scheme == DeviceScheme::Serial && g.device.target == c->sensors[i].device.target)
      f.fail("device",
             "the same device as sensors[" + std::to_string(i) + "] (" + g.device.target + ")");
  g.deadline_ms = positiveNumber(f, "deadline_ms", 20.0, 10000);
  g.reply_timeout_ms = replyTimeout(f);
  g.command_timeout_ms = positiveNumber(f, "command_timeout_ms", 5000.0, 600000);
  g.speed_mm_s = positiveNumber(f, "speed_mm_s", 50.0, 10000);
  g.open_width_mm = f.number("open_width_mm", 0.0);
  if (f.has("open_width_mm") && !(g.open_width_mm > 0 && g.open_width_mm <= 1000))
    f.fail("open_width_mm", "must be in (0, 1000], got " + std::to_string(g.open_width_mm));
  f.checkUnknown();
}

void parseController(detail::YamlFields& top, const Ctx& ctx, RtConfig* c) {
  const YAML::Node n = top.raw("controller");
  try {
    if (n.IsMap()) {
      c->controller_source = "inline";
      detail::YamlFields f(n, ctx.label, "controller");
      c->controller = detail::parseControllerConfig(f);
      return;
    }
    std::string path, given;
    if (!n.IsDefined()) {
      path = given = bundledDataFile("gripper.yaml");
      if (path.empty())
        top.fail("controller",
                 "no file given and the bundled gripper.yaml was not found "
                 "(set PIVOTPLAN_DATA_DIR)");
    } else {
      if (!n.IsScalar()) top.fail("controller", "expected a file name or a mapping");
      path = pathField(top, ctx, "controller");
      given = n.Scalar();
      if (!isFile(path)) top.fail("controller", "file not found: " + given);
    }
    c->controller_source = path;
    c->controller = loadControllerConfig(path, given);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(ctx.label + ": ", 0) == 0) throw;
    top.fail("controller", what);
  }
}

void parseKnowledgeBase(detail::YamlFields& top, const Ctx& ctx, RtConfig* c) {
  std::string given;
  if (top.has("knowledge_base")) {
    c->knowledge_base = pathField(top, ctx, "knowledge_base");
    given = top.node()["knowledge_base"].Scalar();
    if (!isFile(c->knowledge_base)) top.fail("knowledge_base", "file not found: " + given);
  } else {
    top.raw("knowledge_base");
    c->knowledge_base = given = bundledDataFile("objects.yaml");
    if (given.empty())
      top.fail("knowledge_base",
               "no file given and the bundled objects.yaml was not found "
               "(set PIVOTPLAN_DATA_DIR)");
  }
  try {
    c->kb = KnowledgeBase::load(c->knowledge_base, given);
  } catch (const InputError& e) {
    top.fail("knowledge_base", e.what());
  }
}

void parseObject(detail::YamlFields& top, RtConfig* c) {
  const YAML::Node n = top.raw("object");
  if (!n.IsDefined()) top.fail("object", "missing (a name in the knowledge base, or {mu: ...})");
  std::string name;
  double mu = 0, width = 0;
  if (n.IsScalar()) {
    name = n.Scalar();
  } else {
    if (!n.IsMap()) top.fail("object", "expected a name or a mapping {name, mu, width}");
    detail::YamlFields f(n, c->path, "object");
    name = f.string("name", std::string());
    mu = f.has("mu") ? positiveNumber(f, "mu", 0, 100) : f.number("mu", 0.0);
    width = f.has("width") ? positiveNumber(f, "width", 0, 1) : f.number("width", 0.0);
    if (name.empty() && mu == 0) f.fail("mu", "missing (give a name, a mu, or both)");
    f.checkUnknown();
  }
  if (!name.empty()) {
    const ObjectModel* o = c->kb.find(name);
    if (!o)
      top.fail("object", "unknown object '" + name + "' in " + c->knowledge_base +
                             " (known: " + c->kb.names() + ")");
    c->object = *o;
  } else {
    c->object = ObjectModel{};
  }
  if (mu > 0) c->object.mu = mu;
  if (width > 0) c->object.width = width;
}

void parseLog(detail::YamlFields& top, const Ctx& ctx, RtConfig* c) {
  if (!top.has("log")) {
    top.raw("log");
    return;
  }
  detail::YamlFields f = top.mapping("log");
  c->log.path = pathField(f, ctx, "path");
  if (!isDir(dirName(c->log.path))) f.fail("path", "directory not found: " + dirName(c->log.path));
  c->log.format =
      f.string("format", "binary", {"binary", "csv"}) == "csv" ? LogFormat::Csv : LogFormat::Binary;
  f.checkUnknown();
}

void parseRest(detail::YamlFields& top, const Ctx& ctx, RtConfig* c) {
  if (top.has("socket")) {
    c->socket = pathField(top, ctx, "socket");
  } else {
    top.raw("socket");
  }
  if (c->socket.size() > 100) top.fail("socket", "path longer than 100 bytes: " + c->socket);
  if (!isDir(dirName(c->socket))) top.fail("socket", "directory not found: " + dirName(c->socket));
  if (top.has("realtime")) {
    detail::YamlFields f = top.mapping("realtime");
    c->realtime.fifo_priority = f.integer("fifo_priority", 80, 0, 99);
    c->realtime.mlockall = f.boolean("mlockall", true);
    c->realtime.cpu_dma_latency = f.boolean("cpu_dma_latency", false);
    f.checkUnknown();
  } else {
    top.raw("realtime");
  }
  if (top.has("faults")) {
    detail::YamlFields f = top.mapping("faults");
    c->sensor_silent_periods = f.integer("sensor_silent_periods", 3, 1, 1000);
    f.checkUnknown();
  } else {
    top.raw("faults");
  }
}

}  // namespace

std::string bundledDataFile(const std::string& name) {
  if (const char* env = std::getenv("PIVOTPLAN_DATA_DIR")) {
    const std::string p = std::string(env) + "/" + name;
    if (isFile(p)) return p;
  }
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const std::string lib = dirName(dirName(exe)) + "/lib";
    if (DIR* d = ::opendir(lib.c_str())) {
      std::string found;
      while (dirent* e = ::readdir(d)) {
        const std::string py = e->d_name;
        const std::string p = lib + "/" + py + "/site-packages/pivotplan/data/" + name;
        if (found.empty() && py.rfind("python", 0) == 0 && isFile(p)) found = p;
      }
      ::closedir(d);
      if (!found.empty()) return found;
    }
  }
  const std::string src = std::string(PIVOTPLAN_SOURCE_DATA_DIR) + "/" + name;
  return std::string(PIVOTPLAN_SOURCE_DATA_DIR).empty() || !isFile(src) ? "" : src;
}

SlipControllerParams RtConfig::controllerParams() const {
  const bool known = object.mass > 0;
  return pivotplan::controllerParams(controller, known ? &object : nullptr, object.mu);
}

RtConfig loadRtConfig(const std::string& path) {
  RtConfig c;
  c.path = path;
  const Ctx ctx{path, dirName(path)};
  if (!isFile(path)) throw InputError(path + ": file not found");
  detail::YamlFields top(detail::loadYamlFile(path, path), path, "");
  top.version();
  c.rate = positiveNumber(top, "rate", 500.0, 10000);
  parseSensors(top, ctx, &c);
  parseGripper(top, &c);
  parseController(top, ctx, &c);
  parseKnowledgeBase(top, ctx, &c);
  parseObject(top, &c);
  // The controller refuses a step longer than its max_time_step and holds its last force: a
  // period of at most half of it leaves room for a period that comes late.
  const double max_dt = c.controllerParams().max_time_step;
  if (1.0 / c.rate > 0.5 * max_dt)
    top.fail("rate", "must be at least " + std::to_string(2.0 / max_dt) +
                         " Hz: the controller refuses time steps above max_time_step = " +
                         std::to_string(max_dt) + " s, and the period must be at most half of " +
                         "it; got " + std::to_string(c.rate) + " Hz");
  parseLog(top, ctx, &c);
  parseRest(top, ctx, &c);
  top.checkUnknown();
  for (RtSensorConfig& s : c.sensors)
    if (s.frozen_limit == 0) s.frozen_limit = c.sensor_silent_periods + 1;
  try {
    SlipController check(c.controllerParams());
  } catch (const InputError& e) {
    top.fail("controller", e.what());
  }
  if (!c.controllerParams().forceInRange(c.controller.grasp_force))
    top.fail("controller", "controller.grasp_force must be in [min_force, max_force], got " +
                               std::to_string(c.controller.grasp_force));
  return c;
}

}  // namespace pivotplan
