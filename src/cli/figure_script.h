// Figures drawn by the report/ Python scripts from a CSV a command just wrote (robustness,
// transfer-card).
#pragma once

#include <string>

namespace swarmsense {

// Debian's interpreter (SWARMSENSE_PYTHON overrides it), as `report` uses.
std::string FigurePython();

// Runs `python script csv --out prefix` (report/<script>.py draws prefix.png and prefix.svg);
// when the interpreter or the script is missing, or the script fails, prints a line saying so
// (the CSV stays) and returns false.
bool DrawFigure(const std::string& script, const std::string& csv, const std::string& prefix);

}  // namespace swarmsense
