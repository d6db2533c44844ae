#include "DiffOptions.h"

#include "cli/ArgumentCursor.h"

namespace osgrt::reference
{

namespace
{

const char* const nonNegative = "a number >= 0";

/// A --max-* tolerance: set only when given.
void readLimit(cli::ArgumentCursor& args, std::optional<double>& limit)
{
    double value = 0.0;
    if (args.number(value, 0.0, cli::noUpperBound, nonNegative)) limit = value;
}

/// An idiff threshold: idiff keeps it as a float.
void readThreshold(cli::ArgumentCursor& args, float& threshold, bool& given)
{
    double value = 0.0;
    if (args.number(value, 0.0, cli::noUpperBound, nonNegative)) threshold = float(value);
    given = true;
}

} // namespace

DiffParse parseDiffOptions(int argc, char** argv, DiffOptions& options, std::string& error)
{
    cli::ArgumentCursor args(argc, argv);
    IdiffThresholds& t = options.thresholds;
    bool& given = options.thresholdGiven;
    while (args.next())
    {
        if (args.isHelp()) return DiffParse::ShowHelp;
        if (args.isVersion()) return DiffParse::ShowVersion;
        if (args.is("--fail"))
            readThreshold(args, t.fail, given);
        else if (args.is("--failpercent"))
            readThreshold(args, t.failPercent, given);
        else if (args.is("--hardfail"))
            readThreshold(args, t.hardFail, given);
        else if (args.is("--failrelative"))
            readThreshold(args, t.failRelative, given);
        else if (args.is("--allowfailures"))
            given |= args.wholeNumber(t.allowFailures, 0, 2147483647L, "a whole number >= 0");
        else if (args.is("--warn"))
            readThreshold(args, t.warn, given);
        else if (args.is("--warnpercent"))
            readThreshold(args, t.warnPercent, given);
        else if (args.is("--hardwarn"))
            readThreshold(args, t.hardWarn, given);
        else if (args.is("--warnrelative"))
            readThreshold(args, t.warnRelative, given);
        else if (args.is("--mask"))
            args.text(options.maskFile, "a mask image file name");
        else if (args.is("--invert-mask"))
            options.invertMask = true;
        else if (args.is("--diff"))
            args.text(options.diffFile, "an OpenEXR file name");
        else if (args.is("--diff-scale"))
            args.number(options.diffScale, 0.0, cli::noUpperBound, nonNegative);
        else if (args.is("--json"))
            args.text(options.jsonFile, "a JSON file name");
        else if (args.is("--png-dir"))
            args.text(options.pngDir, "a directory name");
        else if (args.is("--report"))
            args.text(options.reportDir, "a directory name");
        else if (args.is("--png-diff-scale"))
            args.number(options.pngDiffScale, 0.0, cli::noUpperBound, nonNegative);
        else if (args.is("--alpha"))
            options.includeAlpha = true;
        else if (args.is("--bad-threshold"))
            args.number(options.badThreshold, 0.0, cli::noUpperBound, nonNegative);
        else if (args.is("--max-rmse"))
            readLimit(args, options.maxRmse);
        else if (args.is("--max-abs-p99"))
            readLimit(args, options.maxAbsP99);
        else if (args.is("--max-bad-fraction"))
            readLimit(args, options.maxBadFraction);
        else if (args.is("--max-abs"))
            readLimit(args, options.maxAbs);
        else if (args.is("--flip"))
            readLimit(args, options.maxFlipMean);
        else if (args.isOption())
            args.unknownOption();
        else if (options.baseline.empty())
            options.baseline = args.argument();
        else if (options.candidate.empty())
            options.candidate = args.argument();
        else
            args.fail("more than two images given ('" + args.argument() + "')");
    }
    if (args.failed())
    {
        error = args.error();
        return DiffParse::Invalid;
    }
    if (options.candidate.empty())
    {
        error = "two images are needed: BASELINE NEW";
        return DiffParse::Invalid;
    }
    if (options.invertMask && options.maskFile.empty())
    {
        error = "--invert-mask needs --mask";
        return DiffParse::Invalid;
    }
    if (!options.reportDir.empty())
    {
        // The page links the previews by relative name: they must be in the page's folder.
        if (!options.pngDir.empty() && options.pngDir != options.reportDir)
        {
            error = "--report DIR writes its previews into DIR: --png-dir must be DIR or absent";
            return DiffParse::Invalid;
        }
        options.pngDir = options.reportDir;
        if (options.jsonFile.empty()) options.jsonFile = options.reportDir + "/result.json";
    }
    return DiffParse::Run;
}

std::string diffUsage()
{
    return "Usage: osgrt-diff BASELINE NEW [--fail A] [--failpercent P] [--hardfail H]\n"
           "                  [--failrelative R] [--allowfailures N] [--warn A]\n"
           "                  [--warnpercent P] [--hardwarn H] [--warnrelative R]\n"
           "                  [--mask MASK [--invert-mask]] [--diff OUT.exr [--diff-scale S]]\n"
           "                  [--json FILE] [--flip MEAN] [--png-dir DIR [--png-diff-scale S]]\n"
           "                  [--report DIR]\n"
           "                  [--max-rmse x] [--max-abs-p99 y] [--max-abs m]\n"
           "                  [--max-bad-fraction z] [--bad-threshold t] [--alpha]\n"
           "\n"
           "Compares NEW with BASELINE as OpenImageIO's idiff 2.4 does, with its options, their\n"
           "meaning and defaults. Images: OpenEXR (half, float), PNG and whatever osgDB reads;\n"
           "the stored values are compared (8-bit v/255, nothing linearised), every channel (the\n"
           "two must have as many). Per sample f = |BASELINE - NEW|, rel = f / mean of the\n"
           "two magnitudes. A pixel fails when a sample has f > A (--fail, default 1e-6) and\n"
           "rel > R (--failrelative, default 0); it warns likewise with --warn (1e-6) and\n"
           "--warnrelative (0). Verdict, as idiff's: at most N failing pixels (--allowfailures,\n"
           "default 0) pass, warnings unexamined; more fail when over P% of the pixels\n"
           "(--failpercent, default 0) or when the max error exceeds H (--hardfail, default\n"
           "inf); else they warn when the warning pixels are over --warnpercent (0) or the max\n"
           "error exceeds --hardwarn (inf). NaN matches NaN and inf matches inf, as in idiff;\n"
           "but any NaN or infinite sample in NEW fails, with its count and first position.\n"
           "\n"
           "Printed: idiff's mean error, RMS error, peak SNR, max error with its pixel, channel\n"
           "and values, the pixels over warn and fail; then osgrt-diff's metrics of the R, G, B\n"
           "(and A with --alpha) per-pixel error e = max |BASELINE - NEW|: RMSE, mean, 99th\n"
           "percentile, max, the share of pixels with e > t (--bad-threshold, 0.01).\n"
           "  --max-rmse, --max-abs-p99, --max-abs, --max-bad-fraction fail when exceeded. Given\n"
           "without any idiff threshold option, they alone decide the verdict.\n"
           "  --mask MASK: only the pixels whose first channel is above 0.5 are compared (with\n"
           "--invert-mask the others); percentages are of the compared pixels.\n"
           "  --diff OUT.exr: writes |BASELINE - NEW| x S (--diff-scale, default 1), every\n"
           "channel, float, 0 outside the mask, whatever the verdict.\n"
           "  --json FILE: every metric, threshold and the verdict (non-finite numbers as the\n"
           "strings \"inf\", \"-inf\", \"nan\").\n"
           "  --flip MEAN: fails when the mean FLIP error over the compared pixels is above\n"
           "MEAN (NVIDIA's FLIP, reference/flip, at 67 pixels per degree): LDR-FLIP when both\n"
           "files store integer samples (8/16-bit, read as sRGB), HDR-FLIP otherwise (OpenEXR,\n"
           "float); its mean, weighted median, quartiles and max are printed. Like --max-*,\n"
           "given without an idiff threshold option it decides alone.\n"
           "  --png-dir DIR: writes 8-bit RGB previews into DIR (created), alpha ignored:\n"
           "baseline.png and new.png clamped to [0,1], float samples sRGB-encoded (integer\n"
           "samples kept as stored); diff.png = |BASELINE - NEW| x S (--png-diff-scale,\n"
           "default 10) clamped to [0,1], linear, black outside the mask; flip.png = the FLIP\n"
           "error map (computed for it when --flip is not given) through a magma-like ramp,\n"
           "0 black, 0.25 purple, 0.5 pink, 0.75 orange, 1 pale yellow; not written when FLIP\n"
           "cannot compare the pair.\n"
           "  --report DIR: the previews of --png-dir and result.json (the --json record) into\n"
           "DIR, unless --png-dir or --json name other places, and DIR/index.html: one\n"
           "self-contained page with the verdict, the numbers and the previews.\n"
           "  --version: prints the version and exits; -h, --help: prints this help.\n"
           "\n"
           "Exit status, idiff's: 0 pass, 1 warning, 2 failure, 3 the sizes or channel counts\n"
           "differ (image and image; size of image and mask), 4 a file cannot be read or written "
           "(or the mask selects\n"
           "no pixel); 5 a bad command line (idiff gives 1 there, which would read as a\n"
           "warning).\n";
}

} // namespace osgrt::reference
