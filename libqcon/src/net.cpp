#include "qcon/net.hpp"

#include "pair_math.hpp"
#include "qcon/error.hpp"
#include "wide_kernels.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

namespace qcon {

void NetShape::validate() const {
  if (sizes.size() < 2) throw Error("net shape: needs at least an input and an output layer");
  if (sizes.size() > 16) throw Error("net shape: at most 16 layers");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] < 1 || sizes[i] > 4096) {
      throw Error("net shape: layer " + std::to_string(i) + " has " + std::to_string(sizes[i]) +
                  " units; expected 1 to 4096");
    }
  }
  if (!std::isfinite(slope) || slope <= 0.0) throw Error("net shape: the logistic slope must be greater than zero");
}

bool operator==(const NetParams& a, const NetParams& b) {
  if (a.weights.size() != b.weights.size() || a.biases.size() != b.biases.size()) return false;
  for (std::size_t l = 0; l < a.weights.size(); ++l) {
    const auto& wa = a.weights[l];
    const auto& wb = b.weights[l];
    if (wa.rows() != wb.rows() || wa.cols() != wb.cols() || a.biases[l].size() != b.biases[l].size()) return false;
    for (Eigen::Index i = 0; i < wa.size(); ++i) {
      if (std::bit_cast<std::uint64_t>(wa.data()[i]) != std::bit_cast<std::uint64_t>(wb.data()[i])) return false;
    }
    for (Eigen::Index i = 0; i < a.biases[l].size(); ++i) {
      if (std::bit_cast<std::uint64_t>(a.biases[l][i]) != std::bit_cast<std::uint64_t>(b.biases[l][i])) return false;
    }
  }
  return true;
}

NetScratch::NetScratch(const NetShape& shape) {
  shape.validate();
  for (int size : shape.sizes) outputs.emplace_back(Eigen::VectorXd::Zero(size));
  for (std::size_t l = 1; l < shape.sizes.size(); ++l) deltas.emplace_back(Eigen::VectorXd::Zero(shape.sizes[l]));
  error = Eigen::VectorXd::Zero(shape.outputs());
}

NetParams zero_params(const NetShape& shape) {
  shape.validate();
  NetParams p;
  for (int l = 0; l < shape.layers(); ++l) {
    const auto i = static_cast<std::size_t>(l);
    p.weights.emplace_back(Eigen::MatrixXd::Zero(shape.sizes[i + 1], shape.sizes[i]));
    p.biases.emplace_back(Eigen::VectorXd::Zero(shape.sizes[i + 1]));
  }
  return p;
}

NetParams random_params(const NetShape& shape, double range, Rng& rng) {
  if (!std::isfinite(range) || range < 0.0) throw Error("net weights: the initial range must be >= 0");
  NetParams p = zero_params(shape);
  // row-major draw order over each layer's units, then its biases, so the order never depends on storage
  for (std::size_t l = 0; l < p.weights.size(); ++l) {
    for (Eigen::Index r = 0; r < p.weights[l].rows(); ++r) {
      for (Eigen::Index c = 0; c < p.weights[l].cols(); ++c) p.weights[l](r, c) = rng.uniform(-range, range);
    }
    for (Eigen::Index r = 0; r < p.biases[l].size(); ++r) p.biases[l][r] = rng.uniform(-range, range);
  }
  return p;
}

