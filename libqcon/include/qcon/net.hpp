#pragma once
/// @file net.hpp  Fully connected feed-forward nets trained by online backprop (the thesis's Algorithm 1).
///
/// The shape is the model, the weights are state, and the forward caches live in a separate scratch object, so
/// weights never carry per-call data and forward/backward never allocate.

#include <qcon/activation.hpp>
#include <qcon/random.hpp>

#include <Eigen/Core>
#include <vector>

namespace qcon {

/// The immutable shape of a net: layer sizes (inputs, hidden..., outputs) and the units' activations.
struct NetShape {
  std::vector<int> sizes{6, 10, 1};        ///< units per layer, inputs first; at least two layers
  Activation hidden = Activation::lin;     ///< activation of every hidden unit
  Activation output = Activation::linear;  ///< activation of the output units
  double slope = 1.0;                      ///< slope c of the logistic activation (ignored by the others)

  /// Throws qcon::Error naming the first invalid field.
  void validate() const;
  /// Number of inputs.
  int inputs() const { return sizes.front(); }
  /// Number of outputs.
  int outputs() const { return sizes.back(); }
  /// Number of weight layers (sizes.size() - 1).
  int layers() const { return static_cast<int>(sizes.size()) - 1; }
  /// Activation of the units of weight layer l (0-based; the last is the output layer).
  Activation activation_of(int l) const { return l == layers() - 1 ? output : hidden; }
};

/// A net's trainable state: weights[l] is sizes[l+1] x sizes[l], biases[l] has sizes[l+1] entries.
struct NetParams {
  std::vector<Eigen::MatrixXd> weights;  ///< weight matrices, one per layer (rows: units, columns: inputs)
  std::vector<Eigen::VectorXd> biases;   ///< bias of each unit, one vector per layer
};

/// Equal sizes and every weight bit for bit.
bool operator==(const NetParams& a, const NetParams& b);

/// Per-call buffers of one forward and backward pass: unit outputs and deltas of every layer.
class NetScratch {
public:
  /// Allocates the buffers for shape (the only allocation; forward and backward reuse them).
  explicit NetScratch(const NetShape& shape);
  std::vector<Eigen::VectorXd> outputs;  ///< outputs[0] = the input, outputs[l+1] = layer l's unit outputs
  std::vector<Eigen::VectorXd> deltas;   ///< deltas[l] = dE/d(net input) of layer l's units, negated
  Eigen::VectorXd error;                 ///< output error buffer used by train_sample
};

/// Parameters of shape with every weight and bias drawn uniformly from [-range, range].
NetParams random_params(const NetShape& shape, double range, Rng& rng);

/// Zero parameters of the given shape (for gradient accumulation).
NetParams zero_params(const NetShape& shape);

/// Forward pass; returns the output layer (a view into scratch, valid until the next call).
const Eigen::VectorXd& forward(const NetShape& shape, const NetParams& params,
                               const Eigen::Ref<const Eigen::VectorXd>& input, NetScratch& scratch);

/// Backward pass after forward: output_error is target - output per output unit (0 for units not trained);
/// fills scratch.deltas with delta = f'(o) * error at the output and f'(o) * sum(w * delta) below.
void backpropagate(const NetShape& shape, const NetParams& params,
                   const Eigen::Ref<const Eigen::VectorXd>& output_error, NetScratch& scratch);

/// The update of Algorithm 1 after backpropagate: w <- w + eta * delta * o for every weight, b <- b + eta * delta.
void apply_update(const NetShape& shape, NetParams& params, const NetScratch& scratch, double eta);

/// Adds the descent direction -dE/dparams of E = 1/2 sum(error^2) (delta * o per weight) into direction, after
/// backpropagate; used to check gradients and to batch updates.
void accumulate_descent(const NetShape& shape, const NetScratch& scratch, NetParams& direction);

/// One online training step of output unit output_index towards target (the other outputs get no error):
/// forward, backpropagate, apply_update. Returns that output's value before the update.
double train_sample(const NetShape& shape, NetParams& params, const Eigen::Ref<const Eigen::VectorXd>& input,
                    int output_index, double target, double eta, NetScratch& scratch);

}  // namespace qcon
