#include "qcon/net.hpp"

#include "qcon/error.hpp"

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

void squash(Activation a, double slope, Eigen::VectorXd& v) {
  switch (a) {
    case Activation::lin: v = (1.0 + (-v.array()).exp()).inverse() - 0.5; break;
    case Activation::logistic: v = (1.0 + (-slope * v.array()).exp()).inverse(); break;
    case Activation::symmetric: v = (0.5 * v.array()).tanh(); break;
    case Activation::tanh: v = v.array().tanh(); break;
    case Activation::linear: break;
  }
}

// multiplies v element-wise by f'(y) for outputs y
void times_derivative(Activation a, double slope, const Eigen::VectorXd& y, Eigen::VectorXd& v) {
  switch (a) {
    case Activation::lin: v.array() *= (0.5 + y.array()) * (0.5 - y.array()); break;
    case Activation::logistic: v.array() *= slope * y.array() * (1.0 - y.array()); break;
    case Activation::symmetric: v.array() *= 0.5 * (1.0 - y.array().square()); break;
    case Activation::tanh: v.array() *= 1.0 - y.array().square(); break;
    case Activation::linear: break;
  }
}

}  // namespace

const Eigen::VectorXd& forward(const NetShape& shape, const NetParams& params,
                               const Eigen::Ref<const Eigen::VectorXd>& input, NetScratch& scratch) {
  if (input.size() != shape.inputs()) {
    throw Error("net forward: expected " + std::to_string(shape.inputs()) + " inputs, got " +
                std::to_string(input.size()));
  }
  scratch.outputs[0] = input;
  for (std::size_t l = 0; l < params.weights.size(); ++l) {
    Eigen::VectorXd& out = scratch.outputs[l + 1];
    out = params.biases[l];
    out.noalias() += params.weights[l] * scratch.outputs[l];
    squash(shape.activation_of(static_cast<int>(l)), shape.slope, out);
  }
  return scratch.outputs.back();
}

void backpropagate(const NetShape& shape, const NetParams& params, const Eigen::Ref<const Eigen::VectorXd>& output_error,
                   NetScratch& scratch) {
  const std::size_t last = params.weights.size() - 1;
  scratch.deltas[last] = output_error;
  times_derivative(shape.output, shape.slope, scratch.outputs[last + 1], scratch.deltas[last]);
  for (std::size_t l = last; l-- > 0;) {
    scratch.deltas[l].noalias() = params.weights[l + 1].transpose() * scratch.deltas[l + 1];
    times_derivative(shape.hidden, shape.slope, scratch.outputs[l + 1], scratch.deltas[l]);
  }
}

void apply_update(const NetShape&, NetParams& params, const NetScratch& scratch, double eta) {
  for (std::size_t l = 0; l < params.weights.size(); ++l) {
    // column by column: a scaled vector added in place, no temporary outer product
    const Eigen::VectorXd& o = scratch.outputs[l];
    for (Eigen::Index c = 0; c < o.size(); ++c) params.weights[l].col(c) += (eta * o[c]) * scratch.deltas[l];
    params.biases[l] += eta * scratch.deltas[l];
  }
}

void accumulate_descent(const NetShape&, const NetScratch& scratch, NetParams& direction) {
  for (std::size_t l = 0; l < direction.weights.size(); ++l) {
    const Eigen::VectorXd& o = scratch.outputs[l];
    for (Eigen::Index c = 0; c < o.size(); ++c) direction.weights[l].col(c) += o[c] * scratch.deltas[l];
    direction.biases[l] += scratch.deltas[l];
  }
}

double train_sample(const NetShape& shape, NetParams& params, const Eigen::Ref<const Eigen::VectorXd>& input,
                    int output_index, double target, double eta, NetScratch& scratch) {
  const double before = forward(shape, params, input, scratch)[output_index];
  scratch.error.setZero();
  scratch.error[output_index] = target - before;
  backpropagate(shape, params, scratch.error, scratch);
  apply_update(shape, params, scratch, eta);
  return before;
}

}  // namespace qcon
