// The modality switch (switching/): deriveSwitchEvents on hand-built pivot-velocity profiles
// (threshold edges, held flags, debounce against a brute-force reference, bad input) and
// SwitchRuntime fed with the samples of a real pick-and-place plan (exact, noisy, slowed down,
// with wrong timestamps), its error statuses and that update() does not allocate.
//
// This binary overrides the global operator new to count allocations.
#include <gtest/gtest.h>

#include "../common/expect_input_error.hpp"

#include "../common/allocation_counter.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "pivotplan/common/error.hpp"
#include "pivotplan/model/default_robot.hpp"
#include "pivotplan/planner/pick_and_place.hpp"
#include "pivotplan/switching/modality_switch.hpp"
#include "pivotplan/switching/switch_runtime.hpp"

using namespace pivotplan;

namespace {

constexpr auto SA = GraspCommand::SlipAvoidance;
constexpr auto GP = GraspCommand::Pivot;

std::vector<double> times(std::size_t n, double dt = 0.05) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = dt * static_cast<double>(i);
  return t;
}

ModalitySwitchOptions opts(double threshold, double min_duration = 0.0) {
  ModalitySwitchOptions o;
  o.threshold = threshold;
  o.min_duration = min_duration;
  return o;
}

struct Ev {
  int sample;
  GraspCommand command;
};

void expectEvents(const std::vector<GraspCommandEvent>& got, const std::vector<Ev>& want,
                  const std::vector<double>& t, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_EQ(got[k].sample, want[k].sample) << what << " event " << k;
    EXPECT_EQ(got[k].command, want[k].command) << what << " event " << k;
    EXPECT_DOUBLE_EQ(got[k].t, t[want[k].sample]) << what << " event " << k;
  }
}

// Brute-force reference of the debounced events, sample by sample:
// - a held interval is a maximal run of held samples; unheld samples have no mode;
// - in it, a raw segment is a maximal run of samples with one raw mode (|v| > threshold:
//   pivoting); its duration runs from its first sample's time to the time of the first sample
//   after it (held or not), or to the last time if it reaches the end of the data;
// - the first segment of every held interval stands; a later segment shorter than
//   min_duration takes the mode of the segment before it (after relabelling);
// - events: the first sample of each held interval, and every sample whose label differs from
//   the previous sample's within the interval.
std::vector<GraspCommandEvent> referenceEvents(const std::vector<double>& t,
                                               const std::vector<double>& v,
                                               const std::vector<char>& held, double threshold,
                                               double min_duration) {
  const int n = static_cast<int>(t.size());
  std::vector<int> raw(n, -1), label(n, -1);
  for (int i = 0; i < n; ++i)
    if (held[i]) raw[i] = std::abs(v[i]) > threshold ? 1 : 0;
  for (int i = 0; i < n;) {
    if (!held[i]) {
      ++i;
      continue;
    }
    int b = i;
    while (b + 1 < n && held[b + 1]) ++b;  // held interval [i, b]
    int kept = -1;
    for (int s = i; s <= b;) {
      int e = s;
      while (e + 1 <= b && raw[e + 1] == raw[s]) ++e;  // segment [s, e]
      const double end = e + 1 < n ? t[e + 1] : t[n - 1];
      const bool first = s == i;
      if (first || end - t[s] >= min_duration) kept = raw[s];
      for (int k = s; k <= e; ++k) label[k] = kept;
      s = e + 1;
    }
    i = b + 1;
  }
  std::vector<GraspCommandEvent> out;
  for (int i = 0; i < n; ++i) {
    if (!held[i]) continue;
    if (i == 0 || !held[i - 1] || label[i] != label[i - 1])
      out.push_back({t[i], label[i] ? GP : SA, 0.0, i});
  }
  return out;
}

bool sameEvents(const std::vector<GraspCommandEvent>& a, const std::vector<GraspCommandEvent>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].sample != b[k].sample || a[k].command != b[k].command || a[k].t != b[k].t)
      return false;
  return true;
}

