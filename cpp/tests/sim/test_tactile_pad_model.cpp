// The emulated pad (tactile_pad_model.hpp) against what its physics implies on its own:
//  - unloaded, every taxel reads its rest voltage (the header's rest_j);
//  - under a normal load at the pad centre, the Boussinesq stress under the centre taxel of a
//    uniform circular load (k = inf) is the closed form q (1 - h^3 / (a^2 + h^2)^(3/2)),
//    q = fn / (pi a^2) (Johnson, "Contact Mechanics", 1985, sec. 3.4);
//  - a centred normal load gives a pattern with the square's symmetries (mirror y, mirror z,
//    transpose);
//  - moving the centre of pressure by one pitch with a moment (y = mz / fn, z = -my / fn)
//    moves the pattern by one taxel;
//  - the twist term is odd in mx and the same for the taxels at one radius.
// Taxel j (grid order) sits at y = (col - 2) pitch, z = (2 - row) pitch, row = j / 5,
// col = j % 5. Stresses are read back through the saturation: s = sat atanh((V - rest) / sat).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>

#include "pivotplan/sim/tactile_pad_model.hpp"

using namespace pivotplan;

namespace {

constexpr int kN = 25;

std::array<double, kN> volts(TactilePadModel& m, const Wrench& w) {
  std::array<double, kN> v{};
  m.voltages(w, v.data(), /*noisy=*/false);
  return v;
}

// The signal s_j before saturation [V], from the voltages and the unloaded ones.
std::array<double, kN> signal(const TactilePadParams& p, const std::array<double, kN>& v,
                              const std::array<double, kN>& rest) {
  std::array<double, kN> s{};
  for (int j = 0; j < kN; ++j) {
    const double x = (v[j] - rest[j]) / p.saturation;
    EXPECT_LT(std::abs(x), 0.99) << "taxel " << j << " saturates";
    s[j] = p.saturation * std::atanh(x);
  }
  return s;
}

Wrench normal(double fn) {
  Wrench w = Wrench::Zero();
  w[0] = -fn;  // compression: fx < 0
  return w;
}

int cell(int row, int col) { return row * 5 + col; }

}  // namespace

TEST(TactilePadModel, UnloadedTaxelsReadTheirRestVoltage) {
  TactilePadParams p;
  TactilePadModel m(p);
  const auto v = volts(m, Wrench::Zero());
  for (int j = 0; j < kN; ++j)
    EXPECT_DOUBLE_EQ(v[j], p.rest_volts + p.rest_spread * std::sin(1.7 * j + 0.3)) << j;
}

TEST(TactilePadModel, CentreTaxelUnderUniformLoadMatchesBoussinesq) {
  TactilePadParams p;
  p.pad.k = HUGE_VAL;  // uniform pressure over the contact disc
  p.grid_step = 0.00025;
  TactilePadModel m(p);
  const auto rest = volts(m, Wrench::Zero());
  for (double fn : {1.0, 2.0, 4.0}) {
    const double a = p.pad.delta * std::pow(fn, p.pad.gamma), h = p.layer;
    ASSERT_LT(a, p.half_width);
    const double q = fn / (M_PI * a * a);
    const double sigma = q * (1.0 - h * h * h / std::pow(a * a + h * h, 1.5));
    const auto s = signal(p, volts(m, normal(fn)), rest);
    // Grid quadrature of the disc and the kernel: within 0.5 % (measured: 0.03 %).
    EXPECT_NEAR(s[cell(2, 2)] / p.pressure_gain, sigma, 0.005 * sigma) << "fn " << fn;
    std::cout << "fn " << fn << ": centre stress " << s[cell(2, 2)] / p.pressure_gain
              << " Pa, closed form " << sigma << " Pa\n";
  }
}

