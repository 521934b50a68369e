#include "pivotplan/io/tactile_calibration.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string_view>

#include "pivotplan/common/error.hpp"

namespace pivotplan {

namespace {

struct Record {
  int line = 0;
  std::vector<std::string_view> tok;
};

// Split text into records (non-blank, non-comment lines) of whitespace-separated tokens.
std::vector<Record> records(const char* text, std::size_t size) {
  std::vector<Record> out;
  std::size_t i = 0;
  int line = 0;
  while (i < size) {
    ++line;
    std::size_t e = i;
    while (e < size && text[e] != '\n') ++e;
    Record r;
    r.line = line;
    std::size_t j = i;
    while (j < e) {
      while (j < e && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r')) ++j;
      std::size_t k = j;
      while (k < e && text[k] != ' ' && text[k] != '\t' && text[k] != '\r') ++k;
      if (k > j) r.tok.emplace_back(text + j, k - j);
      j = k;
    }
    if (!r.tok.empty() && r.tok[0][0] != '#') out.push_back(std::move(r));
    i = e + 1;
  }
  return out;
}

}  // namespace

// Sequential reader of the records; every check names the line.
struct CalibrationParser {
  std::vector<Record> recs;
  std::size_t next = 0;
  CalibrationError err;

  bool fail(int line, std::string msg) {
    err.line = line;
    err.message = std::move(msg);
    return false;
  }
  int lastLine() const { return recs.empty() ? 0 : recs.back().line; }

  // The next record, which must start with `key` and have exactly n values after it (n < 0:
  // any number).
  const Record* expect(const char* key, int n) {
    if (next >= recs.size()) {
      fail(lastLine(), std::string("unexpected end of file, expected '") + key + "'");
      return nullptr;
    }
    const Record& r = recs[next++];
    if (r.tok[0] != key) {
      fail(r.line, std::string("expected '") + key + "', got '" + std::string(r.tok[0]) + "'");
      return nullptr;
    }
    if (n >= 0 && static_cast<int>(r.tok.size()) - 1 != n) {
      fail(r.line, std::string("'") + key + "' needs " + std::to_string(n) + " values, got " +
                       std::to_string(r.tok.size() - 1));
      return nullptr;
    }
    return &r;
  }

  bool number(const Record& r, std::size_t i, double* v) {
    const std::string_view t = r.tok[i];
    const auto res = std::from_chars(t.data(), t.data() + t.size(), *v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(*v))
      return fail(r.line, "value " + std::to_string(i) + " ('" + std::string(t.substr(0, 32)) +
                              "') is not a finite number");
    return true;
  }

  bool integer(const Record& r, std::size_t i, int lo, int hi, int* v) {
    const std::string_view t = r.tok[i];
    const auto res = std::from_chars(t.data(), t.data() + t.size(), *v);
    if (res.ec != std::errc() || res.ptr != t.data() + t.size() || *v < lo || *v > hi)
      return fail(r.line, "value " + std::to_string(i) + " ('" + std::string(t.substr(0, 32)) +
                              "') must be an integer in " + std::to_string(lo) + ".." +
                              std::to_string(hi));
    return true;
  }

  template <class Vec>
  bool vector(const char* key, Vec* out) {
    const Record* r = expect(key, static_cast<int>(out->size()));
    if (!r) return false;
    for (int i = 0; i < out->size(); ++i)
      if (!number(*r, i + 1, &(*out)[i])) return false;
    return true;
  }

  bool header(TactileCalibration& c, int* layers) {
    const Record* r = expect("pivotplan-tactile-calibration", 1);
    if (!r) return false;
    if (r->tok[1] != "1")
      return fail(r->line,
                  "unsupported format version '" + std::string(r->tok[1].substr(0, 16)) + "' (1)");
    if (!(r = expect("model", 1))) return false;
    const std::string_view m = r->tok[1];
    if (m == "linear")
      c.kind_ = CalibrationKind::Linear;
    else if (m == "quadratic")
      c.kind_ = CalibrationKind::Quadratic;
    else if (m == "mlp")
      c.kind_ = CalibrationKind::Mlp;
    else
      return fail(r->line, "model must be linear, quadratic or mlp");
    if (!vector("input_offset", &c.in_offset_) || !vector("input_scale", &c.in_scale_) ||
        !vector("output_offset", &c.out_offset_) || !vector("output_scale", &c.out_scale_))
      return false;
    if (!(r = expect("layers", 1))) return false;
    const bool mlp = c.kind_ == CalibrationKind::Mlp;
    return integer(*r, 1, mlp ? 2 : 1, mlp ? TactileCalibration::kMaxLayers : 1, layers);
  }

  bool layer(CalibrationLayer* L, int inputs, bool last, bool mlp) {
    const Record* r = expect("layer", 3);
    if (!r) return false;
    int in = 0, out = 0;
    if (!integer(*r, 1, inputs, inputs, &in)) return false;
    const int lo = last ? 6 : 1, hi = last ? 6 : TactileCalibration::kMaxWidth;
    if (!integer(*r, 2, lo, hi, &out)) return false;
    const std::string_view a = r->tok[3];
    if (a == "linear")
      L->act = Activation::Linear;
    else if (a == "tanh" && mlp && !last)
      L->act = Activation::Tanh;
    else if (a == "relu" && mlp && !last)
      L->act = Activation::Relu;
    else
      return fail(r->line, last || !mlp ? "this layer's activation must be linear"
                                        : "activation must be linear, tanh or relu");
    L->W.resize(out, in);
    L->b.resize(out);
    for (int o = 0; o < out; ++o) {
      const Record* row = expect("row", in + 1);
      if (!row) return false;
      for (int i = 0; i < in; ++i)
        if (!number(*row, i + 1, &L->W(o, i))) return false;
      if (!number(*row, in + 1, &L->b[o])) return false;
    }
    return true;
  }

