#ifndef OSGRT_REFERENCE_DIFFOPTIONS_H
#define OSGRT_REFERENCE_DIFFOPTIONS_H

#include "IdiffComparison.h"

#include <optional>
#include <string>

namespace osgrt::reference
{

/// osgrt-diff's command line.
struct DiffOptions
{
    std::string baseline, candidate; ///< BASELINE and NEW
    /// idiff's thresholds (--fail ... --hardwarn), with idiff's defaults.
    IdiffThresholds thresholds;
    /// Whether any of them was given: decides whether they apply next to --max-* tolerances.
    bool thresholdGiven = false;

    /// --flip MEAN: fail when the mean FLIP error (over the compared pixels) is above MEAN.
    std::optional<double> maxFlipMean;

    std::string maskFile;      ///< --mask: only these pixels are compared
    bool invertMask = false;   ///< --invert-mask: ... or only the others
    bool includeAlpha = false; ///< --alpha: the --max-* metrics count A as well as R, G, B
    std::string diffFile;      ///< --diff: |BASELINE - NEW| x diffScale, every channel
    double diffScale = 1.0;    ///< --diff-scale
    std::string jsonFile;      ///< --json: every metric and the verdict
    /// --png-dir: 8-bit previews for people (baseline.png, new.png, diff.png, flip.png).
    std::string pngDir;
    /// --report DIR: the previews and result.json into DIR (unless --png-dir / --json say
    /// otherwise) and DIR/index.html, a page for this comparison.
    std::string reportDir;
    double pngDiffScale = 10.0; ///< --png-diff-scale: diff.png shows |BASELINE - NEW| x this
    double badThreshold = 0.01;
    std::optional<double> maxRmse, maxAbsP99, maxBadFraction, maxAbs;

    bool anyTolerance() const
    {
        return maxRmse || maxAbsP99 || maxBadFraction || maxAbs || maxFlipMean;
    }
    /// idiff's thresholds decide unless only --max-* tolerances are given.
    bool idiffDecides() const { return thresholdGiven || !anyTolerance(); }
};

enum class DiffParse
{
    Run,
    ShowHelp,
    ShowVersion,
    Invalid
};

DiffParse parseDiffOptions(int argc, char** argv, DiffOptions& options, std::string& error);

std::string diffUsage();

} // namespace osgrt::reference

#endif