namespace {

using detail::Bits;
using detail::exp_pair;
using detail::load_pair;
using detail::Pair;
using detail::store_pair;
using detail::wide_kernels;
#if defined(QCON_WIDE_KERNELS)
using detail::load_quad;
using detail::Quad;
using detail::splat;
using detail::store_quad;
using detail::tanh_quad;
#endif

// x <- 1/(1+e^(-c x)) - offset, two at a time (offset 0.5: Lin's f)
void logistic_in_place(double* x, Eigen::Index n, double c, double offset) {
  const Pair one = {1.0, 1.0}, shift = {offset, offset}, minus_c = {-c, -c};
  Eigen::Index i = 0;
  for (; i + 2 <= n; i += 2) store_pair(x + i, one / (one + exp_pair(load_pair(x + i) * minus_c)) - shift);
  if (i < n) x[i] = 1.0 / (1.0 + std::exp(-c * x[i])) - offset;
}

// tanh(c x) of two doubles as sign(x) (1 - e) / (1 + e) with e = e^(-2 c |x|): within 4e-16 of std::tanh, and
// several times faster than libm's tanh, which the default learner's hidden units spent most of their time in
Pair tanh_pair(Pair x, double c) {
  const Bits sign = {static_cast<long long>(0x8000000000000000ull), static_cast<long long>(0x8000000000000000ull)};
  const Pair one = {1.0, 1.0}, minus_2c = {-2.0 * c, -2.0 * c};
  const Bits bits = std::bit_cast<Bits>(x);
  const Pair e = exp_pair(std::bit_cast<Pair>(bits & ~sign) * minus_2c);
  return std::bit_cast<Pair>(std::bit_cast<Bits>((one - e) / (one + e)) | (bits & sign));
}

// x <- tanh(c x) from unit first on, two at a time; an odd last unit goes through the same pair arithmetic
void tanh_in_place_pairs(double* x, Eigen::Index n, double c, Eigen::Index first) {
  Eigen::Index i = first;
  for (; i + 2 <= n; i += 2) store_pair(x + i, tanh_pair(load_pair(x + i), c));
  if (i < n) x[i] = tanh_pair(Pair{x[i], 0.0}, c)[0];
}

#if defined(QCON_WIDE_KERNELS)
// tanh_in_place four at a time (wide_kernels.hpp), the last units as the pair loop does them
__attribute__((target("avx2"))) void tanh_in_place_wide(double* x, Eigen::Index n, double c) {
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4) store_quad(x + i, tanh_quad(load_quad(x + i), c));
  // the upper halves cleared before any SSE code runs: a dirty AVX state slows it severalfold
  _mm256_zeroupper();
  tanh_in_place_pairs(x, n, c, i);
}
#endif

// x <- tanh(c x), four or two at a time
void tanh_in_place(double* x, Eigen::Index n, double c) {
#if defined(QCON_WIDE_KERNELS)
  if (wide_kernels()) return tanh_in_place_wide(x, n, c);
#endif
  tanh_in_place_pairs(x, n, c, 0);
}

void squash(Activation a, double slope, Eigen::VectorXd& v) {
  double* x = v.data();
  const Eigen::Index n = v.size();
  switch (a) {
    case Activation::lin: logistic_in_place(x, n, 1.0, 0.5); break;
    case Activation::logistic: logistic_in_place(x, n, slope, 0.0); break;
    case Activation::symmetric: tanh_in_place(x, n, 0.5); break;
    case Activation::tanh: tanh_in_place(x, n, 1.0); break;
    case Activation::linear: break;
  }
}

// multiplies v element-wise by f'(y) for outputs y
void times_derivative(Activation a, double slope, const Eigen::VectorXd& y, Eigen::VectorXd& v) {
  const double* __restrict o = y.data();
  double* __restrict d = v.data();
  const Eigen::Index n = v.size();
  switch (a) {
    case Activation::lin: {
      const Pair half = {0.5, 0.5};
      Eigen::Index i = 0;
      for (; i + 2 <= n; i += 2) {
        const Pair out = load_pair(o + i);
        store_pair(d + i, load_pair(d + i) * ((half + out) * (half - out)));
      }
      for (; i < n; ++i) d[i] *= (0.5 + o[i]) * (0.5 - o[i]);
      break;
    }
    case Activation::logistic:
      for (Eigen::Index i = 0; i < n; ++i) d[i] *= slope * o[i] * (1.0 - o[i]);
      break;
    case Activation::symmetric:
      for (Eigen::Index i = 0; i < n; ++i) d[i] *= 0.5 * (1.0 - o[i] * o[i]);
      break;
    case Activation::tanh:
      for (Eigen::Index i = 0; i < n; ++i) d[i] *= 1.0 - o[i] * o[i];
      break;
    case Activation::linear: break;
  }
}

