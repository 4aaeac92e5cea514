// The rendering commands: videos and stills of a replayed trial, and the renderer's benchmark.
// They wire the run loading of commands.cc to renderers/; each returns the exit code and
// throws InputError on bad input (main prints it and exits with 2).
#pragma once

#include "src/cli/cli_args.h"

namespace swarmsense {

// render RUN_DIR [--sample K | --seed S] [--seconds T] [--size WxH] [--fps N] [--speed X] -o FILE
// Takes `-o PATH` out of the positionals (the parser keeps single-dash words there), or
// `--out PATH`; throws InputError when neither is given, or -o twice.
std::string TakeOutput(CliArgs* args, const std::string& what);

int CommandRender(const CliArgs& args);
// snapshot RUN_DIR [--sample K | --seed S] --at 40,55,85,100 -o DIR
int CommandSnapshot(const CliArgs& args);
// bench-render [CONFIG] [--frames N] [--threads 1] [--png DIR]: simulate + render + encode
// frames per second
int CommandBenchRender(const CliArgs& args);

// Takes `-o PATH` (or `--out PATH`) out of `args`, as render does; InputError when missing.
std::string TakeOutputPath(CliArgs* args, const std::string& what);

}  // namespace swarmsense
