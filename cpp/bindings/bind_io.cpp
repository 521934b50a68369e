// Bindings of the io area: statuses, transports, the tactile sensor and the gripper protocols.
#include <cstring>
#include <memory>

#include "bindings.hpp"
#include "pivotplan/io/can_framing.hpp"
#include "pivotplan/io/gripper_client.hpp"
#include "pivotplan/io/io_status.hpp"
#include "pivotplan/io/tactile_device.hpp"
#include "pivotplan/sim/emulated_tactile_sensor.hpp"
#include "pivotplan/io/wsg_command.hpp"
#include "pivotplan/io/wsg_decoder.hpp"
#include "pivotplan/io/wsg_frame.hpp"
#include "pivotplan/sim/gripper_emulator.hpp"

namespace py = pybind11;

namespace pivotplan::bindings {

namespace {

// --- tactile sensor (protocol, processing, calibration) ------------------------------------
void bind_tactile_values(py::module_& m) {
  py::enum_<TactileMode>(m, "TactileMode", "Wire protocol of a tactile sensor.")
      .value("Raw", TactileMode::Raw)
      .value("Framed", TactileMode::Framed);
  py::enum_<TactileState>(m, "TactileState", "What a tactile reading holds.")
      .value("Biasing", TactileState::Biasing)
      .value("Valid", TactileState::Valid)
      .value("Spike", TactileState::Spike);
  py::enum_<TactileFault>(m, "TactileFault", "A fault the sensor emulator injects.")
      .value("None_", TactileFault::None)
      .value("Garbage", TactileFault::Garbage)
      .value("Truncate", TactileFault::Truncate)
      .value("Corrupt", TactileFault::Corrupt)
      .value("Silence", TactileFault::Silence)
      .value("Freeze", TactileFault::Freeze)
      .value("Close", TactileFault::Close);
  py::enum_<CalibrationKind>(m, "CalibrationKind", "Model of a tactile calibration.")
      .value("Linear", CalibrationKind::Linear)
      .value("Quadratic", CalibrationKind::Quadratic)
      .value("Mlp", CalibrationKind::Mlp);
  py::class_<TactileReading>(m, "TactileReading", "One reading of a tactile sensor.")
      .def(py::init<>(), "An empty reading.")
      .def_readonly("state", &TactileReading::state, "Biasing, Valid or Spike.")
      .def_readonly("wrench_S", &TactileReading::wrench_S, "Wrench in the sensor frame [N, N m].")
      .def_readonly("wrench_T", &TactileReading::wrench_T, "Wrench in the grasp frame T [N, N m].")
      .def_property_readonly(
          "volts",
          [](const TactileReading& r) {
            return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.volts, tactile::kTaxels));
          },
          "Bias-removed taxel voltages, grid order [V].")
      .def_readonly("seq", &TactileReading::seq, "Sequence number of the sample.");
  py::class_<TactileParserStats>(m, "TactileParserStats", "What the tactile parser dropped.")
      .def_readonly("samples", &TactileParserStats::samples, "Samples decoded.")
      .def_readonly("garbage_bytes", &TactileParserStats::garbage_bytes, "Bytes dropped.")
      .def_readonly("bad_replies", &TactileParserStats::bad_replies, "Raw replies abandoned.")
      .def_readonly("bad_crc", &TactileParserStats::bad_crc, "Frames with a wrong CRC.")
      .def_readonly("truncated", &TactileParserStats::truncated, "Incomplete at the deadline.")
      .def_readonly("silent", &TactileParserStats::silent, "Requests with no answer.")
      .def_readonly("lost_frames", &TactileParserStats::lost_frames, "Sequence gaps (framed).")
      .def_readonly("repeated", &TactileParserStats::repeated, "Repeated sequence numbers.");
  py::class_<TactileSensorConfig>(m, "TactileSensorConfig", "Configuration of the tactile driver.")
      .def(py::init<>(), "Defaults: raw protocol, finger 0, 2 ms deadline, 0.05 V spikes.")
      .def_readwrite("mode", &TactileSensorConfig::mode, "Wire protocol.")
      .def_readwrite("finger", &TactileSensorConfig::finger, "0 or 1.")
      .def_readwrite("grasp_width", &TactileSensorConfig::grasp_width, "Pad distance [m].")
      .def_readwrite("reply_timeout_us", &TactileSensorConfig::reply_timeout_us, "[us].")
      .def_readwrite("spike_threshold", &TactileSensorConfig::spike_threshold, "[V].")
      .def_readwrite("spike_max_rejects", &TactileSensorConfig::spike_max_rejects, "Samples.")
      .def_readwrite("bias_samples", &TactileSensorConfig::bias_samples, "Samples averaged.")
      .def_readwrite("bias_skip", &TactileSensorConfig::bias_skip, "Samples skipped first.")
      .def_readwrite("frozen_limit", &TactileSensorConfig::frozen_limit,
                     "Identical raw samples in a row that mean a frozen sensor (0: off).");
}