// out = W in + b for a column-major W of rows x cols, from unit first on; R and C fix the sizes at compile time
// (0: the run-time ones), so the common layers get fully unrolled loops, with the same operations in the same
// order either way
template <Eigen::Index R, Eigen::Index C>
void affine(const double* __restrict w, const double* __restrict b, const double* __restrict in, double* __restrict out,
            Eigen::Index rows_at_run_time, Eigen::Index cols_at_run_time, Eigen::Index first = 0) {
  const Eigen::Index rows = R > 0 ? R : rows_at_run_time, cols = C > 0 ? C : cols_at_run_time;
  // eight, four or two units at a time in register accumulators: independent chains, one broadcast of each input
  // per block, and no store per multiply-add
  Eigen::Index j = first;
  for (; j + 8 <= rows; j += 8) {
    Pair a0 = load_pair(b + j), a1 = load_pair(b + j + 2), a2 = load_pair(b + j + 4), a3 = load_pair(b + j + 6);
    for (Eigen::Index i = 0; i < cols; ++i) {
      const Pair x = {in[i], in[i]};
      const double* c = w + i * rows + j;
      a0 += load_pair(c) * x;
      a1 += load_pair(c + 2) * x;
      a2 += load_pair(c + 4) * x;
      a3 += load_pair(c + 6) * x;
    }
    store_pair(out + j, a0);
    store_pair(out + j + 2, a1);
    store_pair(out + j + 4, a2);
    store_pair(out + j + 6, a3);
  }
  for (; j + 4 <= rows; j += 4) {
    Pair low = load_pair(b + j), high = load_pair(b + j + 2);
    for (Eigen::Index i = 0; i < cols; ++i) {
      const Pair x = {in[i], in[i]};
      const double* c = w + i * rows + j;
      low += load_pair(c) * x;
      high += load_pair(c + 2) * x;
    }
    store_pair(out + j, low);
    store_pair(out + j + 2, high);
  }
  for (; j + 2 <= rows; j += 2) {
    Pair sum = load_pair(b + j);
    for (Eigen::Index i = 0; i < cols; ++i) sum += load_pair(w + i * rows + j) * Pair{in[i], in[i]};
    store_pair(out + j, sum);
  }
  for (; j < rows; ++j) {
    // a lone unit (an output): two partial sums halve its dependency chain
    double even = b[j], odd = 0.0;
    Eigen::Index i = 0;
    for (; i + 2 <= cols; i += 2) {
      even += w[i * rows + j] * in[i];
      odd += w[(i + 1) * rows + j] * in[i + 1];
    }
    if (i < cols) even += w[i * rows + j] * in[i];
    out[j] = even + odd;
  }
}

#if defined(QCON_WIDE_KERNELS)
// affine with eight and four units at a time in AVX registers (wide_kernels.hpp): every unit's sum still starts at
// its bias and adds the inputs' products in input order; two units and a lone one as affine does them
template <Eigen::Index R, Eigen::Index C>
__attribute__((target("avx2"))) void affine_wide(const double* __restrict w, const double* __restrict b,
                                                 const double* __restrict in, double* __restrict out,
                                                 Eigen::Index rows_at_run_time, Eigen::Index cols_at_run_time) {
  const Eigen::Index rows = R > 0 ? R : rows_at_run_time, cols = C > 0 ? C : cols_at_run_time;
  Eigen::Index j = 0;
  for (; j + 8 <= rows; j += 8) {
    Quad low = load_quad(b + j), high = load_quad(b + j + 4);
    for (Eigen::Index i = 0; i < cols; ++i) {
      const Quad x = splat(in[i]);
      const double* c = w + i * rows + j;
      low += load_quad(c) * x;
      high += load_quad(c + 4) * x;
    }
    store_quad(out + j, low);
    store_quad(out + j + 4, high);
  }
  for (; j + 4 <= rows; j += 4) {
    Quad sum = load_quad(b + j);
    for (Eigen::Index i = 0; i < cols; ++i) sum += load_quad(w + i * rows + j) * splat(in[i]);
    store_quad(out + j, sum);
  }
  _mm256_zeroupper();  // as in tanh_in_place_wide; the compiler leaves it out before this tail call
  affine<R, C>(w, b, in, out, rows, cols, j);
}
#endif

