#include "src/control/ctrnn.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace swarmsense {
namespace {

// The logistic sigmoid written out again, so that expected values do not come from the code
// under test.
double Z(double x) { return 1.0 / (1.0 + std::exp(-x)); }

constexpr double kTol = 1e-12;

// A time-constant gene of -2 gives tau = 10^(-1 + 2.5 * 8 / 20) = 10^0 = 1;
// a gene of 6 gives tau = 10^(-1 + 2.5 * 16 / 20) = 10^1 = 10.
constexpr double kTauOne = -2.0;
constexpr double kTauTen = 6.0;

TEST(CtrnnLayout, GenomeLengthsOfTheThesisNetworks) {
  // 8*3 + 3*3 + 3 + 3 + 3*5 + 5 = 24 + 9 + 6 + 15 + 5 = 59
  EXPECT_EQ((CtrnnLayout{8, 3, 5, 0}.GenomeLength()), 59);
  // 8*6 + 6*6 + 6 + 6 + 6*3 + 3 = 48 + 36 + 12 + 18 + 3 = 117
  EXPECT_EQ((CtrnnLayout{8, 6, 3, 0}.GenomeLength()), 117);
  // 117 + 2 genome-encoded sensor genes
  const CtrnnLayout encoded{8, 6, 3, 2};
  EXPECT_EQ(encoded.GenomeLength(), 119);
  EXPECT_EQ(encoded.NetworkGenes(), 117);
  // 2*2 + 2*2 + 2 + 2 + 2*1 + 1 = 15
  EXPECT_EQ((CtrnnLayout{2, 2, 1, 0}.GenomeLength()), 15);
}

TEST(CtrnnTau, GeneToTimeConstant) {
  // tau = 10^(-1 + 2.5 (g + 10) / 20)
  EXPECT_NEAR(TauFromGene(-10.0), 0.1, kTol);                 // 10^-1
  EXPECT_NEAR(TauFromGene(0.0), 1.7782794100389228, kTol);    // 10^0.25
  EXPECT_NEAR(TauFromGene(10.0), 31.622776601683793, 1e-11);  // 10^1.5
  EXPECT_NEAR(TauFromGene(kTauOne), 1.0, kTol);
  EXPECT_NEAR(TauFromGene(kTauTen), 10.0, kTol);
  // monotonic
  EXPECT_LT(TauFromGene(-1.0), TauFromGene(1.0));
}

TEST(CtrnnSigmoid, Values) {
  EXPECT_DOUBLE_EQ(Sigmoid(0.0), 0.5);
  EXPECT_NEAR(Sigmoid(std::log(3.0)), 0.75, kTol);  // 1 / (1 + 1/3)
  EXPECT_NEAR(Sigmoid(-std::log(3.0)), 0.25, kTol);
}

// The tiny network of the hand computations: 2 inputs, 2 hidden, 1 output (15 genes).
std::vector<double> TinyGenome() {
  return {
      // input->hidden, index i*in + j
      1.0, 2.0,   // 0: h0<-i0, 1: h0<-i1
      -1.0, 4.0,  // 2: h1<-i0, 3: h1<-i1
      // hidden->hidden, index i*hid + k
      0.5, -1.0,  // 4: h0<-h0, 5: h0<-h1
      2.0, 0.0,   // 6: h1<-h0, 7: h1<-h1
      // hidden biases
      0.0, std::log(3.0),  // 8: b0 (Z(0) = 0.5), 9: b1 (Z(ln 3) = 0.75)
      // time-constant genes
      kTauOne, kTauTen,  // 10: tau0 = 1, 11: tau1 = 10
      // hidden->output, index m*hid + k
      1.0, -2.0,  // 12: o0<-h0, 13: o0<-h1
      // output bias
      0.5,  // 14
  };
}

TEST(Ctrnn, TwoStepsMatchHandArithmetic) {
  const std::vector<double> genome = TinyGenome();
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, CtrnnOptions{}, genome);
  const std::vector<double> input = {1.0, 0.5};
  const double b1 = std::log(3.0);

