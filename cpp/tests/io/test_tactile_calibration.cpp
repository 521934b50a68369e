// The calibration file: the three models evaluated against hand-written closed forms, and the
// loader naming the line of every kind of bad record.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pivotplan/io/tactile_calibration.hpp"

namespace pivotplan {
namespace {

std::string nums(int n, double v) {
  std::ostringstream s;
  for (int i = 0; i < n; ++i) s << ' ' << v;
  return s.str();
}

// A header with offsets 0 and scales 1 except input_scale 2 and output_scale 10.
std::string header(const char* model, int layers) {
  return std::string("pivotplan-tactile-calibration 1\n# a comment\n\nmodel ") + model +
         "\ninput_offset" + nums(25, 0.0) + "\ninput_scale" + nums(25, 2.0) + "\noutput_offset" +
         nums(6, 0.0) + "\noutput_scale" + nums(6, 10.0) + "\nlayers " + std::to_string(layers) +
         "\n";
}

// Rows of a layer with weight W(o, i) = w(o, i) and bias b(o).
template <class F, class B>
std::string layer(int in, int out, const char* act, F w, B b) {
  std::ostringstream s;
  s << "layer " << in << ' ' << out << ' ' << act << '\n';
  s.precision(17);
  for (int o = 0; o < out; ++o) {
    s << "row";
    for (int i = 0; i < in; ++i) s << ' ' << w(o, i);
    s << ' ' << b(o) << '\n';
  }
  return s.str();
}

std::vector<double> volts() {
  std::vector<double> v(25);
  for (int i = 0; i < 25; ++i) v[i] = 0.01 * (i + 1) - 0.1;
  return v;
}

TEST(TactileCalibration, LinearEqualsHandComputation) {
  // wrench_o = 10 * (sum_i (o + 1) * 0.001 * i * 2 v_i + 0.1 o)
  const std::string text = header("linear", 1) +
                           layer(
                               25, 6, "linear", [](int o, int i) { return (o + 1) * 0.001 * i; },
                               [](int o) { return 0.1 * o; }) +
                           "end\n";
  const TactileCalibration c = TactileCalibration::fromText(text);
  EXPECT_EQ(c.kind(), CalibrationKind::Linear);
  const auto v = volts();
  Wrench w;
  ASSERT_EQ(c.evaluate(v.data(), &w), IoStatus::Ok);
  for (int o = 0; o < 6; ++o) {
    double s = 0.1 * o;
    for (int i = 0; i < 25; ++i) s += (o + 1) * 0.001 * i * 2.0 * v[i];
    EXPECT_NEAR(w[o], 10.0 * s, 1e-12) << o;
  }
}

TEST(TactileCalibration, QuadraticFeatureOrder) {
  // Weight 1 on feature 25 + 1 = x0 * x1 (pair order i <= j), weight 1 on 25 + 25 = x1 * x1
  // for output 2, weight 0.5 on x3 for output 5.
  auto w = [](int o, int i) {
    if (o == 0 && i == 26) return 1.0;
    if (o == 2 && i == 50) return 1.0;
    if (o == 5 && i == 3) return 0.5;
    return 0.0;
  };
  const std::string text =
      header("quadratic", 1) + layer(350, 6, "linear", w, [](int) { return 0.0; }) + "end\n";
  const TactileCalibration c = TactileCalibration::fromText(text);
  const auto v = volts();
  Wrench out;
  ASSERT_EQ(c.evaluate(v.data(), &out), IoStatus::Ok);
  const double x0 = 2 * v[0], x1 = 2 * v[1], x3 = 2 * v[3];
  EXPECT_NEAR(out[0], 10 * x0 * x1, 1e-12);
  EXPECT_NEAR(out[2], 10 * x1 * x1, 1e-12);
  EXPECT_NEAR(out[5], 10 * 0.5 * x3, 1e-12);
  EXPECT_NEAR(out[1], 0.0, 1e-15);
}

TEST(TactileCalibration, MlpEqualsHandComputation) {
  // Hidden: 3 tanh units h_u = tanh(sum_i 0.1 (u + 1) x_i + 0.05 u); a relu layer of 2:
  // g_k = relu(h_0 - (k) h_1 + h_2 - 0.01); output_o = 10 * (g_0 * (o + 1) - g_1).
  const std::string text =
      header("mlp", 3) +
      layer(
          25, 3, "tanh", [](int u, int) { return 0.1 * (u + 1); }, [](int u) { return 0.05 * u; }) +
      layer(
          3, 2, "relu", [](int k, int u) { return u == 1 ? -double(k) : 1.0; },
          [](int) { return -0.01; }) +
      layer(
          2, 6, "linear", [](int o, int k) { return k == 0 ? o + 1.0 : -1.0; },
          [](int) { return 0.0; }) +
      "end\n";
  const TactileCalibration c = TactileCalibration::fromText(text);
  const auto v = volts();
  double sx = 0;
  for (double x : v) sx += 2 * x;
  double h[3], g[2];
  for (int u = 0; u < 3; ++u) h[u] = std::tanh(0.1 * (u + 1) * sx + 0.05 * u);
  for (int k = 0; k < 2; ++k) g[k] = std::max(0.0, h[0] - k * h[1] + h[2] - 0.01);
  Wrench out;
  ASSERT_EQ(c.evaluate(v.data(), &out), IoStatus::Ok);
  for (int o = 0; o < 6; ++o) EXPECT_NEAR(out[o], 10 * (g[0] * (o + 1) - g[1]), 1e-12) << o;
  std::vector<double> bad = v;
  bad[4] = std::nan("");
  EXPECT_EQ(c.evaluate(bad.data(), &out), IoStatus::DeviceError);
  EXPECT_TRUE(out.isZero());
}

TEST(TactileCalibration, AnOverflowInsideTheNetworkIsNotOk) {
  // Finite weights whose sum overflows for these volts: +1e308 x0 + 1e308 x1 - 1e308 x2 -
  // 1e308 x3 = inf - inf = NaN in the hidden unit. A relu would turn that NaN into 0 and a
  // tanh an inf into 1, and the output would look like a wrench: it must be an error.
  const auto w = [](int, int i) { return i < 2 ? 1e308 : i < 4 ? -1e308 : 0.0; };
  const auto zero = [](int) { return 0.0; };
  std::vector<double> v(25, 0.0);
  for (int i = 0; i < 4; ++i) v[i] = 1.0;  // x = 2 (input_scale): each product is 2e308 = inf
  for (const char* act : {"relu", "tanh"}) {
    const std::string text = header("mlp", 2) + layer(25, 1, act, w, zero) +
                             layer(
                                 1, 6, "linear", [](int, int) { return 1.0; }, zero) +
                             "end\n";
    const TactileCalibration c = TactileCalibration::fromText(text);
    Wrench out;
    EXPECT_EQ(c.evaluate(v.data(), &out), IoStatus::DeviceError) << act;
    EXPECT_TRUE(out.isZero()) << act;
    // Volts for which the sums stay finite evaluate normally.
    std::vector<double> small(25, 0.0);
    EXPECT_EQ(c.evaluate(small.data(), &out), IoStatus::Ok) << act;
  }
}

struct BadCase {
  std::string text;
  int line;
  const char* says;
};

TEST(TactileCalibration, LoaderNamesTheLine) {
  const std::string lin = layer(
      25, 6, "linear", [](int, int) { return 0.0; }, [](int) { return 0.0; });
  const std::string ok = header("linear", 1) + lin + "end\n";
  // header(): line 1 magic, 2 comment, 3 blank, 4 model, 5-8 vectors, 9 layers, 10 layer,
  // 11-16 rows, 17 end.
  auto replaceLine = [&](int line, const std::string& with) {
    std::istringstream in(ok);
    std::string out, l;
    for (int n = 1; std::getline(in, l); ++n) out += (n == line ? with : l) + "\n";
    return out;
  };
  const std::vector<BadCase> cases = {
      {replaceLine(1, "pivotplan-tactile-calibration 2"), 1, "version"},
      {replaceLine(1, "hello 1"), 1, "expected 'pivotplan-tactile-calibration'"},
      {replaceLine(4, "model cubic"), 4, "linear, quadratic or mlp"},
      {replaceLine(5, "input_offset" + nums(24, 0.0)), 5, "needs 25 values, got 24"},
      {replaceLine(6, "input_scale" + nums(24, 1.0) + " nan"), 6, "value 25 ('nan')"},
      {replaceLine(7, "output_offset 0 0 0 inf 0 0"), 7, "not a finite number"},
      {replaceLine(8, "output_scale 1 1 1 1 1 1e999"), 8, "not a finite number"},
      {replaceLine(9, "layers 2"), 9, "integer in 1..1"},
      {replaceLine(10, "layer 24 6 linear"), 10, "integer in 25..25"},
      {replaceLine(10, "layer 25 6 tanh"), 10, "activation must be linear"},
      {replaceLine(12, "row" + nums(25, 0.0)), 12, "needs 26 values, got 25"},
      {replaceLine(13, "row" + nums(25, 0.0) + " 0x1"), 13, "value 26"},
      {replaceLine(17, "# no end"), 16, "unexpected end of file, expected 'end'"},
      {ok + "row 1\n", 18, "after 'end'"},
      {"", 0, "expected 'pivotplan-tactile-calibration'"},
  };
  for (const BadCase& bc : cases) {
    TactileCalibration c;
    CalibrationError e;
    EXPECT_EQ(c.parse(bc.text.data(), bc.text.size(), &e), IoStatus::InvalidArgument) << bc.says;
    EXPECT_EQ(e.line, bc.line) << bc.says << ": " << e.message;
    EXPECT_NE(e.message.find(bc.says), std::string::npos) << e.message;
    EXPECT_FALSE(c.loaded());
  }
  TactileCalibration c;
  EXPECT_EQ(c.parse(ok.data(), ok.size()), IoStatus::Ok);
  // The mlp's last layer must have 6 outputs and at most 64 hidden units.
  const std::string mlp_bad =
      header("mlp", 2) + layer(
                             25, 65, "tanh", [](int, int) { return 0.0; }, [](int) { return 0.0; });
  CalibrationError e;
  EXPECT_EQ(c.parse(mlp_bad.data(), mlp_bad.size(), &e), IoStatus::InvalidArgument);
  EXPECT_EQ(e.line, 10);
  EXPECT_NE(e.message.find("1..64"), std::string::npos) << e.message;
  EXPECT_TRUE(c.loaded());  // the failed parse left the good model in place
  try {
    TactileCalibration::fromText(mlp_bad, "cal.txt");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("cal.txt:10: "), std::string::npos) << ex.what();
  }
}

}  // namespace
}  // namespace pivotplan