template <Eigen::Index R, Eigen::Index C>
struct Affine {
  static void run(Eigen::Index rows, Eigen::Index cols, const double* w, const double* b, const double* in,
                  double* out) {
#if defined(QCON_WIDE_KERNELS)
    if (R != 1 && wide_kernels()) return affine_wide<R, C>(w, b, in, out, rows, cols);
#endif
    affine<R, C>(w, b, in, out, rows, cols);
  }
};

// calls Kernel<R, C>::run for the layer sizes of the nets this project trains (6 inputs; 10, 20 or 40 hidden
// units; one output), Kernel<0, 0>::run, the run-time sizes, for any other
template <template <Eigen::Index, Eigen::Index> class Kernel, class... Args>
void dispatch(Eigen::Index rows, Eigen::Index cols, Args&&... args) {
  if (cols == 6 && rows == 10) return Kernel<10, 6>::run(rows, cols, args...);
  if (cols == 6 && rows == 20) return Kernel<20, 6>::run(rows, cols, args...);
  if (cols == 6 && rows == 40) return Kernel<40, 6>::run(rows, cols, args...);
  if (rows == 1 && cols == 10) return Kernel<1, 10>::run(rows, cols, args...);
  if (rows == 1 && cols == 20) return Kernel<1, 20>::run(rows, cols, args...);
  if (rows == 1 && cols == 40) return Kernel<1, 40>::run(rows, cols, args...);
  Kernel<0, 0>::run(rows, cols, args...);
}

}  // namespace

// the layers are small (tens of units): plain loops over the column-major storage beat Eigen's general
// matrix-vector kernels, whose dispatch costs more than the arithmetic at this size
const Eigen::VectorXd& forward(const NetShape& shape, const NetParams& params,
                               const Eigen::Ref<const Eigen::VectorXd>& input, NetScratch& scratch) {
  if (input.size() != shape.inputs()) {
    throw Error("net forward: expected " + std::to_string(shape.inputs()) + " inputs, got " +
                std::to_string(input.size()));
  }
  double* __restrict first = scratch.outputs[0].data();
  for (Eigen::Index i = 0; i < input.size(); ++i) first[i] = input[i];
  for (std::size_t l = 0; l < params.weights.size(); ++l) {
    const Eigen::MatrixXd& W = params.weights[l];
    dispatch<Affine>(W.rows(), W.cols(), W.data(), params.biases[l].data(), scratch.outputs[l].data(),
                     scratch.outputs[l + 1].data());
    squash(shape.activation_of(static_cast<int>(l)), shape.slope, scratch.outputs[l + 1]);
  }
  return scratch.outputs.back();
}

void backpropagate(const NetShape& shape, const NetParams& params,
                   const Eigen::Ref<const Eigen::VectorXd>& output_error, NetScratch& scratch) {
  const std::size_t last = params.weights.size() - 1;
  double* __restrict top = scratch.deltas[last].data();
  for (Eigen::Index j = 0; j < output_error.size(); ++j) top[j] = output_error[j];
  times_derivative(shape.output, shape.slope, scratch.outputs[last + 1], scratch.deltas[last]);
  for (std::size_t l = last; l-- > 0;) {
    // delta of unit i below = f'(o_i) * sum_j w_ji delta_j: one dot product per column of the layer above
    const Eigen::MatrixXd& W = params.weights[l + 1];
    const Eigen::Index rows = W.rows(), cols = W.cols();
    const double* upper = scratch.deltas[l + 1].data();
    double* lower = scratch.deltas[l].data();
    if (rows == 1) {
      // below a single unit: its weight row scaled by its delta
      const Pair u = {upper[0], upper[0]};
      Eigen::Index i = 0;
      for (; i + 2 <= cols; i += 2) store_pair(lower + i, load_pair(W.data() + i) * u);
      for (; i < cols; ++i) lower[i] = W.data()[i] * upper[0];
      times_derivative(shape.hidden, shape.slope, scratch.outputs[l + 1], scratch.deltas[l]);
      continue;
    }
    for (Eigen::Index i = 0; i < cols; ++i) {
      const double* column = W.data() + i * rows;
      double sum = 0.0;
      for (Eigen::Index j = 0; j < rows; ++j) sum += column[j] * upper[j];
      lower[i] = sum;
    }
    times_derivative(shape.hidden, shape.slope, scratch.outputs[l + 1], scratch.deltas[l]);
  }
}