void bind_tactile(py::module_& m) {
  bind_tactile_values(m);
  py::class_<TactileCalibration>(m, "TactileCalibration",
                                 "Tactile calibration: 25 bias-removed volts -> 6-axis wrench.")
      .def_static("from_file", &TactileCalibration::fromFile, py::arg("path"),
                  "Load a calibration file; ValueError naming the line of a bad record.")
      .def_static("from_text", &TactileCalibration::fromText, py::arg("text"),
                  py::arg("where") = "text", "Parse calibration text; ValueError naming the line.")
      .def_property_readonly("kind", &TactileCalibration::kind, "Linear, Quadratic or Mlp.")
      .def("evaluate_rows", &TactileCalibration::evaluateRows, py::arg("volts"),
           "volts (n, 25) [V] -> wrenches (n, 6) [N, N m]; NaN rows where not finite.");
  py::class_<TactilePadParams>(m, "TactilePadParams", "The emulated pad's physics.")
      .def(py::init<>(), "Defaults (see tactile_pad_model.hpp).")
      .def_readwrite("pad", &TactilePadParams::pad, "Contact radius and pressure shape.")
      .def_readwrite("pitch", &TactilePadParams::pitch, "Taxel spacing [m].")
      .def_readwrite("layer", &TactilePadParams::layer, "Elastic layer thickness [m].")
      .def_readwrite("noise", &TactilePadParams::noise, "Voltage noise std [V].")
      .def_readwrite("seed", &TactilePadParams::seed, "Noise seed.");
  py::class_<TactilePadModel>(m, "TactilePadModel", "Pressure-distribution model of a soft pad.")
      .def(py::init<const TactilePadParams&>(), py::arg("params"),
           "Build (ValueError on bad params).")
      .def("sample_rows", &TactilePadModel::sampleRows, py::arg("wrenches_S"),
           py::arg("noisy") = true,
           "Wrenches (n, 6) in the sensor frame -> (n, 25) quantised voltages, grid order [V].");
  py::class_<TactileDevice>(m, "TactileDevice", "A tactile sensor on a serial line.")
      .def(py::init<const std::string&, int, const TactileCalibration&,
                    const TactileSensorConfig&>(),
           py::arg("device"), py::arg("baud"), py::arg("calibration"), py::arg("config"),
           "Open the device (ValueError naming it if it cannot be opened).")
      .def(
          "read",
          [](TactileDevice& d) {
            TactileReading r;
            IoStatus st;
            {
              py::gil_scoped_release release;
              st = d.read(&r);
            }
            return py::make_tuple(st, r);
          },
          "One exchange: (IoStatus, TactileReading).")
      .def_property_readonly(
          "parser_stats", [](TactileDevice& d) { return d.sensor().parser().stats(); },
          "The parser's counters.")
      .def_property_readonly(
          "biased", [](TactileDevice& d) { return d.sensor().biased(); },
          "True once the bias is taken.")
      .def(
          "rebias", [](TactileDevice& d) { d.sensor().rebias(); }, "Take the bias again.")
      .def("close", &TactileDevice::close, "Close the line.");
  py::class_<EmulatedTactileSensor>(m, "EmulatedTactileSensor",
                                    "An emulated tactile sensor on its own pseudo-terminal.")
      .def(py::init<int, const TactilePadParams&, TactileMode>(), py::arg("finger"), py::arg("pad"),
           py::arg("mode"), "Create the pty and start serving.")
      .def_property_readonly("path", &EmulatedTactileSensor::path, "Terminal path to open.")
      .def(
          "set_wrench",
          [](EmulatedTactileSensor& e, const Eigen::Matrix<double, 6, 1>& w) { e.setWrench(w); },
          py::arg("w_T"), "The finger's contact wrench now, in T [N, N m].")
      .def("inject_fault", &EmulatedTactileSensor::injectFault, py::arg("fault"),
           py::arg("replies") = 1, "The next replies get this fault.")
      .def_property_readonly("requests", &EmulatedTactileSensor::requests, "Requests served.")
      .def("stop", &EmulatedTactileSensor::stop, py::call_guard<py::gil_scoped_release>(),
           "Stop serving.");
}