  bool run(TactileCalibration& c) {
    int nl = 0;
    if (!header(c, &nl)) return false;
    int inputs = c.kind_ == CalibrationKind::Quadratic ? TactileCalibration::kQuadraticFeatures
                                                       : tactile::kTaxels;
    for (int l = 0; l < nl; ++l) {
      c.layers_.emplace_back();
      if (!layer(&c.layers_.back(), inputs, l + 1 == nl, c.kind_ == CalibrationKind::Mlp))
        return false;
      inputs = static_cast<int>(c.layers_.back().W.rows());
    }
    if (!expect("end", 0)) return false;
    if (next != recs.size()) return fail(recs[next].line, "unexpected record after 'end'");
    return true;
  }
};

IoStatus TactileCalibration::parse(const char* text, std::size_t size, CalibrationError* error) {
  CalibrationParser p;
  p.recs = records(text ? text : "", text ? size : 0);
  TactileCalibration c;
  if (!p.run(c)) {
    if (error) *error = p.err;
    return IoStatus::InvalidArgument;
  }
  c.a_.assign(kQuadraticFeatures, 0.0);
  c.b_.assign(kQuadraticFeatures, 0.0);
  *this = std::move(c);
  return IoStatus::Ok;
}

IoStatus TactileCalibration::load(const std::string& path, CalibrationError* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    if (error) *error = {0, "cannot open the file"};
    return IoStatus::OpenFailed;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  return parse(text.data(), text.size(), error);
}

TactileCalibration TactileCalibration::fromFile(const std::string& path) {
  TactileCalibration c;
  CalibrationError e;
  if (c.load(path, &e) != IoStatus::Ok)
    throw InputError(path + ":" + std::to_string(e.line) + ": " + e.message);
  return c;
}

TactileCalibration TactileCalibration::fromText(const std::string& text, const std::string& where) {
  TactileCalibration c;
  CalibrationError e;
  if (c.parse(text.data(), text.size(), &e) != IoStatus::Ok)
    throw InputError(where + ":" + std::to_string(e.line) + ": " + e.message);
  return c;
}

IoStatus TactileCalibration::evaluate(const double* volts, Wrench* wrench) const noexcept {
  if (!loaded() || !volts || !wrench) return IoStatus::InvalidArgument;
  double* x = a_.data();
  double* y = b_.data();
  int n = tactile::kTaxels;
  bool finite = true;
  for (int i = 0; i < n; ++i) {
    x[i] = (volts[i] - in_offset_[i]) * in_scale_[i];
    finite = finite && std::isfinite(x[i]);  // a relu would turn NaN into 0
  }
  if (!finite) {
    wrench->setZero();
    return IoStatus::DeviceError;
  }
  if (kind_ == CalibrationKind::Quadratic) {
    int k = n;
    for (int i = 0; i < tactile::kTaxels; ++i)
      for (int j = i; j < tactile::kTaxels; ++j) x[k++] = x[i] * x[j];
    n = k;
  }
  for (const CalibrationLayer& L : layers_) {
    const int m = static_cast<int>(L.W.rows());
    for (int o = 0; o < m; ++o) {
      const double* w = L.W.data() + static_cast<std::ptrdiff_t>(o) * n;
      // Four partial sums: independent add chains (and SIMD) instead of one serial chain.
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
      int i = 0;
      for (; i + 4 <= n; i += 4) {
        s0 += w[i] * x[i];
        s1 += w[i + 1] * x[i + 1];
        s2 += w[i + 2] * x[i + 2];
        s3 += w[i + 3] * x[i + 3];
      }
      double s = L.b[o] + ((s0 + s1) + (s2 + s3));
      for (; i < n; ++i) s += w[i] * x[i];
      finite = finite && std::isfinite(s);  // before the activation: tanh and relu hide it
      if (L.act == Activation::Tanh)
        s = std::tanh(s);
      else if (L.act == Activation::Relu)
        s = s > 0.0 ? s : 0.0;
      y[o] = s;
    }
    double* t = x;
    x = y;
    y = t;
    n = m;
  }
  for (int i = 0; i < 6; ++i) {
    (*wrench)[i] = x[i] * out_scale_[i] + out_offset_[i];
    finite = finite && std::isfinite((*wrench)[i]);
  }
  if (!finite) {
    wrench->setZero();
    return IoStatus::DeviceError;
  }
  return IoStatus::Ok;
}

Eigen::MatrixXd TactileCalibration::evaluateRows(const Eigen::MatrixXd& volts) const {
  if (!loaded()) throw InputError("TactileCalibration.evaluate_rows: no calibration loaded");
  if (volts.cols() != tactile::kTaxels)
    throw InputError("TactileCalibration.evaluate_rows: volts must have 25 columns, got " +
                     std::to_string(volts.cols()));
  Eigen::MatrixXd out(volts.rows(), 6);
  double v[tactile::kTaxels];
  Wrench w;
  for (Eigen::Index r = 0; r < volts.rows(); ++r) {
    for (int i = 0; i < tactile::kTaxels; ++i) v[i] = volts(r, i);
    if (evaluate(v, &w) == IoStatus::Ok)
      out.row(r) = w.transpose();
    else
      out.row(r).setConstant(std::nan(""));
  }
  return out;
}

const char* toString(CalibrationKind kind) noexcept {
  switch (kind) {
    case CalibrationKind::Linear: return "linear";
    case CalibrationKind::Quadratic: return "quadratic";
    case CalibrationKind::Mlp: return "mlp";
  }
  return "?";
}

}  // namespace pivotplan