std::string describe(const std::vector<double>& t, const std::vector<double>& v,
                     const std::vector<char>& h, const std::vector<GraspCommandEvent>& got,
                     const std::vector<GraspCommandEvent>& want) {
  std::string s = "profile (t:|v|>thr?held):";
  for (std::size_t i = 0; i < t.size(); ++i)
    s += " " + std::to_string(t[i]).substr(0, 5) + ":" + (std::abs(v[i]) > 0.01 ? "P" : "s") +
         (h[i] ? "H" : "-");
  auto list = [](const std::vector<GraspCommandEvent>& e) {
    std::string r;
    for (const auto& x : e) r += " " + std::to_string(x.sample) + (x.command == GP ? "GP" : "SA");
    return r;
  };
  return s + "\n got:" + list(got) + "\n want:" + list(want);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// deriveSwitchEvents
// ---------------------------------------------------------------------------------------------

TEST(DeriveGraspCommandEvents, ExactlyAtThresholdIsNotPivoting) {
  const double thr = 0.01;
  const std::vector<double> t = times(6);
  // |v| == threshold (either sign) stays slipping avoidance; the next representable value
  // above it is pivoting.
  const double above = std::nextafter(thr, 1.0);
  const std::vector<double> v = {0.0, thr, -thr, above, -above, thr};
  const std::vector<char> h(6, 1);
  expectEvents(deriveSwitchEvents(t, v, h, opts(thr)), {{0, SA}, {3, GP}, {5, SA}}, t, "edges");
  // A zero threshold: any non-zero velocity pivots, zero does not.
  const std::vector<double> v0 = {0.0, 1e-300, 0.0, -1e-300, 0.0, 0.0};
  expectEvents(deriveSwitchEvents(t, v0, h, opts(0.0)),
               {{0, SA}, {1, GP}, {2, SA}, {3, GP}, {4, SA}}, t, "zero threshold");
}

TEST(DeriveGraspCommandEvents, FirstHeldSampleStartsWithItsOwnMode) {
  const std::vector<double> t = times(5);
  const std::vector<char> h = {0, 1, 1, 1, 0};
  // Pivoting right at the first held sample: the first event is GP, not SA.
  expectEvents(deriveSwitchEvents(t, {0, 0.5, 0.5, 0, 0}, h, opts(0.01)), {{1, GP}, {3, SA}}, t,
               "starts pivoting");
  expectEvents(deriveSwitchEvents(t, {0, 0, 0, 0, 0}, h, opts(0.01)), {{1, SA}}, t, "never pivots");
}

TEST(DeriveGraspCommandEvents, EventsOnlyWhileHeld) {
  const std::vector<double> t = times(10);
  // Fast pivot velocity where nothing is held produces nothing; no samples held -> no events.
  const std::vector<double> v = {1, 1, 0, 0, 1, 1, 0, 1, 1, 1};
  EXPECT_TRUE(deriveSwitchEvents(t, v, std::vector<char>(10, 0), opts(0.01)).empty());
  const std::vector<char> h = {0, 0, 1, 1, 1, 0, 0, 0, 0, 0};
  const auto ev = deriveSwitchEvents(t, v, h, opts(0.01));
  expectEvents(ev, {{2, SA}, {4, GP}}, t, "held 2..4");
  for (const auto& e : ev) EXPECT_TRUE(h[e.sample]) << "event at unheld sample " << e.sample;
  // Empty input: no events, no error.
  EXPECT_TRUE(deriveSwitchEvents({}, {}, {}, opts(0.01)).empty());
}

TEST(DeriveGraspCommandEvents, HeldSegmentAfterAReleaseStartsWithAnEvent) {
  const std::vector<double> t = times(9);
  const std::vector<double> v(9, 0.0);  // never pivoting: same mode on both sides of the gap
  const std::vector<char> h = {1, 1, 1, 0, 0, 1, 1, 0, 1};
  expectEvents(deriveSwitchEvents(t, v, h, opts(0.01)), {{0, SA}, {5, SA}, {8, SA}}, t,
               "three held intervals");
  // Pivoting through the release: the second interval starts with GP again.
  const std::vector<double> vp = {0, 1, 1, 1, 1, 1, 1, 0, 0};
  expectEvents(deriveSwitchEvents(t, vp, h, opts(0.01)), {{0, SA}, {1, GP}, {5, GP}, {8, SA}}, t,
               "pivoting across the gap");
}

TEST(DeriveGraspCommandEvents, MinDurationMergesShortSegmentsHandBuilt) {
  // dt = 0.1: a blip of one sample lasts 0.1 s, two samples 0.2 s.
  const std::vector<double> t = times(12, 0.1);
  const std::vector<char> h(12, 1);
  //                          SA  SA  GP  SA  SA  SA  GP  GP  GP  SA  SA  SA
  const std::vector<double> v = {0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0};
  expectEvents(deriveSwitchEvents(t, v, h, opts(0.01, 0.0)),
               {{0, SA}, {2, GP}, {3, SA}, {6, GP}, {9, SA}}, t, "no debounce");
  // 0.15 s: the one-sample GP blip (0.1 s) merges into SA; the 0.3 s GP stays.
  expectEvents(deriveSwitchEvents(t, v, h, opts(0.01, 0.15)), {{0, SA}, {6, GP}, {9, SA}}, t,
               "debounce 0.15");
  // 0.35 s: the 0.3 s GP segment is short too: only the first event stays.
  expectEvents(deriveSwitchEvents(t, v, h, opts(0.01, 0.35)), {{0, SA}}, t, "debounce 0.35");
  // A chatter of alternating samples inside a long GP: one GP segment.
  const std::vector<double> c = {0, 0, 0, 1, 0, 1, 0, 1, 1, 1, 1, 0};
  const std::vector<double> tc = times(12, 0.1);
  std::vector<char> hc(12, 1);
  const auto ev = deriveSwitchEvents(tc, c, hc, opts(0.01, 0.15));
  EXPECT_TRUE(sameEvents(ev, referenceEvents(tc, c, hc, 0.01, 0.15)))
      << describe(tc, c, hc, ev, referenceEvents(tc, c, hc, 0.01, 0.15));
  // Segments: SA 0-2 (0.3 s), GP 3, SA 4, GP 5, SA 6 (0.1 s each: take SA), GP 7-10 (0.4 s),
  // SA 11 (0 s to the end of the data: takes GP).
  expectEvents(ev, {{0, SA}, {7, GP}}, tc, "chatter");
  for (std::size_t k = 1; k < ev.size(); ++k) EXPECT_NE(ev[k].command, ev[k - 1].command);
}

TEST(DeriveGraspCommandEvents, MinAngleDropsWindowsThatBarelyTurnHandBuilt) {
  // dt = 0.1 s. A run's turn is its velocity integrated over the run (sample k counts for
  // t[k+1] - t[k]): the blip at the start turns 0.2 * 0.1 + 0.1 * 0.1 = 0.03 rad, the later
  // window 0.5 * 0.4 = 0.2 rad, the window of negative velocity |-0.3 * 0.2| = 0.06 rad.
  const std::vector<double> t = times(14, 0.1);
  const std::vector<char> h(14, 1);
  const std::vector<double> v = {0.2, 0.1, 0, 0, 0.5, 0.5, 0.5, 0.5, 0, 0, -0.3, -0.3, 0, 0};
  ModalitySwitchOptions o = opts(0.01, 0.0);
  expectEvents(deriveSwitchEvents(t, v, h, o),
               {{0, GP}, {2, SA}, {4, GP}, {8, SA}, {10, GP}, {12, SA}}, t, "no min_angle");
  o.min_angle = 0.05;  // the 0.03 rad blip (the interval's first segment) becomes SA
  expectEvents(deriveSwitchEvents(t, v, h, o), {{0, SA}, {4, GP}, {8, SA}, {10, GP}, {12, SA}}, t,
               "min_angle 0.05");
  o.min_angle = 0.1;  // the 0.06 rad window goes too; the 0.2 rad one stays
  expectEvents(deriveSwitchEvents(t, v, h, o), {{0, SA}, {4, GP}, {8, SA}}, t, "min_angle 0.1");
  o.min_angle = 0.25;  // nothing turns that much
  expectEvents(deriveSwitchEvents(t, v, h, o), {{0, SA}}, t, "min_angle 0.25");
  // a window that turns back and forth within one run counts its net turn
  const std::vector<double> w = {0, 0, 0.5, -0.5, 0.5, -0.5, 0, 0};
  const std::vector<double> tw = times(8, 0.1);
  o.min_angle = 0.05;
  expectEvents(deriveSwitchEvents(tw, w, std::vector<char>(8, 1), o), {{0, SA}}, tw, "net turn");
  o.min_angle = -0.1;
  EXPECT_THROW(deriveSwitchEvents(t, v, h, o), InputError);
}

// One held interval to the end of the data: random profiles, unequal time steps, against the
// brute-force reference.
TEST(DeriveGraspCommandEvents, MinDurationMatchesBruteForceOneHeldInterval) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dtd(0.01, 0.12), u(0.0, 1.0);
  int with_events = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + static_cast<int>(u(rng) * 40);
    std::vector<double> t(n), v(n);
    std::vector<char> h(n, 0);
    double tt = 0.0;
    const double p_flip = 0.1 + 0.5 * u(rng);
    bool piv = u(rng) < 0.5;
    const int first_held = static_cast<int>(u(rng) * n * 0.3);
    for (int i = 0; i < n; ++i) {
      t[i] = tt;
      tt += dtd(rng);
      if (u(rng) < p_flip) piv = !piv;
      v[i] = (piv ? 0.02 + u(rng) : 0.01 * u(rng)) * (u(rng) < 0.5 ? -1 : 1);
      h[i] = i >= first_held;
    }
    const double md = 0.3 * u(rng);
    const auto got = deriveSwitchEvents(t, v, h, opts(0.01, md));
    const auto want = referenceEvents(t, v, h, 0.01, md);
    ASSERT_TRUE(sameEvents(got, want)) << "trial " << trial << " min_duration " << md << "\n"
                                       << describe(t, v, h, got, want);
    with_events += got.size() > 2;
    // Without debouncing: exactly the raw mode changes.
    ASSERT_TRUE(
        sameEvents(deriveSwitchEvents(t, v, h, opts(0.01)), referenceEvents(t, v, h, 0.01, 0.0)))
        << "trial " << trial;
  }
  EXPECT_GT(with_events, 500);  // the profiles did exercise the debounce
}