// --- gripper (WSG protocol, transports) ---------------------------------------------------
py::bytes toBytes(const std::uint8_t* p, std::size_t n) {
  return py::bytes(reinterpret_cast<const char*>(p), n);
}
std::string fromBytes(const py::bytes& b) { return std::string(b); }

void bind_wsg_enums(py::module_& m) {
  py::enum_<WsgCommand>(m, "WsgCommand", "WSG command ids (0xB0/0xB1: our streaming extension).")
      .value("Loop", WsgCommand::Loop)
      .value("Disconnect", WsgCommand::Disconnect)
      .value("Homing", WsgCommand::Homing)
      .value("Move", WsgCommand::Move)
      .value("Stop", WsgCommand::Stop)
      .value("FastStop", WsgCommand::FastStop)
      .value("AckFault", WsgCommand::AckFault)
      .value("Grasp", WsgCommand::Grasp)
      .value("Release", WsgCommand::Release)
      .value("SetForceLimit", WsgCommand::SetForceLimit)
      .value("GetForceLimit", WsgCommand::GetForceLimit)
      .value("GetGraspState", WsgCommand::GetGraspState)
      .value("GetWidth", WsgCommand::GetWidth)
      .value("GetSpeed", WsgCommand::GetSpeed)
      .value("GetForce", WsgCommand::GetForce)
      .value("StreamForce", WsgCommand::StreamForce)
      .value("StreamSpeed", WsgCommand::StreamSpeed);
  py::enum_<WsgStatus>(m, "WsgStatus", "WSG reply status codes (0 = success).")
      .value("Success", WsgStatus::Success)
      .value("NotAvailable", WsgStatus::NotAvailable)
      .value("NoSensor", WsgStatus::NoSensor)
      .value("NotInitialized", WsgStatus::NotInitialized)
      .value("AlreadyRunning", WsgStatus::AlreadyRunning)
      .value("FeatureNotSupported", WsgStatus::FeatureNotSupported)
      .value("InconsistentData", WsgStatus::InconsistentData)
      .value("Timeout", WsgStatus::Timeout)
      .value("ReadError", WsgStatus::ReadError)
      .value("WriteError", WsgStatus::WriteError)
      .value("InsufficientResources", WsgStatus::InsufficientResources)
      .value("ChecksumError", WsgStatus::ChecksumError)
      .value("NoParamExpected", WsgStatus::NoParamExpected)
      .value("NotEnoughParams", WsgStatus::NotEnoughParams)
      .value("CmdUnknown", WsgStatus::CmdUnknown)
      .value("CmdFormatError", WsgStatus::CmdFormatError)
      .value("AccessDenied", WsgStatus::AccessDenied)
      .value("AlreadyOpen", WsgStatus::AlreadyOpen)
      .value("CmdFailed", WsgStatus::CmdFailed)
      .value("CmdAborted", WsgStatus::CmdAborted)
      .value("InvalidHandle", WsgStatus::InvalidHandle)
      .value("NotFound", WsgStatus::NotFound)
      .value("NotOpen", WsgStatus::NotOpen)
      .value("IoError", WsgStatus::IoError)
      .value("InvalidParameter", WsgStatus::InvalidParameter)
      .value("IndexOutOfBounds", WsgStatus::IndexOutOfBounds)
      .value("CmdPending", WsgStatus::CmdPending)
      .value("Overrun", WsgStatus::Overrun)
      .value("RangeError", WsgStatus::RangeError)
      .value("AxisBlocked", WsgStatus::AxisBlocked)
      .value("FileExists", WsgStatus::FileExists);
  py::enum_<WsgGraspState>(m, "WsgGraspState", "WSG grasp states.")
      .value("Idle", WsgGraspState::Idle)
      .value("Grasping", WsgGraspState::Grasping)
      .value("NoPartFound", WsgGraspState::NoPartFound)
      .value("PartLost", WsgGraspState::PartLost)
      .value("Holding", WsgGraspState::Holding)
      .value("Releasing", WsgGraspState::Releasing)
      .value("Positioning", WsgGraspState::Positioning)
      .value("Error", WsgGraspState::Error);
  py::enum_<GripperTransport>(m, "GripperTransport", "The transport of a GripperClient.")
      .value("None_", GripperTransport::None)
      .value("Tcp", GripperTransport::Tcp)
      .value("Serial", GripperTransport::Serial)
      .value("Can", GripperTransport::Can)
      .value("External", GripperTransport::External);
}

