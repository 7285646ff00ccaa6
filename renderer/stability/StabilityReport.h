#pragma once
// The stability suite's results as Markdown (docs/STABILITY.md is this output) and as a plain
// table for the terminal.

#include "StabilityCase.h"

#include <string>
#include <vector>

namespace lucent {

struct StabilityRunInfo
{
    std::string renderer;  ///< the GL renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string denoiser;  ///< what the denoised images were denoised with
    std::string command;   ///< the command that made the report
    double seconds = 0.0;  ///< the whole run
};

std::string stabilityMarkdown(const std::vector<StabilityCaseResult>& results, const StabilityRunInfo& info);
std::string stabilityTable(const StabilityCaseResult& result);
/// "<= 0.0123", ">= 0.05", "0.9 to 1.1" or "none".
std::string boundText(const StabilityMeasure& m);
/// A value as the report prints it (4 significant digits; integers as integers).
std::string valueText(double v);

} // namespace lucent