// The bug this guards against: with min_duration, the debounce ran over the raw segments of
// all held intervals at once, so a short first segment of a held interval after a release
// was dropped, and when the next segment had the mode of the previous interval's last one,
// the new interval got no event at all.
// DISABLED: fails on the current library (see the report); enable when fixed.
TEST(DeriveGraspCommandEvents, MinDurationKeepsTheEventStartingAHeldIntervalAfterARelease) {
  const std::vector<double> t = times(12, 0.1);
  //                             held 0..3 (SA)  gap 4..6   held 7..11: GP blip, then SA
  const std::vector<char> h = {1, 1, 1, 1, 0, 0, 0, 1, 1, 1, 1, 1};
  const std::vector<double> v = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  const auto ev = deriveSwitchEvents(t, v, h, opts(0.01, 0.15));
  bool starts = false;
  for (const auto& e : ev) starts |= e.sample == 7;
  EXPECT_TRUE(starts) << "no event at the first held sample (7) after the release; "
                      << describe(t, v, h, ev, referenceEvents(t, v, h, 0.01, 0.15));
  EXPECT_TRUE(sameEvents(ev, referenceEvents(t, v, h, 0.01, 0.15)))
      << describe(t, v, h, ev, referenceEvents(t, v, h, 0.01, 0.15));
}