  // Step 1, old states H = (0, 0): activations Z(0 + 0) = 0.5, Z(0 + ln 3) = 0.75.
  //   d0 = -0 + (1*1 + 2*0.5)  + (0.5*0.5 + -1*0.75) = 2 - 0.5 = 1.5
  //   d1 = -0 + (-1*1 + 4*0.5) + (2*0.5 + 0*0.75)    = 1 + 1   = 2
  //   H0 = 0 + 0.2/1  * 1.5 = 0.3
  //   H1 = 0 + 0.2/10 * 2   = 0.04
  //   o  = Z(1*Z(0.3) - 2*Z(0.04 + ln 3) + 0.5)      (new states)
  const double o1 = net.Step(input)[0];
  ASSERT_EQ(net.hidden_states().size(), 2u);
  EXPECT_NEAR(net.hidden_states()[0], 0.3, kTol);
  EXPECT_NEAR(net.hidden_states()[1], 0.04, kTol);
  const double expected_o1 = Z(Z(0.3) - 2.0 * Z(0.04 + b1) + 0.5);
  EXPECT_NEAR(o1, expected_o1, kTol);
  // the same number, with Z(0.3) = 0.574442516811659 and Z(0.04 + ln3) = 1/(1 + e^-0.04/3)
  // = 0.757424...: Z(0.574443 - 1.514848 + 0.5) = Z(-0.440405) = 0.39164...
  EXPECT_NEAR(o1, 0.39164, 1e-4);
  EXPECT_NEAR(net.outputs()[0], o1, 0.0);

  // Step 2, old states H = (0.3, 0.04): a0 = Z(0.3), a1 = Z(0.04 + ln 3).
  //   d0 = -0.3  + (1 + 1) + (0.5*a0 - 1*a1)
  //   d1 = -0.04 + (-1 + 2) + (2*a0 + 0*a1)
  //   H0 = 0.3  + 0.2   * d0
  //   H1 = 0.04 + 0.02  * d1
  const double a0 = Z(0.3), a1 = Z(0.04 + b1);
  const double h0 = 0.3 + 0.2 * (-0.3 + 2.0 + 0.5 * a0 - a1);
  const double h1 = 0.04 + 0.02 * (-0.04 + 1.0 + 2.0 * a0);
  const double o2 = net.Step(input)[0];
  EXPECT_NEAR(net.hidden_states()[0], h0, kTol);
  EXPECT_NEAR(net.hidden_states()[1], h1, kTol);
  EXPECT_NEAR(o2, Z(Z(h0) - 2.0 * Z(h1 + b1) + 0.5), kTol);
  // h0 = 0.3 + 0.2*(1.7 + 0.287221 - 0.757424) = 0.545960, h1 = 0.04 + 0.02*2.108885 = 0.082178
  EXPECT_NEAR(h0, 0.545960, 1e-5);
  EXPECT_NEAR(h1, 0.082178, 1e-5);
}

TEST(Ctrnn, UpdateUsesOldStatesOfAllNeurons) {
  // h1 listens only to h0 (w 2); if the update of h1 used the new H0 = 0.3 instead of the old
  // H0 = 0, its derivative would be -1 + 2 + 2*Z(0.3) = 2.1489 instead of 2.
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, CtrnnOptions{}, TinyGenome());
  net.Step(std::vector<double>{1.0, 0.5});
  EXPECT_NEAR(net.hidden_states()[1], 0.02 * 2.0, kTol);
}

TEST(Ctrnn, EulerStepIsAnOption) {
  CtrnnOptions options;
  EXPECT_EQ(options.euler_step, 0.2);
  EXPECT_FALSE(options.output_accumulation);
  options.euler_step = 0.1;
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, options, TinyGenome());
  net.Step(std::vector<double>{1.0, 0.5});
  EXPECT_NEAR(net.hidden_states()[0], 0.1 * 1.5, kTol);
  EXPECT_NEAR(net.hidden_states()[1], 0.01 * 2.0, kTol);
}

TEST(Ctrnn, ExtraGenesAreIgnoredByTheNetwork) {
  std::vector<double> genome = TinyGenome();
  genome.push_back(7.0);
  genome.push_back(-7.0);
  Ctrnn plain(CtrnnLayout{2, 2, 1, 0}, CtrnnOptions{}, TinyGenome());
  Ctrnn extra(CtrnnLayout{2, 2, 1, 2}, CtrnnOptions{}, genome);
  const std::vector<double> input = {0.3, 0.9};
  for (int t = 0; t < 3; ++t) EXPECT_EQ(plain.Step(input)[0], extra.Step(input)[0]);
}

