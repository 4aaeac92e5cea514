#include "src/cli/verbs.h"

#include <mujoco/mujoco.h>

#include "scenarios/registry.h"
#include "src/cli/commands.h"
#include "src/cli/git_revision.h"
#include "src/cli/render_commands.h"
#include "src/cli/scenarios_command.h"

namespace swarmsense {

namespace {

const char kLookFlags[] =
    "      LOOK FLAGS: --quality fast|nice, --sectors on|off, --wall-sectors on|off, --trails "
    "on|off,\n"
    "      --trail-seconds S, --links on|off, --estimates on|off, --thrusts on|off (aquatic),\n"
    "      --text on|off, --style FILE.yaml\n"
    "      (a file with a render: section with the same keys, see renderers/render_style.h)\n";

}  // namespace

const std::vector<Verb>& Verbs() {
  static const std::vector<Verb> verbs = {
      {"evolve",
       "  swarmsense evolve CONFIG [--generations N] [--population N] [--samples N] [--steps N]\n"
       "                           [--threads N] [--seed N] [--hidden N] [--fidelity F] [--out "
       "DIR]\n"
       "                           [--algorithm ga|cmaes|sep_cmaes|openai_es|map_elites|novelty]\n"
       "      evolve controllers; writes DIR (default runs/<config>-seed<seed>); fidelity F is\n"
       "      kinematic, wheeled or aquatic; scenarios (`swarmsense scenarios` says what each "
       "is):\n"
       "      " +
           JoinedScenarioNames() +
           "\n"
           "  swarmsense evolve --resume RUN_DIR [--threads N] [--generations N]\n"
           "      continue an interrupted run from its last complete generation; --generations N:\n"
           "      extend it (finished or not) to N, as if started with N (noted in config.yaml, "
           "log.txt)\n"
           "  mpirun -np N swarmsense evolve CONFIG [flags] --mpi | evolve --resume RUN_DIR --mpi\n"
           "      the same run with its trials on MPI ranks 1..N-1 (identical results; rank 0 "
           "writes);\n"
           "      --mpi-timeout S (default 60): a worker silent that long ends the job, named\n",
       CommandEvolve},
      {"evaluate",
       "  swarmsense evaluate RUN_DIR [--samples 100] [--genome FILE] [--config FILE] [--threads "
       "N]\n"
       "                              [--fidelity F] [--faults FILE.yaml] [--out FILE.csv]\n"
       "      post-evaluate the run's best genome on fresh seeds, N per condition (e.g. per\n"
       "      (robots, preys) combination); writes RUN_DIR/evaluation.csv and a summary; "
       "--faults:\n"
       "      a file with a faults: section merged over the run's config "
       "(configs/faults/example.yaml)\n",
       CommandEvaluate},
      {"replay",
       "  swarmsense replay RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]\n"
       "                            [--faults FILE.yaml] [--trace FILE.csv] [--record FILE.h5]\n"
       "      re-run post-evaluation sample K exactly (its seed and condition); per-step trace;\n"
       "      --record: every entity at every step as HDF5 (docs/recording.md)\n",
       CommandReplay},
      {"view",
       "  swarmsense view RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE] -o "
       "FILE.html\n"
       "      the same trial as one self-contained interactive page (play, scrub, follow, "
       "toggles,\n"
       "      a clicked robot's inputs, outputs and neurons over time); opens from file://\n",
       CommandView},
      {"transfer",
       "  swarmsense transfer RUN_DIR --to F[,F...] [--samples 100] [--genome FILE] [--threads N]\n"
       "      post-evaluate the best genome in other fidelities on the same seeds; drop and\n"
       "      Mann-Whitney U against the fidelity it evolved in (RUN_DIR/transfer.csv)\n",
       CommandTransfer},
      {"transfer-card",
       "  swarmsense transfer-card RUN_DIR [--samples 100] [--pseudo-realities 8] [--seed 1]\n"
       "                                   [--genome FILE] [--threads N] [-o DIR]\n"
       "      the best genome on the run's post-evaluation seeds in every fidelity of its task "
       "and\n"
       "      in K (0..100) pseudo-realities of its own drawn from --seed (mass, gain, mismatch,\n"
       "      friction or drag, sensor noise, latency); drop, A12 with a bootstrap 95 % interval "
       "and\n"
       "      Mann-Whitney p against the evolved-in fidelity: DIR/transfer_card.csv, .yaml (the\n"
       "      draws), .png, .svg (default DIR: RUN_DIR)\n"
       "  swarmsense transfer-card RUN_DIR --reality NAME [--samples N] [--threads N] [-o DIR]\n"
       "      re-run one reality of DIR/transfer_card.yaml: DIR/transfer_card_NAME.csv\n",
       CommandTransferCard},
      {"robustness",
       "  swarmsense robustness RUN_DIR --sweep KEY=v1,v2,... [--samples 100] [--threads N]\n"
       "                              [--faults FILE.yaml] [--genome FILE] [--config FILE] [-o "
       "DIR]\n"
       "      post-evaluate the best genome at every level of one faults key on the same seeds, "
       "e.g.\n"
       "      --sweep communication.loss=0,0.1,0.25,0.5; mean, sd and Mann-Whitney U against the "
       "first\n"
       "      level: DIR/robustness_<key>.csv, .png, .svg (default DIR: RUN_DIR); curves of "
       "several\n"
       "      runs on one figure: report/robustness_figure.py CSV CSV... --out PREFIX\n",
       CommandRobustness},
      {"scene",
       "  swarmsense scene CONFIG [--fidelity F] [--out FILE.xml]\n"
       "      print the MJCF scene the config assembles (it loads in MuJoCo's simulate)\n",
       CommandScene},
      {"bench",
       "  swarmsense bench [CONFIG] [--seconds S] [--threads N] [--fidelity F] [--sample K]\n"
       "                   [--sweep robots=10,20,50] [--evolution on] [--genomes N]\n"
       "      control steps per second in each fidelity, beside raw mj_step (sample K's "
       "condition;\n"
       "      default the last, e.g. 20 robots, 10 preys)\n",
       CommandBench},
      {"render",
       "  swarmsense render RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]\n"
       "                            [--seconds T] [--fidelity F] [--size WxH|auto] [--fps 30]\n"
       "                            [--speed X] [--codec libx264] [LOOK FLAGS] -o FILE.mp4\n"
       "      replay trial K exactly (as replay does) into an H.264 MP4 (off-screen, no display);\n"
       "      --speed X = simulated seconds per video second (default: the smallest of 1, 2, 5,\n"
       "      10, 20, ... that keeps the video within 60 s), --seconds T = only the first T s;\n"
       "      --size auto (the default): 720 px tall, as wide as the scene plus the annotation "
       "bands\n",
       CommandRender},
      {"snapshot",
       "  swarmsense snapshot RUN_DIR [--sample K | --seed S] [--genome FILE] [--config FILE]\n"
       "                              --at 40,55,85,100 [--size WxH|auto] [--follow R [--zoom M]]\n"
       "                              [LOOK FLAGS] -o DIR\n"
       "      PNG stills of trial K at the given control steps (DIR/step_000040.png, ...); "
       "--follow R:\n"
       "      a close-up of robot R, M m (default 1.5) each way (thesis Figure 3.5); the preys "
       "each\n"
       "      prey sensor picks are ringed, the closest of them (the target) with a thick ring\n",
       CommandSnapshot},
      {"bench-render",
       "  swarmsense bench-render [CONFIG] [--frames N] [--threads 1] [--png DIR]\n"
       "      frames per second of simulate + render + encode at 640x480 and 1280x720 for "
       "experiment A\n"
       "      and a 20-robot scene; --threads 1: one core; --png: each row's last frame\n",
       CommandBenchRender},
      {"campaign",
       "  swarmsense campaign FILE.yaml [--threads N] [--out DIR]\n"
       "      every run of every setup of a campaign (configs/campaigns/), each post-evaluated, a\n"
       "      trace and a video of each setup's best run, DIR/runs.csv and DIR/setups.csv "
       "(default\n"
       "      DIR campaigns/<file>); re-running the same command resumes an interrupted campaign\n"
       "  swarmsense campaign FILE.yaml --slurm [--dry-run] [--out DIR] [--partition P] [--account "
       "A]\n"
       "                                [--time T] [--cpus-per-task N] [--ranks N]\n"
       "      the same results through SLURM: DIR/slurm/runs.sbatch, a job array of one task per\n"
       "      unfinished run, and final.sbatch after it (traces, videos, index files, report),\n"
       "      submitted with sbatch unless --dry-run; flags override the file's slurm: section;\n"
       "      --ranks N >= 2 runs each run on N MPI ranks; run it again to submit what is "
       "unfinished\n"
       "  swarmsense campaign FILE.yaml --only-run SETUP:RUN [--threads N] [--mpi] | --finish\n"
       "      what the jobs run: one run (evolve, post-evaluate), or the final step\n",
       CommandCampaign},
      {"scenarios",
       "  swarmsense scenarios [--json]\n"
       "      the scenarios a config's scenario: key names, each with its fidelities and what it "
       "is;\n"
       "      --json: the same as JSON with the report's labels (report/scenario_table.py reads "
       "it)\n",
       CommandScenarios},
      {"report",
       "  swarmsense report CAMPAIGN_DIR|RUN_DIR [--out DIR]\n"
       "      tables, Mann-Whitney U tests, figures (PNG, SVG) and index.html of a finished "
       "campaign,\n"
       "      or of one run folder (default DIR <folder>/report; runs report/swarmsense_report.py "
       "with\n"
       "      /usr/bin/python3)\n",
       CommandReport},
  };
  return verbs;
}

const Verb* FindVerb(const std::string& name) {
  for (const Verb& verb : Verbs())
    if (name == verb.name) return &verb;
  return nullptr;
}

std::vector<std::string> VerbNames() {
  std::vector<std::string> names;
  for (const Verb& verb : Verbs()) names.push_back(verb.name);
  return names;
}

// The look flags' paragraph belongs to the verbs that draw.
static bool TakesLookFlags(const Verb& verb) {
  return std::string(verb.name) == "render" || std::string(verb.name) == "snapshot";
}

std::string HelpText() {
  std::string text = "swarmsense: evolutionary swarm robotics on MuJoCo\n\n";
  for (const Verb& verb : Verbs()) {
    text += verb.usage;
    if (std::string(verb.name) == "snapshot") text += kLookFlags;
  }
  text +=
      "  swarmsense help [VERB] | VERB --help | VERB -h | --version\n"
      "      this text, one verb's, or the version and git revision\n"
      "  every flag also as --flag=value; -o PATH is --out PATH wherever a verb has --out\n";
  return text;
}

std::string VerbHelpText(const Verb& verb) {
  return std::string(verb.usage) + (TakesLookFlags(verb) ? kLookFlags : "");
}

std::string VersionText() {
  return std::string("swarmsense ") + kSwarmsenseVersion + " (git " + kGitRevision + ", MuJoCo " +
         mj_versionString() + ")";
}

}  // namespace swarmsense