// The same bug's other face: the duration of the last segment of a held interval ran to the
// start of the next interval's first segment, across the unheld gap, so a one-sample blip
// just before a release counted as long and was not merged.
// DISABLED: fails on the current library (see the report); enable when fixed.
TEST(DeriveGraspCommandEvents, MinDurationDoesNotCountTheUnheldGapIntoASegment) {
  const std::vector<double> t = times(14, 0.1);
  //                           held 0..4: SA SA SA SA GP | gap 5..11 | held 12..13 SA
  const std::vector<char> h = {1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1, 1};
  const std::vector<double> v = {0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const auto ev = deriveSwitchEvents(t, v, h, opts(0.01, 0.15));
  for (const auto& e : ev)
    EXPECT_NE(e.command, GP) << "the 0.1 s pivoting blip at sample 4 survived min_duration 0.15 s";
  EXPECT_TRUE(sameEvents(ev, referenceEvents(t, v, h, 0.01, 0.15)))
      << describe(t, v, h, ev, referenceEvents(t, v, h, 0.01, 0.15));
}

// Several held intervals, random: the properties that must hold whatever the debounce does.
TEST(DeriveGraspCommandEvents, MinDurationInvariantsSeveralHeldIntervals) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 2 + static_cast<int>(u(rng) * 40);
    std::vector<double> t = times(n, 0.05), v(n);
    std::vector<char> h(n);
    bool held = u(rng) < 0.5, piv = false;
    for (int i = 0; i < n; ++i) {
      if (u(rng) < 0.15) held = !held;
      if (u(rng) < 0.3) piv = !piv;
      h[i] = held;
      v[i] = piv ? 0.5 : 0.0;
    }
    const double md = 0.2 * u(rng);
    const auto ev = deriveSwitchEvents(t, v, h, opts(0.01, md));
    int last = -1;
    for (std::size_t k = 0; k < ev.size(); ++k) {
      ASSERT_TRUE(h[ev[k].sample]) << "trial " << trial;
      ASSERT_GT(ev[k].sample, last) << "trial " << trial;
      ASSERT_EQ(ev[k].t, t[ev[k].sample]);
      // within one held interval, consecutive events alternate
      bool same_interval = k > 0;
      for (int i = last + 1; same_interval && i <= ev[k].sample; ++i) same_interval = h[i];
      if (same_interval) ASSERT_NE(ev[k].command, ev[k - 1].command) << "trial " << trial;
      last = ev[k].sample;
    }
  }
}

