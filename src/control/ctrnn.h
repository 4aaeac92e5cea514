// Continuous-time recurrent neural network (thesis eq. 3.2 / 4.1).
//
// Sensor readings feed the hidden layer directly (no input neurons of their own); the hidden
// layer is fully recurrent, self-connections included; outputs are sigmoids of the hidden
// activations. One Step() per 0.1 s control step, Euler step 0.2, states start at 0:
//   H_i += 0.2 / tau_i * (-H_i + sum_j w_in[i][j] I_j + sum_k w_hh[i][k] Z(H_k + b_k))
//   o_m  = Z(sum_k w_ho[m][k] Z(H_k + b_k) + b_o[m]),   Z(x) = 1 / (1 + e^-x)
// All terms of the update use the old states; the outputs use the new ones.
//
// Genome layout (every gene in [-10, 10]), in this order:
//   [in*hid  input->hidden,  index i*in + j  = input j  -> hidden i]
//   [hid*hid hidden->hidden, index i*hid + k = hidden k -> hidden i]
//   [hid     hidden biases b_k]
//   [hid     time-constant genes g: tau = 10^(-1 + 2.5 (g + 10) / 20), 0.1 .. 31.6]
//   [hid*out hidden->output, index m*hid + k = hidden k -> output m]
//   [out     output biases b_o]
//   [extra   genes the task reads itself, e.g. genome-encoded sensor limits]
#pragma once

#include <span>
#include <string>
#include <vector>

namespace swarmsense {

// Sizes of a network and its genome.
struct CtrnnLayout {
  int inputs = 0;
  int hidden = 0;
  int outputs = 0;
  int extra_genes = 0;

  // Number of genes the network itself uses.
  int NetworkGenes() const;
  // Number of genes in the whole genome (network + extra).
  int GenomeLength() const;
};

// Behaviour switches taken from the original code (off = the thesis' equations).
struct CtrnnOptions {
  double euler_step = 0.2;           // integration step of the hidden layer
  bool output_accumulation = false;  // jbot_compat.output_accumulation: o_m(t-1) fed back, w 1
};

// Time constant of a gene g in [-10, 10].
double TauFromGene(double gene);
// Logistic sigmoid Z(x).
double Sigmoid(double x);

// A network decoded from a genome, with its state. Copyable; Reset() before each trial.
class Ctrnn {
 public:
  Ctrnn() = default;
  // Decodes `genome` (size >= layout.NetworkGenes()); aborts on a short genome.
  Ctrnn(const CtrnnLayout& layout, const CtrnnOptions& options, std::span<const double> genome);

  // States and outputs back to 0.
  void Reset();
  // One control step: `inputs` has layout.inputs values in [0, 1]; returns the outputs.
  std::span<const double> Step(std::span<const double> inputs);

  std::span<const double> hidden_states() const { return state_; }
  std::span<const double> outputs() const { return output_; }
  const CtrnnLayout& layout() const { return layout_; }

 private:
  CtrnnLayout layout_;
  CtrnnOptions options_;
  std::vector<double> w_in_, w_hh_, bias_, tau_, w_ho_, bias_out_;  // decoded genes
  // w_in_ and w_hh_ transposed, [j][i] = input or hidden j -> hidden i: Step walks two
  // neurons' sums down these columns at once, each in the genome's order (the same bits)
  std::vector<double> w_in_by_input_, w_hh_by_source_;
  std::vector<double> state_, activation_, delta_, output_;  // per-trial state
  bool activation_valid_ = false;  // activation_ = Z(state_ + bias_) already
};

}  // namespace swarmsense

namespace swarmsense {

// A role for every gene of `layout`, e.g. "w_in h0<-prey0", "tau h2", "bias out:range",
// followed by `extra_roles` for the extra genes.
std::vector<std::string> CtrnnGeneRoles(const CtrnnLayout& layout,
                                        const std::vector<std::string>& input_names,
                                        const std::vector<std::string>& output_names,
                                        const std::vector<std::string>& extra_roles);

}  // namespace swarmsense