TEST(TactilePadModel, CentredNormalLoadHasTheSquaresSymmetries) {
  TactilePadParams p;
  TactilePadModel m(p);
  const auto rest = volts(m, Wrench::Zero());
  const auto s = signal(p, volts(m, normal(3.0)), rest);
  double peak = 0.0;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      const double x = s[cell(r, c)];
      peak = std::max(peak, x);
      EXPECT_NEAR(x, s[cell(r, 4 - c)], 1e-9) << r << "," << c;  // y -> -y
      EXPECT_NEAR(x, s[cell(4 - r, c)], 1e-9) << r << "," << c;  // z -> -z
      EXPECT_NEAR(x, s[cell(c, r)], 1e-9) << r << "," << c;      // y <-> z
    }
  EXPECT_EQ(peak, s[cell(2, 2)]);           // the most loaded taxel is under the centre
  EXPECT_GT(s[cell(2, 2)], s[cell(2, 3)]);  // and the stress falls off from it
  EXPECT_GT(s[cell(2, 3)], s[cell(2, 4)]);
  EXPECT_GT(s[cell(2, 4)], 0.0);
}

TEST(TactilePadModel, AMomentMovesThePatternByTheCentreOfPressure) {
  TactilePadParams p;
  p.grid_step = 0.0005;  // the pitch (4 mm) is a whole number of integration steps
  TactilePadModel m(p);
  const double fn = 2.0;  // contact radius 6.1 mm: the moved disc stays on the pad
  ASSERT_LT(p.pad.delta * std::pow(fn, p.pad.gamma) + p.pitch, p.half_width);
  const auto rest = volts(m, Wrench::Zero());
  const auto s0 = signal(p, volts(m, normal(fn)), rest);
  Wrench wy = normal(fn);
  wy[5] = fn * p.pitch;  // mz: centre of pressure at y = +pitch, one column to the right
  const auto sy = signal(p, volts(m, wy), rest);
  Wrench wz = normal(fn);
  wz[4] = -fn * p.pitch;  // my: centre of pressure at z = +pitch, one row up
  const auto sz = signal(p, volts(m, wz), rest);
  for (int r = 0; r < 5; ++r)
    for (int c = 1; c < 5; ++c) {
      EXPECT_NEAR(sy[cell(r, c)], s0[cell(r, c - 1)], 1e-9) << r << "," << c;
      EXPECT_NEAR(sz[cell(c - 1, r)], s0[cell(c, r)], 1e-9) << c - 1 << "," << r;
    }
  EXPECT_GT(sy[cell(2, 3)], sy[cell(2, 1)]);  // the side the moment pushes into reads more
}

TEST(TactilePadModel, TheTwistTermIsOddAndTheSameAtOneRadius) {
  TactilePadParams p;
  TactilePadModel m(p);
  const auto rest = volts(m, Wrench::Zero());
  const auto s0 = signal(p, volts(m, normal(3.0)), rest);
  Wrench plus = normal(3.0), minus = normal(3.0);
  plus[3] = 0.01;
  minus[3] = -0.01;
  const auto sp = signal(p, volts(m, plus), rest);
  const auto sm = signal(p, volts(m, minus), rest);
  double change = 0.0;
  for (int j = 0; j < kN; ++j) {
    EXPECT_NEAR(sp[j] - s0[j], -(sm[j] - s0[j]), 1e-9) << j;
    change = std::max(change, std::abs(sp[j] - s0[j]));
  }
  EXPECT_EQ(sp[cell(2, 2)], s0[cell(2, 2)]);  // no twist displacement at the centre
  // A twist turns the surface about the centre and each taxel senses along a direction fixed
  // to its radius, so taxels at one radius read the same: the four at one pitch, and the four
  // at sqrt(2) pitch.
  for (const auto& ring : {std::array<int, 4>{cell(2, 3), cell(1, 2), cell(2, 1), cell(3, 2)},
                           std::array<int, 4>{cell(1, 1), cell(1, 3), cell(3, 1), cell(3, 3)}})
    for (int j : ring) EXPECT_NEAR(sp[j] - s0[j], sp[ring[0]] - s0[ring[0]], 1e-9) << j;
  EXPECT_GT(change, 1e-3);  // the twist is seen [V]
}