TEST(DeriveGraspCommandEvents, BadInputThrowsInputError) {
  const std::vector<double> t = times(4), v = {0, 0.1, 0, 0};
  const std::vector<char> h(4, 1);
  EXPECT_THROW(deriveSwitchEvents(t, {0, 0.1, 0}, h, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents({0, 0.05, 0.1}, v, h, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, {1, 1, 1}, opts(0.01)), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(deriveSwitchEvents({0, nan, 0.1, 0.15}, v, h, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, {0, nan, 0, 0}, h, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, {0, inf, 0, 0}, h, opts(0.01)), InputError);
  // NaN in an unheld sample is still bad input.
  EXPECT_THROW(deriveSwitchEvents(t, {nan, 0, 0, 0}, {0, 1, 1, 1}, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents({0, 0.1, 0.05, 0.2}, v, h, opts(0.01)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, h, opts(-1e-9)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, h, opts(nan)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, h, opts(inf)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, h, opts(0.01, -0.1)), InputError);
  EXPECT_THROW(deriveSwitchEvents(t, v, h, opts(0.01, nan)), InputError);
  // The message names the sample.
  pivotplan::test::expectInputError(
      [&] {
        deriveSwitchEvents({0, 0.1, 0.05, 0.2}, v, h, opts(0.01));
      },
      "2");
}

// ---------------------------------------------------------------------------------------------
// SwitchRuntime, fed with a real plan's samples
// ---------------------------------------------------------------------------------------------

namespace {

// Object E of the knowledge base (the desk experiments' rice pack).
ObjectModel objectE() {
  ObjectModel o;
  o.name = "E";
  o.mass = 0.51;
  o.mu = 0.5;
  o.p_OCog = Eigen::Vector3d(0, 0, 0.06);
  o.shape = Shape::box(0.06, 0.09, 0.17);
  o.X_OS.translation() = Eigen::Vector3d(0, 0, 0.06);
  o.width = 0.06;
  return o;
}

Obstacle box(const std::string& name, Eigen::Vector3d size, Eigen::Vector3d center) {
  Obstacle e;
  e.name = name;
  e.shape = Shape::box(size.x(), size.y(), size.z());
  e.X_WS.translation() = center;
  return e;
}

struct PlannedCase {
  bool ok = false;
  std::string reason;
  Eigen::MatrixXd robot_q;  // samples x robot joints (no pivot joint)
  std::vector<double> t;
  std::vector<GraspCommandEvent> events;
  int pivot_events = 0;
};

// The 0.72 m desk of Scene.builtin("desk"): object E from the floor at (1.05, 0.7) onto the desk
// at (2.2, 0), free angles; the events derived with a held flag per sample as Python does
// (every sample inside a holding phase, its boundaries included).
const PlannedCase& deskPlan() {
  static PlannedCase c = [] {
    PlannedCase out;
    RobotModel model = DefaultRobot::load(std::string(PIVOTPLAN_DATA_DIR) + "/urdf/donbot.urdf");
    const double h = 0.72, board = 0.03;
    const ObjectModel obj = objectE();
    PlanningScene scene;
    scene.addObstacle(box("floor", {12, 12, 0.02}, {0, 0, -0.01}));
    scene.addObstacle(box("desk_top", {0.6, 1.2, board}, {2.3, 0, h - board / 2}));
    scene.addObstacle(box("desk_body", {0.5, 1.1, h - board}, {2.35, 0, (h - board) / 2}));
    const double below = 0.06 + 0.17 / 2;  // grasp point above the object's bottom
    PickAndPlaceRequest req;
    req.object = obj;
    req.object_name = "E";
    req.p_WPick = Eigen::Vector3d(1.05, 0.7, below);
    req.p_WPlace = Eigen::Vector3d(2.2, 0.0, h + below + 0.003);
    req.pick_support = "floor";
    req.place_support = "desk_top";
    Obstacle item;
    item.name = "E";
    item.shape = obj.shape;
    item.X_WS = graspFrame(req.p_WPick, req.forward_pick) * obj.X_OS;
    scene.addObstacle(item);
    MotionPlanner planner(model);
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.robotDof());
    q0.segment(3, 6) << 0.0, -1.9, 1.9, -M_PI / 2, -M_PI / 2, 0.0;
    scene.setRobotState(q0);
    const PickAndPlacePlan r = planPickAndPlace(planner, scene, req);
    out.ok = r.ok();
    out.reason = r.reason;
    if (!out.ok) return out;
    const Trajectory& tr = r.trajectory;
    const int n = tr.size(), nr = model.robotDof();
    out.t = tr.t;
    out.robot_q.resize(n, nr);
    int pivot = -1;
    for (std::size_t j = 0; j < tr.joint_names.size(); ++j)
      if (tr.joint_names[j] == "pivot_joint") pivot = static_cast<int>(j);
    std::vector<double> v(n);
    std::vector<char> held(n, 0);
    for (int i = 0; i < n; ++i) {
      out.robot_q.row(i) = tr.q[i].head(nr).transpose();
      v[i] = tr.qd[i][pivot];
      for (const auto& p : tr.phases)
        if (p.holding && tr.t[i] >= p.t_start - 1e-9 && tr.t[i] <= p.t_end + 1e-9) held[i] = 1;
    }
    out.events = deriveSwitchEvents(tr.t, v, held);
    for (const auto& e : out.events) out.pivot_events += e.command == GP;
    return out;
  }();
  return c;
}

// Feeds the stream; returns, per event, the index of the stream sample it fired at (-1: never),
// and checks every event fires once, in order.
std::vector<int> feed(SwitchRuntime& rt, const std::vector<Eigen::VectorXd>& stream,
                      const std::vector<double>& stamps, std::vector<int>* progress = nullptr) {
  std::vector<int> fired_at(rt.events().size(), -1);
  int expected_next = 0;
  for (std::size_t i = 0; i < stream.size(); ++i) {
    const SwitchRuntimeOutput o = rt.update(stamps[i], stream[i]);
    EXPECT_TRUE(o.status == SwitchRuntimeStatus::Ok || o.status == SwitchRuntimeStatus::Finished)
        << "sample " << i << " status " << static_cast<int>(o.status) << " distance " << o.distance;
    if (progress) progress->push_back(o.progress);
    if (o.fired) {
      EXPECT_LT(expected_next, static_cast<int>(fired_at.size())) << "extra event at " << i;
      if (expected_next >= static_cast<int>(fired_at.size())) break;
      EXPECT_EQ(o.event.sample, rt.events()[expected_next].sample) << "out of order at " << i;
      EXPECT_EQ(o.event.command, rt.events()[expected_next].command);
      fired_at[expected_next++] = static_cast<int>(i);
    }
  }
  EXPECT_EQ(expected_next, static_cast<int>(fired_at.size())) << "not every event fired";
  EXPECT_EQ(rt.nextEvent(), static_cast<int>(fired_at.size()));
  return fired_at;
}

std::vector<Eigen::VectorXd> rows(const Eigen::MatrixXd& m) {
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < m.rows(); ++i) out.push_back(m.row(i).transpose());
  return out;
}

}  // namespace

class SwitchRuntimePlanned : public ::testing::Test {
 protected:
  void SetUp() override {
    const PlannedCase& c = deskPlan();
    ASSERT_TRUE(c.ok) << c.reason;
    ASSERT_GE(c.events.size(), 3u) << "the plan should pivot at least once";
    ASSERT_GE(c.pivot_events, 1);
  }
};

namespace {
// The first sample of the run of identical robot configurations that sample s belongs to (the
// robot stands still while the gripper closes or opens).
int firstOfStandstill(const Eigen::MatrixXd& q, int s) {
  int first = s;
  while (first > 0 && (q.row(first - 1) - q.row(s)).norm() == 0.0) --first;
  return first;
}
}  // namespace

TEST_F(SwitchRuntimePlanned, ThePlannedSamplesFireEachEventAtItsSample) {
  const PlannedCase& c = deskPlan();
  SwitchRuntime rt(c.robot_q, c.events);
  std::vector<int> progress;
  const auto at = feed(rt, rows(c.robot_q), c.t, &progress);
  int checked = 0;
  for (std::size_t k = 0; k < at.size(); ++k) {
    // Events whose configuration is new (the robot moves into it): fed exactly, each fires at
    // its own sample. (An event inside a planned standstill fires as soon as the standstill
    // is reached: EventAtAStandstillFiresWhenItsConfigurationIsReached.)
    const int s = c.events[k].sample;
    if (firstOfStandstill(c.robot_q, s) != s) continue;
    EXPECT_EQ(at[k], s) << "event " << k;
    ++checked;
  }
  EXPECT_GE(checked, 3);
  // Progress never goes back and ends at the last sample.
  for (std::size_t i = 1; i < progress.size(); ++i) EXPECT_GE(progress[i], progress[i - 1]);
  EXPECT_EQ(progress.back(), static_cast<int>(c.robot_q.rows()) - 1);
  EXPECT_EQ(rt.update(c.t.back(), c.robot_q.row(c.robot_q.rows() - 1).transpose()).status,
            SwitchRuntimeStatus::Finished);
}

// An event at a sample where the planned robot stands still (e.g. the slipping-avoidance event
// that starts the held interval, whose configuration equals the samples of the closing grasp)
// is reached as soon as the measured configuration equals it: it must fire by its sample, not
// when the robot moves again (the runtime breaks ties between identical planned samples toward
// the latest; toward the earliest it fired up to 0.5 s late).
TEST_F(SwitchRuntimePlanned, EventAtAStandstillFiresWhenItsConfigurationIsReached) {
  const PlannedCase& c = deskPlan();
  SwitchRuntime rt(c.robot_q, c.events);
  const auto at = feed(rt, rows(c.robot_q), c.t);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const int s = c.events[k].sample;
    EXPECT_GE(at[k], firstOfStandstill(c.robot_q, s)) << "event " << k << " early";
    EXPECT_LE(at[k], s) << "event " << k << " (sample " << s << ") fired late, at " << at[k];
  }
}