void bind_wsg_codec(py::module_& m) {
  m.def(
      "wsg_crc",
      [](const py::bytes& data) {
        const std::string d = fromBytes(data);
        return wsgCrc(reinterpret_cast<const std::uint8_t*>(d.data()), d.size());
      },
      py::arg("data"), "CRC16 of the WSG frame (table 0x1021, reflected update, init 0xFFFF).");
  m.def(
      "encode_wsg_frame",
      [](int id, const py::bytes& payload) {
        const std::string p = fromBytes(payload);
        if (id < 0 || id > 255)
          throw InputError("encode_wsg_frame: id " + std::to_string(id) + " is not a byte");
        std::string out(p.size() + kWsgOverhead, '\0');
        std::size_t n = 0;
        const IoStatus s = encodeWsgFrame(
            static_cast<std::uint8_t>(id), reinterpret_cast<const std::uint8_t*>(p.data()),
            p.size(), reinterpret_cast<std::uint8_t*>(out.data()), out.size(), &n);
        if (s != IoStatus::Ok)
          throw InputError("encode_wsg_frame: payload of " + std::to_string(p.size()) +
                           " bytes (at most 65535)");
        return py::bytes(out);
      },
      py::arg("id"), py::arg("payload"), "One WSG frame: preamble, id, length, payload, CRC.");
  py::class_<WsgDecoderStats>(m, "WsgDecoderStats", "Counters of a WsgDecoder.")
      .def_readonly("frames", &WsgDecoderStats::frames, "frames accepted")
      .def_readonly("bad_crc", &WsgDecoderStats::bad_crc, "candidates rejected by the CRC")
      .def_readonly("too_long", &WsgDecoderStats::too_long, "length fields above max_payload")
      .def_readonly("dropped_bytes", &WsgDecoderStats::dropped_bytes, "bytes discarded");
  py::class_<WsgDecoder>(m, "WsgDecoder", "Streaming WSG frame decoder (resynchronising).")
      .def(py::init<std::size_t>(), py::arg("max_payload") = 64, "max_payload [bytes]")
      .def(
          "feed",
          [](WsgDecoder& d, const py::bytes& data) {
            const std::string b = fromBytes(data);
            py::list out;
            std::size_t pos = 0;
            for (;;) {
              std::size_t used = 0;
              WsgFrame f;
              const IoStatus s = d.feed(reinterpret_cast<const std::uint8_t*>(b.data()) + pos,
                                        b.size() - pos, &used, &f);
              pos += used;
              if (s == IoStatus::Ok)
                out.append(py::make_tuple(f.id, toBytes(f.payload, f.size)));
              else if (s == IoStatus::Timeout)
                break;
            }
            return out;
          },
          py::arg("data"), "Feed bytes; returns the completed frames as (id, payload) tuples.")
      .def_property_readonly("stats", &WsgDecoder::stats, "WsgDecoderStats")
      .def("reset", &WsgDecoder::reset, "Forget a partial frame.");
}

void bind_can_framing(py::module_& m) {
  m.def(
      "can_fragment",
      [](std::uint32_t id, const py::bytes& data) {
        const std::string b = fromBytes(data);
        CanFragmenter f(id);
        f.begin(reinterpret_cast<const std::uint8_t*>(b.data()), b.size());
        CanFrame fr;
        py::list out;
        while (f.next(&fr))
          out.append(py::make_tuple(fr.id, fr.extended, toBytes(fr.data, fr.dlc)));
        return out;
      },
      py::arg("id"), py::arg("data"),
      "Split a message into CAN frames on `id`: a list of (id, extended, data <= 8 bytes).");
  py::class_<CanReassemblyStats>(m, "CanReassemblyStats", "Counters of a CanReassembler.")
      .def_readonly("frames", &CanReassemblyStats::frames, "frames taken")
      .def_readonly("foreign_frames", &CanReassemblyStats::foreign_frames, "other identifiers")
      .def_readonly("bad_frames", &CanReassemblyStats::bad_frames, "dlc > 8")
      .def_readonly("overflow_bytes", &CanReassemblyStats::overflow_bytes, "lost (queue full)");
  py::class_<CanReassembler>(m, "CanReassembler",
                             "Collects the data bytes of CAN frames on one id.")
      .def(py::init<std::uint32_t, std::size_t>(), py::arg("id"), py::arg("capacity") = 1024,
           "id: identifier taken; capacity [bytes]")
      .def(
          "push",
          [](CanReassembler& r, std::uint32_t id, const py::bytes& data, bool extended) {
            const std::string b = fromBytes(data);
            CanFrame f;
            f.id = id;
            f.extended = extended;
            f.dlc = static_cast<std::uint8_t>(std::min<std::size_t>(b.size(), 9));
            std::memcpy(f.data, b.data(), std::min<std::size_t>(b.size(), 8));
            r.push(f);
          },
          py::arg("id"), py::arg("data"), py::arg("extended") = false,
          "Take one frame (more than 8 data bytes: counted as bad).")
      .def(
          "read",
          [](CanReassembler& r) {
            std::string out(r.available(), '\0');
            r.read(reinterpret_cast<std::uint8_t*>(out.data()), out.size());
            return py::bytes(out);
          },
          "All buffered bytes.")
      .def_property_readonly("stats", &CanReassembler::stats, "CanReassemblyStats");
}

