// pivotplan-rt's configuration: a table of bad configs, each refused with an error naming the
// file and the field; relative paths resolved against the config's directory; the controller
// section and the knowledge base mapped to SlipControllerParams as the Python loader does
// (the formula written out here; tests/test_rt.py compares with Python itself).
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "pivotplan/app/device_spec.hpp"
#include "pivotplan/app/rt_config.hpp"
#include "pivotplan/common/error.hpp"
#include "rt_fixture.hpp"

namespace pivotplan {
namespace {

class RtConfigFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/pprt_cfg_XXXXXX";
    dir = ::mkdtemp(tmpl);
    const std::string cal = test::fitLinearCalibrationText(TactilePadParams{});
    write("cal0.txt", cal);
    write("cal1.txt", cal);
  }
  void TearDown() override {
    const std::string cmd = "rm -rf '" + dir + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  static std::string base() {
    return "version: 1\n"
           "rate: 500.0\n"
           "sensors:\n"
           "  - {device: \"serial:///dev/null?baud=1000000\", mode: raw, calibration: cal0.txt}\n"
           "  - {device: \"serial:///dev/zero\", mode: framed, calibration: cal1.txt}\n"
           "gripper: {device: \"tcp://127.0.0.1:1000\", deadline_ms: 20}\n"
           "object: E\n"
           "socket: rt.sock\n"
           "log: {path: rt.log, format: csv}\n"
           "realtime: {fifo_priority: 80, mlockall: true, cpu_dma_latency: false}\n"
           "faults: {sensor_silent_periods: 3}\n";
  }
  // base() with `from` replaced by `to` (from must occur).
  static std::string edit(const std::string& from, const std::string& to) {
    std::string s = base();
    const std::size_t p = s.find(from);
    if (p == std::string::npos) ADD_FAILURE() << "not in the base config: " << from;
    return p == std::string::npos ? s : s.replace(p, from.size(), to);
  }
  std::string error(const std::string& text) {
    const std::string p = write("rt.yaml", text);
    try {
      loadRtConfig(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  std::string dir;
};

TEST_F(RtConfigFiles, TheBaseConfigLoadsWithPathsRelativeToIt) {
  const RtConfig c = loadRtConfig(write("rt.yaml", base()));
  EXPECT_EQ(c.rate, 500.0);
  EXPECT_EQ(c.sensors[0].calibration, dir + "/cal0.txt");
  EXPECT_EQ(c.sensors[1].mode, TactileMode::Framed);
  EXPECT_EQ(c.sensors[1].device.baud, 1000000);
  EXPECT_EQ(c.sensors[0].frozen_limit, 4);  // sensor_silent_periods + 1
  EXPECT_TRUE(c.calibrations[0].loaded());
  EXPECT_EQ(c.gripper.device.port, 1000);
  EXPECT_EQ(c.socket, dir + "/rt.sock");
  EXPECT_EQ(c.log.path, dir + "/rt.log");
  EXPECT_EQ(c.log.format, LogFormat::Csv);
  EXPECT_EQ(c.object.name, "E");
}

TEST_F(RtConfigFiles, EachBadFieldIsNamed) {
  const std::string cfg = dir + "/rt.yaml: ";
  struct Case {
    std::string text, want;
  };
  const std::string inline_ctrl =
      "controller:\n  pads: [{delta: 0.005, gamma: 0.28, k: 4}, {delta: 0.005, gamma: 0.28, k: 4}]"
      "\n  controller: {safety_gain: 0.5, pivot_gain: 1.0, min_force: 1.0, max_force: 80.0, "
      "grasp_force: 10.0, ramp_rate: 20.0, contact_force: 0.3, kp: 5.0, ki: 50.0, leak_time: 1.0,"
      " dynamic_max: 20.0, omega_deadband: 0.02}\n";
  const std::vector<Case> cases = {
      {edit("cal1.txt", "cal9.txt"), "sensors[1].calibration: file not found: cal9.txt"},
      {base() + "foo: 1\n", "foo: unknown field (allowed: "},
      {base() + "rate: 400\n", "rate: duplicate key"},
      {edit("mode: raw, ", "mode: raw, baud: 9600, "), "sensors[0].baud: unknown field"},
      {edit("  - {device: \"serial:///dev/zero\", mode: framed, calibration: cal1.txt}\n", ""),
       "sensors: expected a list of exactly two sensors (finger 0, finger 1), got a list of 1"},
      {edit("serial:///dev/null?baud=1000000", "tcp://127.0.0.1:5"),
       "sensors[0].device: the tactile sensor is a serial device"},
      {edit("serial:///dev/null?baud=1000000", "serial://dev"),
       "sensors[0].device: device spec 'serial://dev': expected an absolute device path"},
      {edit("serial:///dev/null?baud=1000000", "serial:///dev/null?speed=3"),
       "sensors[0].device: device spec 'serial:///dev/null?speed=3': unknown option 'speed'"},
      {edit("mode: raw", "mode: fast"), "sensors[0].mode: 'fast' is not one of raw, framed"},
      {edit("rate: 500.0", "rate: \"500\""), "rate: expected a finite number, got '500'"},
      {edit("rate: 500.0", "rate: .inf"), "rate: expected a finite number, got '.inf'"},
      {edit("rate: 500.0", "rate: -5"), "rate: must be in (0, 10000]"},
      // The controller's max_time_step (20 ms) refuses steps of a 40 Hz loop.
      {edit("rate: 500.0", "rate: 40"), "rate: must be at least 100.000000 Hz"},
      {edit("mode: raw, ", "mode: raw, reply_timeout_ms: 0.0004, "),
       "sensors[0].reply_timeout_ms: must be in [0.001, 1000] (1 us .. 1 s), got 0.000400"},
      {edit("deadline_ms: 20", "deadline_ms: 20, reply_timeout_ms: 0"),
       "gripper.reply_timeout_ms: must be in [0.001, 1000]"},
      {edit("serial:///dev/zero", "serial:///dev/null"),
       "sensors[1].device: the same device as sensors[0] (/dev/null)"},
      {edit("tcp://127.0.0.1:1000", "serial:///dev/zero"),
       "gripper.device: the same device as sensors[1] (/dev/zero)"},
      {edit("serial:///dev/null?baud=1000000", "serial:///dev/null?baud=1000001"),
       "sensors[0].device: baud 1000001 is not a rate the serial driver sets"},
      {edit("tcp://127.0.0.1:1000", "can://can0?id=0x1FFFFFFF"),
       "gripper.device: CAN id must be below 0x1FFFFFFF"},
      {edit("tcp://127.0.0.1:1000", "tcp://127.0.0.1:1000?timeout_ms=5"),
       "gripper.device: device spec 'tcp://127.0.0.1:1000?timeout_ms=5': unknown option "
       "'timeout_ms' (allowed: none)"},
      {edit("deadline_ms: 20", "deadline_ms: 0"), "gripper.deadline_ms: must be in (0, 10000]"},
      {edit("gripper: {device: \"tcp://127.0.0.1:1000\", deadline_ms: 20}\n", ""),
       "gripper: missing"},
      {edit("tcp://127.0.0.1:1000", "tcp://127.0.0.1"),
       "gripper.device: device spec 'tcp://127.0.0.1': missing port"},
      {edit("object: E", "object: Z"), "object: unknown object 'Z'"},
      {edit("object: E", "object: {mu: -1}"), "object.mu: must be in (0, 100]"},
      {edit("object: E", "object: {name: E, colour: red}"), "object.colour: unknown field"},
      {edit("fifo_priority: 80", "fifo_priority: 120"),
       "realtime.fifo_priority: expected an integer in 0..99, got 120"},
      {edit("mlockall: true", "mlockall: maybe"),
       "realtime.mlockall: expected true or false, got 'maybe'"},
      {edit("sensor_silent_periods: 3", "sensor_silent_periods: 0"),
       "faults.sensor_silent_periods: expected an integer in 1..1000"},
      {edit("format: csv", "format: json"), "log.format: 'json' is not one of binary, csv"},
      {edit("path: rt.log", "path: nodir/rt.log"), "log.path: directory not found: "},
      {edit("socket: rt.sock", "socket: nodir/rt.sock"), "socket: directory not found: "},
      {base() + "controller: missing.yaml\n", "controller: file not found: missing.yaml"},
      {base() + inline_ctrl,
       "controller: SlipControllerParams.safety_gain: must be in [1, 10], got 0.5"},
      {base() + "controller: {controller: {}}\n", "controller.pads: missing"},
      {edit("version: 1", "version: 2"), "version: version '2' is not supported"},
      {base() + "object: [\n", "not valid YAML at line"},
  };
  for (const Case& c : cases) {
    const std::string e = error(c.text);
    EXPECT_EQ(e.rfind(cfg, 0), 0u) << "the message starts with the file: " << e;
    EXPECT_NE(e.find(cfg + c.want), std::string::npos) << "want: " << c.want << "\ngot:  " << e;
  }
}

TEST_F(RtConfigFiles, FilesItNamesAreCheckedToo) {
  write("cal0.txt", "pivotplan-tactile-calibration 1\nmodel cubic\n");
  EXPECT_NE(error(base()).find("rt.yaml: sensors[0].calibration: cal0.txt:2: "), std::string::npos)
      << error(base());
  write("cal0.txt", test::fitLinearCalibrationText(TactilePadParams{}));
  write("g.yaml",
        "pads: [{delta: 0.005, gamma: 0.28, k: 4}, {delta: 0.005, gamma: 0.28, k: 4}]\n"
        "controller: {foo: 1}\n");
  EXPECT_NE(error(base() + "controller: g.yaml\n")
                .find("rt.yaml: controller: g.yaml: "
                      "controller.safety_gain: missing"),
            std::string::npos)
      << error(base() + "controller: g.yaml\n");
  write("kb.yaml",
        "objects:\n  X: {shape: {type: box, size: [0.1, 0.1, 0.1]}, mass: 1,"
        " cog: [0, 0, 0], mu: 0}\n");
  EXPECT_NE(error(edit("object: E", "object: X") + "knowledge_base: kb.yaml\n")
                .find("rt.yaml: knowledge_base: kb.yaml: objects.X.mu: must be > 0"),
            std::string::npos);
  write("kb.yaml",
        "objects:\n  X: {shape: {type: box, size: [0.1, 0.1, 0.1]}, mass: 1,"
        " cog: [0, 0, 0], mu: 0.5, inertia: -0.001}\n");
  EXPECT_NE(error(edit("object: E", "object: X") + "knowledge_base: kb.yaml\n")
                .find("rt.yaml: knowledge_base: kb.yaml: objects.X.inertia: must be >= 0"),
            std::string::npos);
  // ObjectModel's ranges, as the Python knowledge base applies them (mass 1e308 kg, a shape
  // centre 1e154 m away), placed in the file.
  for (const auto& [entry, needle] :
       {std::pair<std::string, std::string>{"mass: 1e308, cog: [0, 0, 0], mu: 0.5",
                                            "objects.X.mass: must be in [0.0001, 1000] kg"},
        {"mass: 1, cog: [0, 0, 0], shape_center: [0, 0, 1e154], mu: 0.5",
         "objects.X.shape_center: components must be within +-1000 m"},
        {"mass: 1, cog: [0, 0, 0], mu: 11", "objects.X.mu: must be in (0, 10]"}}) {
    write("kb.yaml", "objects:\n  X: {shape: {type: box, size: [0.1, 0.1, 0.1]}, " + entry + "}\n");
    const std::string e = error(edit("object: E", "object: X") + "knowledge_base: kb.yaml\n");
    EXPECT_NE(e.find("rt.yaml: knowledge_base: kb.yaml: " + needle), std::string::npos) << e;
  }
  write("bin.yaml", std::string("rate: 5\n\xff\xfe", 10));
  try {
    loadRtConfig(dir + "/bin.yaml");
    ADD_FAILURE() << "accepted a binary file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bin.yaml: not a text file (byte 8 is not UTF-8)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RtConfigFiles, ControllerParamsFollowThePythonMappingForAKnowledgeBaseObject) {
  // Object E of the bundled knowledge base: box 0.06 x 0.09 x 0.17 m, 0.51 kg, CoG (0, 0,
  // 0.06) m, mu 0.5; the bundled gripper.yaml's pads and gains.
  const RtConfig c = loadRtConfig(write("rt.yaml", base()));
  const SlipControllerParams p = c.controllerParams();
  EXPECT_EQ(p.mu, 0.5);
  EXPECT_EQ(p.pads[0].delta, 0.005);
  EXPECT_EQ(p.pads[1].delta, 0.0048);
  EXPECT_EQ(p.pads[1].gamma, 0.27);
  EXPECT_EQ(p.safety_gain, 1.1);
  EXPECT_EQ(p.max_force, 80.0);
  EXPECT_EQ(p.combine, FingerCombination::Sum);
  EXPECT_EQ(c.controller.grasp_force, 10.0);
  EXPECT_DOUBLE_EQ(p.observer.cog[0], 0.0);
  EXPECT_DOUBLE_EQ(p.observer.cog[1], 0.06);
  const double inertia = 0.51 * (0.09 * 0.09 + 0.17 * 0.17) / 12.0 + 0.51 * 0.06 * 0.06;
  EXPECT_DOUBLE_EQ(p.observer.inertia, inertia);
  EXPECT_DOUBLE_EQ(c.object.width, 0.06);
  // A name with another mu, and a mu alone (observer defaults, no width: no grasp motion).
  const RtConfig m =
      loadRtConfig(write("rt.yaml", edit("object: E", "object: {name: A, mu: 0.3}")));
  EXPECT_EQ(m.controllerParams().mu, 0.3);
  EXPECT_DOUBLE_EQ(m.object.width, 0.066);  // cylinder: 2 r
  const RtConfig u = loadRtConfig(write("rt.yaml", edit("object: E", "object: {mu: 0.7}")));
  EXPECT_EQ(u.controllerParams().mu, 0.7);
  EXPECT_EQ(u.controllerParams().observer.inertia, SlipObserverParams{}.inertia);
  EXPECT_EQ(u.object.width, 0.0);
}

TEST(DeviceSpec, ParsesTheThreeSchemesAndNamesWhatIsWrong) {
  DeviceSpec s = parseDeviceSpec("serial:///dev/ttyUSB0?baud=115200");
  EXPECT_EQ(s.scheme, DeviceScheme::Serial);
  EXPECT_EQ(s.target, "/dev/ttyUSB0");
  EXPECT_EQ(s.baud, 115200);
  EXPECT_TRUE(s.baud_given);
  s = parseDeviceSpec("tcp://192.168.1.20:1000");
  EXPECT_EQ(s.target, "192.168.1.20");
  EXPECT_EQ(s.port, 1000);
  s = parseDeviceSpec("can://can0?id=0x100");
  EXPECT_EQ(s.target, "can0");
  EXPECT_EQ(s.can_id, 0x100u);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"ttyUSB0", "expected serial://DEVICE?baud=N"},
      {"usb://x", "unknown scheme 'usb'"},
      {"serial:///dev/x?baud=0", "baud must be > 0"},
      {"serial:///dev/x?baud=9600&baud=9600", "option 'baud' given twice"},
      {"tcp://:1000", "missing host"},
      {"tcp://host:99999", "port is not a number in 0-65535"},
      {"can://can0", "missing id"},
      {"can://can0?id=0x40000000", "id is outside 0-0x1FFFFFFF"},
  };
  for (const auto& [spec, want] : bad) {
    try {
      parseDeviceSpec(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("device spec '" + spec + "': " + want, 0), 0u)
          << e.what();
    }
  }
}

TEST(KnowledgeBaseFile, TheBundledObjectsLoad) {
  const KnowledgeBase kb = KnowledgeBase::load(bundledDataFile("objects.yaml"), "objects.yaml");
  EXPECT_EQ(kb.names(), "A, B, C, D, E");
  const ObjectModel* b = kb.find("B");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->mu, 0.9);  // the paper's value
  EXPECT_EQ(b->shape.type, Shape::Type::Box);
  // B (objects.yaml): a 0.06 x 0.06 x 0.16 m box centred 0.055 m along z_O, no inertia given:
  // the uniform solid's about the CoG, m (0.06^2 + 0.16^2) / 12.
  EXPECT_EQ(b->extent(), Eigen::Vector3d(0.06, 0.06, 0.16));
  EXPECT_EQ(b->X_OS.translation(), Eigen::Vector3d(0.0, 0.0, 0.055));
  EXPECT_EQ(b->width, 0.06);  // the default: the size across the pads
  EXPECT_DOUBLE_EQ(b->inertiaCog(), 0.52 * (0.06 * 0.06 + 0.16 * 0.16) / 12.0);
  EXPECT_FALSE(b->description.empty());
  EXPECT_EQ(kb.find("Q"), nullptr);
}

}  // namespace
}  // namespace pivotplan