TEST_F(SwitchRuntimePlanned, WrongTimestampsDoNotChangeWhenEventsFire) {
  const PlannedCase& c = deskPlan();
  SwitchRuntime a(c.robot_q, c.events);
  const auto right = feed(a, rows(c.robot_q), c.t);
  const int n = static_cast<int>(c.t.size());
  // Stamps that are all equal, running backwards, or far ahead of the plan's times: the
  // runtime follows the motion, not the clock.
  std::vector<std::vector<double>> stamps(3, std::vector<double>(n));
  for (int i = 0; i < n; ++i) {
    stamps[0][i] = 0.0;
    stamps[1][i] = 1000.0 - 0.05 * i;
    stamps[2][i] = c.t.back() + 10.0 + 3.0 * i;
  }
  for (const auto& s : stamps) {
    SwitchRuntime b(c.robot_q, c.events);
    EXPECT_EQ(feed(b, rows(c.robot_q), s), right);
  }
  // Conversely: the plan's own time stamps on a motion that has not started yet fire nothing
  // beyond what the start configuration has reached.
  SwitchRuntime d(c.robot_q, c.events);
  const Eigen::VectorXd q0 = c.robot_q.row(0).transpose();
  for (int i = 0; i < n; ++i) {
    const auto o = d.update(c.t[i], q0);
    EXPECT_FALSE(o.fired && o.event.sample > 0) << "fired by time at " << i;
  }
  EXPECT_EQ(d.nextEvent(), 0);
}