using G = GripperClient;
using E = GripperEmulator;

namespace {

void bindGripperClientStreaming(py::class_<G>& c);

void bindGripperClientTypes(py::module_& m) {
  py::class_<WsgStreamState>(m, "WsgStreamState", "State in a streaming reply.")
      .def(py::init<>())
      .def_readonly("seq", &WsgStreamState::seq, "sequence number echoed")
      .def_readonly("width_mm", &WsgStreamState::width_mm, "opening width [mm]")
      .def_readonly("speed_mm_s", &WsgStreamState::speed_mm_s, "finger speed [mm/s]")
      .def_readonly("force_n", &WsgStreamState::force_n, "grasp force [N]")
      .def_readonly("grasp", &WsgStreamState::grasp, "WsgGraspState");
  py::class_<GripperClientOptions>(m, "GripperClientOptions",
                                   "GripperClient timeouts and backoff [us].")
      .def(py::init<>())
      .def_readwrite("reply_timeout_us", &GripperClientOptions::reply_timeout_us,
                     "streaming reply wait [us]")
      .def_readwrite("command_timeout_us", &GripperClientOptions::command_timeout_us,
                     "other commands [us]")
      .def_readwrite("connect_timeout_us", &GripperClientOptions::connect_timeout_us,
                     "TCP connect [us]")
      .def_readwrite("backoff_initial_us", &GripperClientOptions::backoff_initial_us,
                     "first reconnect wait [us]")
      .def_readwrite("backoff_max_us", &GripperClientOptions::backoff_max_us,
                     "longest reconnect wait [us]")
      .def_readwrite("max_payload", &GripperClientOptions::max_payload,
                     "largest reply payload [bytes]");
  py::class_<GripperClientStats>(m, "GripperClientStats", "Counters of a GripperClient.")
      .def_readonly("commands", &GripperClientStats::commands, "requests sent")
      .def_readonly("timeouts", &GripperClientStats::timeouts, "no final reply in time")
      .def_readonly("id_mismatches", &GripperClientStats::id_mismatches,
                    "replies to another command")
      .def_readonly("stale_replies", &GripperClientStats::stale_replies, "late streaming replies")
      .def_readonly("late_replies", &GripperClientStats::late_replies,
                    "late streaming replies that show a live gripper (newer than the last one)")
      .def_readonly("device_errors", &GripperClientStats::device_errors, "non-zero final status")
      .def_readonly("link_losses", &GripperClientStats::link_losses, "links found closed")
      .def_readonly("reconnects", &GripperClientStats::reconnects, "successful reconnections")
      .def_readonly("connect_failures", &GripperClientStats::connect_failures, "failed attempts");
}

void bindGripperClientClass(py::module_& m) {
  const auto nogil = py::call_guard<py::gil_scoped_release>();
  py::class_<G> c(m, "GripperClient", "Host side of the WSG protocol (TCP, serial, SocketCAN).");
  c.def(py::init<const GripperClientOptions&>(), py::arg("options") = GripperClientOptions{})
      .def("connect_tcp", &G::connectTcp, py::arg("host"), py::arg("port"), nogil,
           "Connect over TCP (WSG port 1000).")
      .def("connect_serial", &G::connectSerial, py::arg("device"), py::arg("baud"), nogil,
           "Open a serial line [bit/s].")
      .def("connect_can", &G::connectCan, py::arg("iface"), py::arg("can_id"), nogil,
           "SocketCAN: requests on can_id, replies on can_id + 1 (Unsupported without CAN).")
      .def(
          "command",
          [](G& c, WsgCommand id, const py::bytes& payload, int timeout_us) {
            const std::string p = fromBytes(payload);
            if (p.size() > WsgRequest::kCapacity)
              throw InputError("command: payload of " + std::to_string(p.size()) +
                               " bytes (at most 16)");
            WsgRequest r = WsgRequest::simple(id);
            std::memcpy(r.payload, p.data(), p.size());
            r.size = p.size();
            WsgReply reply;
            IoStatus s;
            {
              py::gil_scoped_release release;
              s = c.command(r, &reply, timeout_us);
            }
            const bool has = s == IoStatus::Ok || s == IoStatus::DeviceError;
            return py::make_tuple(s, c.lastStatus(),
                                  has ? toBytes(reply.data, reply.size) : py::bytes());
          },
          py::arg("id"), py::arg("payload") = py::bytes(), py::arg("timeout_us") = -1,
          "Send a command; returns (IoStatus, WsgStatus of the last final reply, reply data after "
          "the status).");
  bindGripperClientStreaming(c);
}

void bindGripperClientStreaming(py::class_<G>& c) {
  const auto nogil = py::call_guard<py::gil_scoped_release>();
  c.def(
       "stream_force",
       [](G& c, float force_n) {
         WsgStreamState st;
         IoStatus s;
         {
           py::gil_scoped_release r;
           s = c.streamForce(force_n, &st);
         }
         return py::make_tuple(s, st);
       },
       py::arg("force_n"), "One period of force control [N]: (IoStatus, WsgStreamState).")
      .def(
          "stream_speed",
          [](G& c, float speed_mm_s) {
            WsgStreamState st;
            IoStatus s;
            {
              py::gil_scoped_release r;
              s = c.streamSpeed(speed_mm_s, &st);
            }
            return py::make_tuple(s, st);
          },
          py::arg("speed_mm_s"), "One period of speed control [mm/s]: (IoStatus, WsgStreamState).")
      .def(
          "grasp_state",
          [](G& c) {
            WsgGraspState g = WsgGraspState::Idle;
            IoStatus s;
            {
              py::gil_scoped_release r;
              s = c.graspState(&g);
            }
            return py::make_tuple(s, g);
          },
          "(IoStatus, WsgGraspState).")
      .def(
          "read_value",
          [](G& c, WsgCommand id) {
            float v = 0.0f;
            IoStatus s;
            {
              py::gil_scoped_release r;
              s = c.readValue(id, &v);
            }
            return py::make_tuple(s, v);
          },
          py::arg("id"),
          "GetWidth [mm] / GetSpeed [mm/s] / GetForce [N] / GetForceLimit [N]: (IoStatus, value).")
      .def("acknowledge", &G::acknowledge, nogil, "AckFault: leave the fault state.")
      .def("disconnect", &G::disconnect, nogil, "Announce the disconnect and close.")
      .def("reconnect", &G::reconnect, nogil,
           "Reconnect if the backoff has passed (Timeout if not).")
      .def_property_readonly("connected", &G::connected, "The link is open.")
      .def_property_readonly("faulted", &G::faulted,
                             "The gripper is in its fault state (acknowledge()).")
      .def_property_readonly("last_status", &G::lastStatus, "WsgStatus of the last final reply.")
      .def_property_readonly("last_grasp_state", &G::lastGraspState, "Last WsgGraspState seen.")
      .def_property_readonly("transport", &G::transport, "GripperTransport")
      .def_property_readonly("stats", &G::stats, "GripperClientStats")
      .def_property_readonly(
          "decoder_stats", [](const G& c) { return c.decoder().stats(); }, "WsgDecoderStats")
      .def_property_readonly("last_errno", &G::lastErrno, "errno of the last transport failure.");
}

}  // namespace