TEST(Ctrnn, ResetZeroesStateAndRepeatsTheTrial) {
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, CtrnnOptions{}, TinyGenome());
  const std::vector<double> input = {1.0, 0.5};
  // before any step everything is 0
  EXPECT_EQ(net.hidden_states()[0], 0.0);
  EXPECT_EQ(net.outputs()[0], 0.0);
  const double first = net.Step(input)[0];
  const double second = net.Step(input)[0];
  net.Step(input);
  ASSERT_NE(net.hidden_states()[0], 0.0);
  net.Reset();
  EXPECT_EQ(net.hidden_states()[0], 0.0);
  EXPECT_EQ(net.hidden_states()[1], 0.0);
  EXPECT_EQ(net.outputs()[0], 0.0);
  EXPECT_EQ(net.Step(input)[0], first);
  EXPECT_EQ(net.Step(input)[0], second);
}

TEST(Ctrnn, ResetAlsoClearsTheAccumulatedOutput) {
  CtrnnOptions options;
  options.output_accumulation = true;
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, options, TinyGenome());
  const std::vector<double> input = {1.0, 0.5};
  const double first = net.Step(input)[0];
  net.Step(input);
  net.Reset();
  EXPECT_EQ(net.outputs()[0], 0.0);
  EXPECT_EQ(net.Step(input)[0], first);
}

TEST(Ctrnn, OutputAccumulationFeedsThePreviousOutputBack) {
  CtrnnOptions options;
  options.output_accumulation = true;
  Ctrnn net(CtrnnLayout{2, 2, 1, 0}, options, TinyGenome());
  const std::vector<double> input = {1.0, 0.5};
  const double b1 = std::log(3.0);
  // Step 1: the previous output is 0, so o1 is the same as without the option.
  const double o1 = net.Step(input)[0];
  const double expected_o1 = Z(Z(0.3) - 2.0 * Z(0.04 + b1) + 0.5);
  EXPECT_NEAR(o1, expected_o1, kTol);
  // Step 2: the hidden states are unchanged by the option (h0, h1 as in the test above), and
  //   o2 = Z(1 * o1 + Z(h0) - 2*Z(h1 + ln 3) + 0.5)
  const double a0 = Z(0.3), a1 = Z(0.04 + b1);
  const double h0 = 0.3 + 0.2 * (-0.3 + 2.0 + 0.5 * a0 - a1);
  const double h1 = 0.04 + 0.02 * (-0.04 + 1.0 + 2.0 * a0);
  const double o2 = net.Step(input)[0];
  EXPECT_NEAR(net.hidden_states()[0], h0, kTol);
  EXPECT_NEAR(net.hidden_states()[1], h1, kTol);
  EXPECT_NEAR(o2, Z(expected_o1 + Z(h0) - 2.0 * Z(h1 + b1) + 0.5), kTol);
  // and it differs from the thesis network's second output
  Ctrnn plain(CtrnnLayout{2, 2, 1, 0}, CtrnnOptions{}, TinyGenome());
  plain.Step(input);
  EXPECT_GT(std::fabs(plain.Step(input)[0] - o2), 0.05);
}

TEST(Ctrnn, OutputAccumulationWithZeroWeightsIteratesTheSigmoid) {
  // All weights and biases 0: the hidden sum is 0, so o_t = Z(o_{t-1}):
  //   o1 = Z(0) = 0.5, o2 = Z(0.5) = 0.6224593312018546, o3 = Z(0.6224593312018546)
  std::vector<double> genome(CtrnnLayout{1, 1, 1, 0}.GenomeLength(), 0.0);
  CtrnnOptions options;
  options.output_accumulation = true;
  Ctrnn net(CtrnnLayout{1, 1, 1, 0}, options, genome);
  const std::vector<double> input = {0.0};
  EXPECT_NEAR(net.Step(input)[0], 0.5, kTol);
  EXPECT_NEAR(net.Step(input)[0], 0.6224593312018546, kTol);
  EXPECT_NEAR(net.Step(input)[0], Z(0.6224593312018546), kTol);
}

// Layout probe: 3 inputs, 2 hidden, 2 outputs (in != hid != out, so row/column mix-ups show).
constexpr int kIn = 3, kHid = 2, kOut = 2;
const CtrnnLayout kProbe{kIn, kHid, kOut, 0};
// offsets of the blocks: 6 w_in, 4 w_hh, 2 biases, 2 taus, 4 w_ho, 2 output biases = 20
constexpr int kWin = 0, kWhh = 6, kBias = 10, kTau = 12, kWho = 14, kBout = 18;