TEST_F(SwitchRuntimePlanned, SlowerExecutionFiresWhereTheMotionReachesEachEvent) {
  const PlannedCase& c = deskPlan();
  const int n = static_cast<int>(c.robot_q.rows());
  for (const int slow : {2, 3, 5}) {
    // `slow` stream samples per planned step, linearly interpolated; stamps of a slower clock.
    std::vector<Eigen::VectorXd> stream;
    std::vector<double> stamps, u;  // u: the plan sample index the stream sample is at
    for (int i = 0; i + 1 < n; ++i)
      for (int k = 0; k < slow; ++k) {
        const double f = static_cast<double>(k) / slow;
        stream.push_back(((1 - f) * c.robot_q.row(i) + f * c.robot_q.row(i + 1)).transpose());
        stamps.push_back(slow * (c.t[i] + f * (c.t[i + 1] - c.t[i])));
        u.push_back(i + f);
      }
    stream.push_back(c.robot_q.row(n - 1).transpose());
    stamps.push_back(slow * c.t.back());
    u.push_back(n - 1);
    SwitchRuntime rt(c.robot_q, c.events);
    const auto at = feed(rt, stream, stamps);
    for (std::size_t k = 0; k < at.size(); ++k) {
      const int s = c.events[k].sample;
      if (at[k] < 0 || firstOfStandstill(c.robot_q, s) != s)
        continue;  // standstill events: tested above
      const Eigen::VectorXd qs = c.robot_q.row(s).transpose();
      // Not before the stream is nearer to the event's configuration than to the previous
      // sample's (half a step), and not after it is at it.
      EXPECT_LE(u[at[k]], s + 1e-9) << "slow " << slow << " event " << k << " late";
      const double d_fired = (stream[at[k]] - qs).norm();
      const double step = s > 0 ? (c.robot_q.row(s) - c.robot_q.row(s - 1)).norm() : 0.0;
      EXPECT_LE(d_fired, 0.5 * step + 1e-9)
          << "slow " << slow << " event " << k << " fired " << d_fired << " away";
    }
  }
}

TEST_F(SwitchRuntimePlanned, NoisyMeasurementsFireEveryEventOnceNearItsSample) {
  const PlannedCase& c = deskPlan();
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1e-3);  // 1 mm / 1 mrad measurement noise
  auto stream = rows(c.robot_q);
  for (auto& q : stream)
    for (int j = 0; j < q.size(); ++j) q[j] += noise(rng);
  SwitchRuntime rt(c.robot_q, c.events);
  const auto at = feed(rt, stream, c.t);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const int s = c.events[k].sample;
    if (at[k] < 0 || firstOfStandstill(c.robot_q, s) != s)
      continue;  // standstill events: tested above
    // It fires where the motion is (within the noise) at the event's configuration.
    const double d = (c.robot_q.row(at[k]) - c.robot_q.row(s)).norm();
    EXPECT_LT(d, 0.02) << "event " << k << " at stream sample " << at[k] << ", planned " << s;
    EXPECT_LE(std::abs(at[k] - s), 10) << "event " << k;
  }
}

TEST_F(SwitchRuntimePlanned, BadInputLeavesTheStateUnchanged) {
  const PlannedCase& c = deskPlan();
  SwitchRuntime rt(c.robot_q, c.events);
  const int n = static_cast<int>(c.robot_q.rows());
  const int mid = c.events[1].sample - 1;  // just before the second event
  int kept = -1;
  for (int i = 0; i <= mid; ++i) kept = rt.update(c.t[i], c.robot_q.row(i).transpose()).progress;
  const int next = rt.nextEvent();
  ASSERT_EQ(next, 1);
  const Eigen::VectorXd q_event = c.robot_q.row(c.events[1].sample).transpose();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd bad = q_event;
  bad[2] = nan;
  const Eigen::VectorXd too_long = Eigen::VectorXd::Zero(c.robot_q.cols() + 1);
  const Eigen::VectorXd too_short = q_event.head(c.robot_q.cols() - 1);
  for (int rep = 0; rep < 3; ++rep) {
    for (const auto& [t, q] : {std::pair<double, Eigen::VectorXd>{c.t[mid], bad},
                               {c.t[mid], too_long},
                               {c.t[mid], too_short},
                               {nan, q_event},
                               {std::numeric_limits<double>::infinity(), q_event}}) {
      const auto o = rt.update(t, q);
      EXPECT_EQ(o.status, SwitchRuntimeStatus::BadInput);
      EXPECT_FALSE(o.fired);
      EXPECT_EQ(o.progress, kept) << "BadInput reports the progress kept";
      EXPECT_EQ(rt.nextEvent(), next);
    }
  }
  // The next good sample (the event's own) carries on as if nothing had happened.
  const auto o = rt.update(c.t[mid + 1], q_event);
  EXPECT_EQ(o.status, SwitchRuntimeStatus::Ok);
  EXPECT_TRUE(o.fired);
  EXPECT_EQ(o.event.sample, c.events[1].sample);
  EXPECT_EQ(o.progress, c.events[1].sample);
  (void)n;
}

