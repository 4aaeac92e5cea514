#include "src/control/ctrnn.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace swarmsense {

int CtrnnLayout::NetworkGenes() const {
  return inputs * hidden + hidden * hidden + 2 * hidden + hidden * outputs + outputs;
}

int CtrnnLayout::GenomeLength() const { return NetworkGenes() + extra_genes; }

double TauFromGene(double gene) { return std::pow(10.0, -1.0 + 2.5 * (gene + 10.0) / 20.0); }

double Sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

namespace {

// `rows` x `cols` row-major `w` as `cols` x `rows`.
std::vector<double> Transposed(const std::vector<double>& w, int rows, int cols) {
  std::vector<double> t(w.size());
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) t[c * rows + r] = w[r * cols + c];
  return t;
}

// sums[l] += w[j * stride + l] * x[j] for j = 0 .. rows-1 in that order, l = 0, 1.
inline void AddColumnPair(const double* w, const double* x, int rows, int stride, double sums[2]) {
  double s0 = sums[0], s1 = sums[1];
  for (int j = 0; j < rows; ++j) {
    const double xj = x[j];
    s0 += w[j * stride] * xj;
    s1 += w[j * stride + 1] * xj;
  }
  sums[0] = s0;
  sums[1] = s1;
}

}  // namespace

Ctrnn::Ctrnn(const CtrnnLayout& layout, const CtrnnOptions& options, std::span<const double> genome)
    : layout_(layout), options_(options) {
  if (static_cast<int>(genome.size()) < layout.NetworkGenes()) {
    std::fprintf(stderr, "Ctrnn: genome has %zu genes, the network needs %d\n", genome.size(),
                 layout.NetworkGenes());
    std::abort();
  }
  // slice the genome in the documented order
  const int in = layout.inputs, hid = layout.hidden, out = layout.outputs;
  auto take = [&genome, pos = size_t{0}](size_t n) mutable {
    std::vector<double> part(genome.begin() + pos, genome.begin() + pos + n);
    pos += n;
    return part;
  };
  w_in_ = take(in * hid);
  w_hh_ = take(hid * hid);
  bias_ = take(hid);
  tau_ = take(hid);
  for (double& t : tau_) t = TauFromGene(t);
  w_ho_ = take(hid * out);
  bias_out_ = take(out);
  w_in_by_input_ = Transposed(w_in_, hid, in);
  w_hh_by_source_ = Transposed(w_hh_, hid, hid);
  // per-trial state
  state_.assign(hid, 0.0);
  activation_.assign(hid, 0.0);
  delta_.assign(hid, 0.0);
  output_.assign(out, 0.0);
}

void Ctrnn::Reset() {
  activation_valid_ = false;
  std::fill(state_.begin(), state_.end(), 0.0);
  std::fill(output_.begin(), output_.end(), 0.0);
}

std::span<const double> Ctrnn::Step(std::span<const double> inputs) {
  const int in = layout_.inputs, hid = layout_.hidden, out = layout_.outputs;
  // activations of the old states (kept from the last step; computed after a reset)
  if (!activation_valid_)
    for (int k = 0; k < hid; ++k) activation_[k] = Sigmoid(state_[k] + bias_[k]);
  // derivative of every hidden state from old states only: -H_i, then the inputs j = 0 ..
  // in-1, then the hidden k = 0 .. hid-1, in that order; two neurons at a time
  int i = 0;
  for (; i + 1 < hid; i += 2) {
    double sums[2] = {-state_[i], -state_[i + 1]};
    AddColumnPair(w_in_by_input_.data() + i, inputs.data(), in, hid, sums);
    AddColumnPair(w_hh_by_source_.data() + i, activation_.data(), hid, hid, sums);
    delta_[i] = sums[0];
    delta_[i + 1] = sums[1];
  }
  if (i < hid) {  // the last of an odd count, alone
    double sum = -state_[i];
    for (int j = 0; j < in; ++j) sum += w_in_[i * in + j] * inputs[j];
    for (int k = 0; k < hid; ++k) sum += w_hh_[i * hid + k] * activation_[k];
    delta_[i] = sum;
  }
  // Euler step, then activations of the new states
  for (int i = 0; i < hid; ++i) state_[i] += options_.euler_step / tau_[i] * delta_[i];
  for (int k = 0; k < hid; ++k) activation_[k] = Sigmoid(state_[k] + bias_[k]);
  activation_valid_ = true;
  // outputs (optionally with the original code's accumulated sum)
  for (int m = 0; m < out; ++m) {
    double sum = options_.output_accumulation ? output_[m] : 0.0;
    for (int k = 0; k < hid; ++k) sum += w_ho_[m * hid + k] * activation_[k];
    output_[m] = Sigmoid(sum + bias_out_[m]);
  }
  return output_;
}

}  // namespace swarmsense

namespace swarmsense {

std::vector<std::string> CtrnnGeneRoles(const CtrnnLayout& layout,
                                        const std::vector<std::string>& input_names,
                                        const std::vector<std::string>& output_names,
                                        const std::vector<std::string>& extra_roles) {
  std::vector<std::string> roles;
  const auto h = [](int i) { return "h" + std::to_string(i); };
  // the same order as the genome layout in the header
  for (int i = 0; i < layout.hidden; ++i)
    for (int j = 0; j < layout.inputs; ++j) roles.push_back("w_in " + h(i) + "<-" + input_names[j]);
  for (int i = 0; i < layout.hidden; ++i)
    for (int k = 0; k < layout.hidden; ++k) roles.push_back("w_hh " + h(i) + "<-" + h(k));
  for (int i = 0; i < layout.hidden; ++i) roles.push_back("bias " + h(i));
  for (int i = 0; i < layout.hidden; ++i) roles.push_back("tau " + h(i));
  for (int m = 0; m < layout.outputs; ++m)
    for (int k = 0; k < layout.hidden; ++k)
      roles.push_back("w_out " + output_names[m] + "<-" + h(k));
  for (int m = 0; m < layout.outputs; ++m) roles.push_back("bias out:" + output_names[m]);
  for (const std::string& role : extra_roles) roles.push_back(role);
  return roles;
}

}  // namespace swarmsense