std::vector<double> ProbeBase() {
  std::vector<double> genome(20, 0.0);
  genome[kTau + 0] = kTauOne;
  genome[kTau + 1] = kTauOne;
  return genome;
}

TEST(CtrnnGenomeLayout, ProbeSizes) {
  EXPECT_EQ(kProbe.GenomeLength(), 20);
  EXPECT_EQ(kBout + kOut, 20);
}

TEST(CtrnnGenomeLayout, InputToHiddenIsRowPerHiddenNeuron) {
  const std::vector<double> input = {0.1, 0.2, 0.4};
  for (int i = 0; i < kHid; ++i) {
    for (int j = 0; j < kIn; ++j) {
      std::vector<double> genome = ProbeBase();
      genome[kWin + i * kIn + j] = 1.0;
      Ctrnn net(kProbe, CtrnnOptions{}, genome);
      net.Step(input);
      // only hidden i moves: H_i = 0.2/1 * (1 * I_j)
      for (int n = 0; n < kHid; ++n)
        EXPECT_NEAR(net.hidden_states()[n], n == i ? 0.2 * input[j] : 0.0, kTol)
            << "gene " << i * kIn + j << " neuron " << n;
    }
  }
}

TEST(CtrnnGenomeLayout, HiddenToHiddenIsRowPerTargetNeuron) {
  // biases 0 and ln 3 make the two source activations differ: Z = 0.5 and 0.75
  const std::vector<double> input = {0.0, 0.0, 0.0};
  const double activation[kHid] = {0.5, 0.75};
  for (int i = 0; i < kHid; ++i) {
    for (int k = 0; k < kHid; ++k) {
      std::vector<double> genome = ProbeBase();
      genome[kBias + 1] = std::log(3.0);
      genome[kWhh + i * kHid + k] = 1.0;
      Ctrnn net(kProbe, CtrnnOptions{}, genome);
      net.Step(input);
      // H_i = 0.2 * Z(0 + b_k)
      for (int n = 0; n < kHid; ++n)
        EXPECT_NEAR(net.hidden_states()[n], n == i ? 0.2 * activation[k] : 0.0, kTol)
            << "w_hh gene " << i * kHid + k << " neuron " << n;
    }
  }
}

TEST(CtrnnGenomeLayout, BiasesThenTimeConstants) {
  const std::vector<double> input = {1.0, 0.0, 0.0};
  // tau gene of hidden 1 = 6 (tau 10), all w_in from input 0 = 1:
  //   H0 = 0.2/1 * 1 = 0.2, H1 = 0.2/10 * 1 = 0.02
  std::vector<double> genome = ProbeBase();
  genome[kWin + 0 * kIn + 0] = 1.0;
  genome[kWin + 1 * kIn + 0] = 1.0;
  genome[kTau + 1] = kTauTen;
  {
    Ctrnn net(kProbe, CtrnnOptions{}, genome);
    net.Step(input);
    EXPECT_NEAR(net.hidden_states()[0], 0.2, kTol);
    EXPECT_NEAR(net.hidden_states()[1], 0.02, kTol);
  }
  // a bias does not enter the state equation of its own neuron directly (w_hh = 0 here) ...
  genome[kBias + 0] = 3.0;
  {
    Ctrnn net(kProbe, CtrnnOptions{}, genome);
    net.Step(input);
    EXPECT_NEAR(net.hidden_states()[0], 0.2, kTol);
    EXPECT_NEAR(net.hidden_states()[1], 0.02, kTol);
  }
}

TEST(CtrnnGenomeLayout, HiddenBiasesReachOnlyTheirNeuronsActivation) {
  // w_ho: output 0 <- hidden 0 and output 1 <- hidden 1 with weight 1; no inputs, so H = 0 and
  //   o_m = Z(Z(b_m)). Setting b_k = ln 3 turns Z(0) = 0.5 into 0.75 for output k only.
  for (int k = 0; k < kHid; ++k) {
    std::vector<double> genome = ProbeBase();
    genome[kWho + 0 * kHid + 0] = 1.0;
    genome[kWho + 1 * kHid + 1] = 1.0;
    genome[kBias + k] = std::log(3.0);
    Ctrnn net(kProbe, CtrnnOptions{}, genome);
    const auto out = net.Step(std::vector<double>{0.0, 0.0, 0.0});
    for (int m = 0; m < kOut; ++m)
      EXPECT_NEAR(out[m], Z(m == k ? 0.75 : 0.5), kTol) << "bias " << k << " output " << m;
  }
}