TEST_F(SwitchRuntimePlanned, DivergedWhenFarFromThePlanAndRecovers) {
  const PlannedCase& c = deskPlan();
  SwitchRuntimeOptions o;
  o.divergence_tolerance = 0.2;
  SwitchRuntime rt(c.robot_q, c.events, o);
  const int s1 = c.events[1].sample;
  for (int i = 0; i < s1; ++i) rt.update(c.t[i], c.robot_q.row(i).transpose());
  ASSERT_EQ(rt.nextEvent(), 1);
  // Far from every planned sample in the window: one joint 0.5 rad off.
  Eigen::VectorXd far = c.robot_q.row(s1).transpose();
  far[4] += 0.5;
  const auto d = rt.update(c.t[s1], far);
  EXPECT_EQ(d.status, SwitchRuntimeStatus::Diverged);
  EXPECT_FALSE(d.fired);
  EXPECT_GT(d.distance, 0.2);
  EXPECT_EQ(rt.nextEvent(), 1);
  // A config that equals a planned sample far ahead (beyond the window) is "far" as well: the
  // runtime does not jump ahead and fire skipped events.
  const int ahead = std::min<int>(static_cast<int>(c.robot_q.rows()) - 1, s1 + 200);
  if ((c.robot_q.row(ahead) - c.robot_q.row(s1)).norm() > 0.5) {
    const auto a = rt.update(c.t[s1], c.robot_q.row(ahead).transpose());
    EXPECT_EQ(a.status, SwitchRuntimeStatus::Diverged);
    EXPECT_EQ(rt.nextEvent(), 1);
  }
  // Back on the plan: the event fires at its sample.
  const auto r = rt.update(c.t[s1], c.robot_q.row(s1).transpose());
  EXPECT_EQ(r.status, SwitchRuntimeStatus::Ok);
  EXPECT_TRUE(r.fired);
  EXPECT_EQ(r.event.sample, s1);
  // reset() goes back to the start: the first event fires again at sample 0's config... or
  // wherever the first event's configuration is reached.
  rt.reset();
  EXPECT_EQ(rt.nextEvent(), 0);
  const auto again = feed(rt, rows(c.robot_q), c.t);
  EXPECT_EQ(again.size(), c.events.size());
}

TEST_F(SwitchRuntimePlanned, UpdateDoesNotAllocate) {
  const PlannedCase& c = deskPlan();
  SwitchRuntime rt(c.robot_q, c.events);
  const auto stream = rows(c.robot_q);
  Eigen::VectorXd bad = stream[0];
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd far = stream[0];
  far[0] += 5.0;
  int fired = 0;
  const long before = test::g_allocations.load();
  for (std::size_t i = 0; i < stream.size(); ++i) {
    fired += rt.update(c.t[i], stream[i]).fired;
    rt.update(c.t[i], bad);
    rt.update(c.t[i], far);
  }
  rt.reset();
  // A fixed-size Eigen type and a Map go through Ref without a temporary allocation.
  Eigen::Matrix<double, 9, 1> fixed = stream[0];
  if (c.robot_q.cols() == 9) rt.update(0.0, fixed);
  rt.update(0.0, Eigen::Map<const Eigen::VectorXd>(stream[0].data(), stream[0].size()));
  const long allocs = test::g_allocations.load() - before;
  EXPECT_EQ(allocs, 0);
  EXPECT_EQ(fired, static_cast<int>(c.events.size()));
}

TEST(SwitchRuntime, ConstructorRejectsBadPlans) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(10, 3);
  for (int i = 0; i < 10; ++i) q(i, 0) = 0.1 * i;
  EXPECT_THROW(SwitchRuntime(Eigen::MatrixXd(0, 3), {}), InputError);
  EXPECT_THROW(SwitchRuntime(q, {{0.0, SA, 0.0, 10}}), InputError);
  EXPECT_THROW(SwitchRuntime(q, {{0.0, SA, -1}}), InputError);
  EXPECT_THROW(SwitchRuntime(q, {{0.5, GP, 0.0, 5}, {0.1, SA, 0.0, 1}}), InputError);
  Eigen::MatrixXd qn = q;
  qn(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SwitchRuntime(qn, {}), InputError);
  SwitchRuntimeOptions o;
  o.window = 0;
  EXPECT_THROW(SwitchRuntime(q, {}, o), InputError);
  o = {};
  o.divergence_tolerance = 0.0;
  EXPECT_THROW(SwitchRuntime(q, {}, o), InputError);
  EXPECT_NO_THROW(SwitchRuntime(q, {{0.0, SA, 0.0, 0}, {0.5, GP, 0.0, 5}}));
}

TEST(SwitchRuntime, NoEventsIsFinishedAndTracksProgress) {
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(10, 2);
  for (int i = 0; i < 10; ++i) q(i, 0) = 0.1 * i;
  SwitchRuntime rt(q, {});
  for (int i = 0; i < 10; ++i) {
    const auto o = rt.update(0.0, q.row(i).transpose());
    EXPECT_EQ(o.status, SwitchRuntimeStatus::Finished);
    EXPECT_FALSE(o.fired);
    EXPECT_EQ(o.progress, i);
  }
}

TEST(SwitchRuntime, SeveralEventsReachedAtOnceFireOnePerUpdate) {
  // A synthetic straight-line plan; the stream jumps from sample 0 to sample 8 (within the
  // window): the three events it passed fire on three consecutive updates, in order.
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(12, 2);
  for (int i = 0; i < 12; ++i) q(i, 0) = 0.01 * i;
  SwitchRuntime rt(q, {{0.0, SA, 0.0, 2}, {0.1, GP, 0.0, 4}, {0.2, SA, 0.0, 7}});
  auto o = rt.update(0.0, q.row(0).transpose());
  EXPECT_FALSE(o.fired);
  const Eigen::VectorXd q8 = q.row(8).transpose();
  std::vector<int> got;
  for (int k = 0; k < 4; ++k) {
    o = rt.update(0.0, q8);
    if (o.fired) got.push_back(o.event.sample);
  }
  EXPECT_EQ(got, (std::vector<int>{2, 4, 7}));
  EXPECT_EQ(o.status, SwitchRuntimeStatus::Finished);
}