namespace {

// w_ji += scale * delta_j * o_i for every weight and b_j += scale * delta_j, column by column; R and C as in affine
template <Eigen::Index R, Eigen::Index C>
void add_outer(double* __restrict w, double* __restrict b, const double* __restrict d, const double* __restrict o,
               double scale, Eigen::Index rows_at_run_time, Eigen::Index cols_at_run_time) {
  const Eigen::Index rows = R > 0 ? R : rows_at_run_time, cols = C > 0 ? C : cols_at_run_time;
  if (rows == 1) {
    // a single unit's weights are one contiguous row
    const double f = scale * d[0];
    const Pair ff = {f, f};
    Eigen::Index i = 0;
    for (; i + 2 <= cols; i += 2) store_pair(w + i, load_pair(w + i) + ff * load_pair(o + i));
    for (; i < cols; ++i) w[i] += f * o[i];
    b[0] += f;
    return;
  }
  // two columns at a time share each load of the deltas
  Eigen::Index i = 0;
  for (; i + 2 <= cols; i += 2) {
    const double f0 = scale * o[i], f1 = scale * o[i + 1];
    const Pair g0 = {f0, f0}, g1 = {f1, f1};
    double* __restrict c0 = w + i * rows;
    double* __restrict c1 = c0 + rows;
    Eigen::Index j = 0;
    for (; j + 2 <= rows; j += 2) {
      const Pair dd = load_pair(d + j);
      store_pair(c0 + j, load_pair(c0 + j) + g0 * dd);
      store_pair(c1 + j, load_pair(c1 + j) + g1 * dd);
    }
    for (; j < rows; ++j) {
      c0[j] += f0 * d[j];
      c1[j] += f1 * d[j];
    }
  }
  for (; i < cols; ++i) {
    const double f = scale * o[i];
    const Pair ff = {f, f};
    double* __restrict column = w + i * rows;
    Eigen::Index j = 0;
    for (; j + 2 <= rows; j += 2) store_pair(column + j, load_pair(column + j) + ff * load_pair(d + j));
    for (; j < rows; ++j) column[j] += f * d[j];
  }
  const Pair ss = {scale, scale};
  Eigen::Index j = 0;
  for (; j + 2 <= rows; j += 2) store_pair(b + j, load_pair(b + j) + ss * load_pair(d + j));
  for (; j < rows; ++j) b[j] += scale * d[j];
}

template <Eigen::Index R, Eigen::Index C>
struct AddOuter {
  static void run(Eigen::Index rows, Eigen::Index cols, double* w, double* b, const double* d, const double* o,
                  double scale) {
    add_outer<R, C>(w, b, d, o, scale, rows, cols);
  }
};

void add_outer(Eigen::MatrixXd& W, Eigen::VectorXd& bias, const Eigen::VectorXd& delta, const Eigen::VectorXd& o,
               double scale) {
  dispatch<AddOuter>(W.rows(), W.cols(), W.data(), bias.data(), delta.data(), o.data(), scale);
}

}  // namespace

void apply_update(const NetShape&, NetParams& params, const NetScratch& scratch, double eta) {
  for (std::size_t l = 0; l < params.weights.size(); ++l) {
    add_outer(params.weights[l], params.biases[l], scratch.deltas[l], scratch.outputs[l], eta);
  }
}

void accumulate_descent(const NetShape&, const NetScratch& scratch, NetParams& direction) {
  for (std::size_t l = 0; l < direction.weights.size(); ++l) {
    add_outer(direction.weights[l], direction.biases[l], scratch.deltas[l], scratch.outputs[l], 1.0);
  }
}

double train_sample(const NetShape& shape, NetParams& params, const Eigen::Ref<const Eigen::VectorXd>& input,
                    int output_index, double target, double eta, NetScratch& scratch) {
  const double before = forward(shape, params, input, scratch)[output_index];
  double* error = scratch.error.data();
  for (Eigen::Index j = 0; j < scratch.error.size(); ++j) error[j] = 0.0;
  error[output_index] = target - before;
  backpropagate(shape, params, scratch.error, scratch);
  apply_update(shape, params, scratch, eta);
  return before;
}

}  // namespace qcon