TEST(CtrnnGenomeLayout, HiddenToOutputIsRowPerOutput) {
  // H = 0, activations Z(b) = (0.5, 0.75); w_ho[m*hid + k] = 1 gives o_m = Z(Z(b_k)), others
  // Z(0) = 0.5.
  const double activation[kHid] = {0.5, 0.75};
  for (int m = 0; m < kOut; ++m) {
    for (int k = 0; k < kHid; ++k) {
      std::vector<double> genome = ProbeBase();
      genome[kBias + 1] = std::log(3.0);
      genome[kWho + m * kHid + k] = 1.0;
      Ctrnn net(kProbe, CtrnnOptions{}, genome);
      const auto out = net.Step(std::vector<double>{0.0, 0.0, 0.0});
      for (int n = 0; n < kOut; ++n)
        EXPECT_NEAR(out[n], n == m ? Z(activation[k]) : 0.5, kTol)
            << "w_ho gene " << m * kHid + k << " output " << n;
    }
  }
}

TEST(CtrnnGenomeLayout, OutputBiasesAreLast) {
  for (int m = 0; m < kOut; ++m) {
    std::vector<double> genome = ProbeBase();
    genome[kBout + m] = std::log(3.0);
    Ctrnn net(kProbe, CtrnnOptions{}, genome);
    const auto out = net.Step(std::vector<double>{0.5, 0.5, 0.5});
    // no hidden->output weights: o_n = Z(b_o[n])
    for (int n = 0; n < kOut; ++n) EXPECT_NEAR(out[n], n == m ? 0.75 : 0.5, kTol);
    for (int n = 0; n < kHid; ++n) EXPECT_EQ(net.hidden_states()[n], 0.0);
  }
}

TEST(CtrnnGeneRoles, OneRolePerGeneInLayoutOrder) {
  const CtrnnLayout layout{2, 2, 1, 2};
  const std::vector<std::string> roles =
      CtrnnGeneRoles(layout, {"prey0", "prey1"}, {"left"}, {"sensor:range", "sensor:angle"});
  const std::vector<std::string> expected = {
      "w_in h0<-prey0", "w_in h0<-prey1", "w_in h1<-prey0", "w_in h1<-prey1", "w_hh h0<-h0",
      "w_hh h0<-h1",    "w_hh h1<-h0",    "w_hh h1<-h1",    "bias h0",        "bias h1",
      "tau h0",         "tau h1",         "w_out left<-h0", "w_out left<-h1", "bias out:left",
      "sensor:range",   "sensor:angle",
  };
  EXPECT_EQ(roles, expected);
  EXPECT_EQ(static_cast<int>(roles.size()), layout.GenomeLength());
}

TEST(CtrnnGeneRoles, CountMatchesThesisLayouts) {
  const std::vector<std::string> inputs = {"a", "b", "c", "d", "e", "f", "g", "h"};
  const std::vector<std::string> five = {"o0", "o1", "o2", "o3", "o4"};
  EXPECT_EQ(CtrnnGeneRoles(CtrnnLayout{8, 3, 5, 0}, inputs, five, {}).size(), 59u);
  const std::vector<std::string> three = {"o0", "o1", "o2"};
  EXPECT_EQ(CtrnnGeneRoles(CtrnnLayout{8, 6, 3, 2}, inputs, three, {"x", "y"}).size(), 119u);
  const auto roles = CtrnnGeneRoles(CtrnnLayout{8, 3, 5, 0}, inputs, five, {});
  EXPECT_EQ(roles[8 * 1 + 2], "w_in h1<-c");        // i*in + j
  EXPECT_EQ(roles[24 + 2 * 3 + 0], "w_hh h2<-h0");  // after 24 w_in: i*hid + k
  EXPECT_EQ(roles[24 + 9 + 1], "bias h1");
  EXPECT_EQ(roles[24 + 9 + 3 + 2], "tau h2");
  EXPECT_EQ(roles[24 + 9 + 6 + 4 * 3 + 1], "w_out o4<-h1");  // m*hid + k
  EXPECT_EQ(roles[58], "bias out:o4");
}

}  // namespace
}  // namespace swarmsense
