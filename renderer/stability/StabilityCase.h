#pragma once
// The stability suite (#8): scenes built to break Lucent's methods, each measured by a number
// per method with a bound that number must keep. A bound is a recorded value with a margin (a
// regression fails CI) or a known failure the case must still show (the scene still breaks the
// method it was made to break, so the case keeps meaning something). docs/STABILITY.md is
// the suite's Markdown output (`lucent bench stability --markdown`), and test_stability asserts
// every bound.

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace lucent {

class MethodRenderer;

/// What a measure must keep: lo <= value <= hi (either may be infinite), and why. The bounds are
/// a table of their own (StabilityBounds.cpp), fixed numbers from a recorded run, apart from the
/// code that measures: a bound worked out from the value it bounds would hold whatever happened.
struct StabilityBound
{
    std::string caseId, method, quantity;
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    /// "measured 0.0087", "the failure the case exists for", "a NaN must never reach the image".
    std::string why;
};

/// Every bound of every case.
const std::vector<StabilityBound>& stabilityBounds();

struct StabilityMeasure
{
    std::string method;   ///< MethodSpec::label(), or a method with a mitigation
    std::string quantity; ///< which of the case's quantities (StabilityCaseResult::quantities)
    double value = 0.0;
    bool bounded = false; ///< false: no bound recorded for it, which fails
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    std::string why;
    bool holds() const { return bounded && value >= lo && value <= hi; }
};

struct StabilityCaseResult
{
    std::string id;    ///< "thin-wall-leak"
    std::string title; ///< "Zero-thickness wall: VXGI light leaking"
    std::string scene; ///< what the case builds, in a sentence or two
    /// Each quantity's name and what it measures.
    std::vector<std::pair<std::string, std::string>> quantities;
    std::vector<StabilityMeasure> measures;
    /// Which methods fail and by how much, and what the mitigation changes, from the numbers.
    std::string finding;
    double seconds = 0.0;

    /// Records a measure with its bound from stabilityBounds() (for this case's id).
    void add(const std::string& method, const std::string& quantity, double value);
    const StabilityMeasure* find(const std::string& method, const std::string& quantity) const;
    double value(const std::string& method, const std::string& quantity) const;
};

/// Every image of the suite is this size: the bounds are for it.
constexpr int kStabilityImageSize = 64;

struct StabilityCase
{
    std::string id;
    std::function<StabilityCaseResult(MethodRenderer&)> run;
};

/// The cases, in the order docs/STABILITY.md lists them.
const std::vector<StabilityCase>& stabilityCases();
/// Runs one case and records how long it took.
StabilityCaseResult runStabilityCase(const StabilityCase& c, MethodRenderer& renderer);

} // namespace lucent