void bind_gripper_client(py::module_& m) {
  bindGripperClientTypes(m);
  bindGripperClientClass(m);
}

py::dict plantSampleDict(const GripperPlantSample& s) {
  py::dict d;
  d["t"] = s.t;
  d["theta"] = s.theta;
  d["theta_vertical"] = s.theta_vertical;
  d["omega"] = s.omega;
  d["slip"] = s.slip;
  d["force"] = s.force;
  d["reference"] = s.reference;
  d["holding"] = s.holding;
  return d;
}

py::dict plantTraceDict(const std::vector<GripperPlantSample>& tr) {
  const Eigen::Index n = static_cast<Eigen::Index>(tr.size());
  Eigen::VectorXd t(n), th(n), tv(n), om(n), sl(n), f(n), ref(n);
  Eigen::Matrix<bool, Eigen::Dynamic, 1> held(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const GripperPlantSample& s = tr[static_cast<std::size_t>(i)];
    t[i] = s.t, th[i] = s.theta, tv[i] = s.theta_vertical, om[i] = s.omega;
    sl[i] = s.slip, f[i] = s.force, ref[i] = s.reference, held[i] = s.holding;
  }
  py::dict d;
  d["t"] = t;
  d["theta"] = th;
  d["theta_vertical"] = tv;
  d["omega"] = om;
  d["slip"] = sl;
  d["force"] = f;
  d["reference"] = ref;
  d["holding"] = held;
  return d;
}

namespace {

void bindGripperEmulatorTypes(py::module_& m) {
  py::class_<GripperFaults>(m, "GripperFaults",
                            "Faults the gripper emulator applies to its next reply.")
      .def(py::init<>())
      .def_readwrite("garbage_bytes", &GripperFaults::garbage_bytes,
                     "random bytes before the reply")
      .def_readwrite("truncate", &GripperFaults::truncate, "send half of the reply")
      .def_readwrite("corrupt", &GripperFaults::corrupt, "flip a payload bit")
      .def_readwrite("bad_crc", &GripperFaults::bad_crc, "alter the CRC field")
      .def_readwrite("silent", &GripperFaults::silent, "do not answer")
      .def_readwrite("close_line", &GripperFaults::close_line, "close the connection")
      .def_readwrite("error_status", &GripperFaults::error_status,
                     "answer with this status (0: none)")
      .def_readwrite("part_lost", &GripperFaults::part_lost, "drop the held object")
      .def_readwrite("replay", &GripperFaults::replay,
                     "send the last streaming reply again instead of answering");
  py::class_<GripperEmulatorOptions>(m, "GripperEmulatorOptions", "Gripper emulator options.")
      .def(py::init<>())
      .def_readwrite("lockstep", &GripperEmulatorOptions::lockstep,
                     "one sensor period per streaming request")
      .def_readwrite("force_limit_n", &GripperEmulatorOptions::force_limit_n,
                     "initial force limit [N]")
      .def_readwrite("max_payload", &GripperEmulatorOptions::max_payload,
                     "largest request payload [bytes]");
}

void bindGripperPlant(py::module_& m) {
  // The sim types are bound after this area: the plant takes them as objects and casts them.
  py::class_<GripperPlant>(
      m, "GripperPlant",
      "GraspSim + tool motion stepped at the sensor rate (the emulator's hardware).")
      .def(
          py::init([](const py::object& params, const py::object& object, const py::object& gripper,
                      const py::object& sensor, const py::object& motion) {
            return std::make_unique<GripperPlant>(
                params.cast<GraspSimParams>(), object.cast<ObjectModel>(),
                gripper.cast<GripperModelParams>(), sensor.cast<TactileSensorParams>(),
                motion.is_none() ? ToolMotion::stationary(Eigen::Isometry3d::Identity())
                                 : motion.cast<ToolMotion>());
          }),
          py::arg("params"), py::arg("object"), py::arg("gripper"), py::arg("sensor"),
          py::arg("motion") = py::none(),
          "params: GraspSimParams, object: ObjectModel, gripper: GripperModelParams, sensor: "
          "TactileSensorParams, "
          "motion: ToolMotion played from each grasp (None: the tool held still).")
      .def(
          "finger_wrench",
          [](const GripperPlant& p, int finger) {
            Wrench w = Wrench::Zero();
            if (!p.fingerWrench(finger, &w))
              throw InputError("finger_wrench: finger " + std::to_string(finger) +
                               " (expected 0 or 1)");
            return Eigen::VectorXd(w);
          },
          py::arg("finger"), "Finger wrench in T [N, N m] (6,).")
      .def_property_readonly("holding", &GripperPlant::holding, "An object is held.")
      .def_property_readonly("width", &GripperPlant::width, "Gap between the pads [m].")
      .def_property_readonly("force", &GripperPlant::force, "Grasp force [N].")
      .def_property_readonly("time", &GripperPlant::time,
                             "Time on the motion's clock [s] (restarts at each grasp).")
      .def_property_readonly("period", &GripperPlant::period, "1 / sensor rate [s].")
      .def_property_readonly("lost", &GripperPlant::lost,
                             "A held object fell or was lost since the last grasp.")
      .def_property_readonly("drop_time", &GripperPlant::dropTime,
                             "When it fell, on the motion's clock [s] (-1: it did not).")
      .def("set_grasp_angle", &GripperPlant::setGraspAngle, py::arg("theta"),
           "Object angle relative to the fingers at the next grasp [rad].")
      .def("record", &GripperPlant::record, py::arg("max_samples"),
           "Keep the sample after each step from now on (at most max_samples; 0: stop); each "
           "grasp starts the trace anew.")
      .def(
          "sample", [](const GripperPlant& p) { return plantSampleDict(p.sample()); },
          "The plant now: dict t [s], theta, theta_vertical [rad], omega [rad/s], slip [m], "
          "force [N], reference, holding.")
      .def(
          "trace", [](const GripperPlant& p) { return plantTraceDict(p.trace()); },
          "The recorded samples: dict of arrays t, theta, theta_vertical, omega, slip, force, "
          "reference, holding (as in sample()).");
}

void bindGripperEmulatorClass(py::module_& m) {
  // The plant-driven tactile sensor, bound here: the sensor class is registered by
  // bind_tactile, the plant just above.
  py::reinterpret_borrow<py::class_<EmulatedTactileSensor>>(m.attr("EmulatedTactileSensor"))
      .def(py::init<int, const GripperPlant&, const TactilePadParams&, TactileMode>(),
           py::arg("finger"), py::arg("plant"), py::arg("pad"), py::arg("mode"),
           py::keep_alive<1, 3>(),
           "Create the pty and start serving the finger wrench of `plant` (a GripperPlant) at "
           "each request.")
      .def_property_readonly("reads_plant", &EmulatedTactileSensor::readsPlant,
                             "The wrench comes from a GripperPlant.");
  py::class_<E>(m, "GripperEmulator",
                "WSG gripper emulator (TCP on 127.0.0.1, pty) over a GripperPlant.")
      .def(py::init<GripperPlant&, const GripperEmulatorOptions&>(), py::arg("plant"),
           py::arg("options") = GripperEmulatorOptions{}, py::keep_alive<1, 2>())
      .def(
          "start_tcp",
          [](E& e, int port) {
            int err = 0;
            const int p = e.startTcp(port, &err);
            if (p < 0)
              throw InputError("GripperEmulator.start_tcp: cannot listen on 127.0.0.1:" +
                               std::to_string(port) + " (errno " + std::to_string(err) + ")");
            return p;
          },
          py::arg("port") = 0, "Listen on 127.0.0.1:port (0: free port); returns the port.")
      .def("start_pty", &E::startPty, "Serve a pseudo-terminal; returns its device path.")
      .def("stop", &E::stop, py::call_guard<py::gil_scoped_release>(),
           "Stop serving (an unannounced link faults the gripper).")
      .def("inject", &E::inject, py::arg("faults"), "Faults for the next reply.")
      .def(
          "finger_wrench",
          [](const E& e, int finger) {
            Wrench w = Wrench::Zero();
            if (!e.fingerWrench(finger, &w))
              throw InputError("finger_wrench: finger " + std::to_string(finger) +
                               " (expected 0 or 1)");
            return Eigen::VectorXd(w);
          },
          py::arg("finger"), "Finger wrench in T [N, N m] (6,).")
      .def_property_readonly("running", &E::running, "Serving.")
      .def_property_readonly("faulted", &E::faulted, "In the fault state.")
      .def_property_readonly("grasp_state", &E::graspState, "WsgGraspState")
      .def_property_readonly("force_limit", &E::forceLimit, "Grasp force limit [N].")
      .def_property_readonly("commands_served", &E::commandsServed, "Requests handled.");
}

}  // namespace

void bind_gripper_emulator(py::module_& m) {
  bindGripperEmulatorTypes(m);
  bindGripperPlant(m);
  bindGripperEmulatorClass(m);
}

void bind_gripper(py::module_& m) {
  bind_wsg_enums(m);
  bind_wsg_codec(m);
  bind_can_framing(m);
  bind_gripper_client(m);
  bind_gripper_emulator(m);
}

}  // namespace

void bind_io(py::module_& m) {
  py::enum_<IoStatus>(m, "IoStatus", "Status of a device-layer read, write, parse or open.")
      .value("Ok", IoStatus::Ok)
      .value("Timeout", IoStatus::Timeout)
      .value("Closed", IoStatus::Closed)
      .value("Unsupported", IoStatus::Unsupported)
      .value("OpenFailed", IoStatus::OpenFailed)
      .value("IoError", IoStatus::IoError)
      .value("BadFrame", IoStatus::BadFrame)
      .value("BadCrc", IoStatus::BadCrc)
      .value("TooLong", IoStatus::TooLong)
      .value("Dropped", IoStatus::Dropped)
      .value("DeviceError", IoStatus::DeviceError)
      .value("InvalidArgument", IoStatus::InvalidArgument);
  bind_tactile(m);
  bind_gripper(m);
}

}  // namespace pivotplan::bindings
