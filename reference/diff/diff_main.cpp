// osgrt-diff: compares a new image with a baseline as OpenImageIO's idiff 2.4 does (its options,
// defaults, output and exit statuses), adds the project's own metrics and tolerances, a mask, a
// difference image and a JSON record. See diffUsage() for the command line and
// reference/diff/README.md for what differs from idiff and why.

#include "DiffJson.h"
#include "DiffOptions.h"
#include "IdiffComparison.h"
#include "ImageFileInput.h"
#include "PngPreviews.h"
#include "ReportPage.h"

#include "image/ExrFile.h"
#include "image/ImageMetrics.h"

#include "cli/ArgumentCursor.h"
#include "cli/ToolVersion.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{

using namespace osgrt::reference;

const char* const program = "osgrt-diff";

/// idiff's exit statuses, and one of our own for a bad command line: idiff returns 1 there,
/// which a CI script could not tell from a warning.
enum ExitCode
{
    EXIT_PASS = 0,
    EXIT_WARN = 1,
    EXIT_FAIL = 2,
    EXIT_SIZE = 3,
    EXIT_FILE = 4,
    EXIT_USAGE = 5
};

/// A float as fmt's "{}" prints it (shortest round trip), as idiff prints sample values.
std::string shortest(float value)
{
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value < 0 ? "-inf" : "inf";
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

/// idiff's safe_double_print: %g, with nan and inf spelt out.
void printIdiffNumber(const char* label, double value)
{
    if (std::isnan(value))
        std::printf("%snan\n", label);
    else if (std::isinf(value))
        std::printf("%sinf\n", label);
    else
        std::printf("%s%g\n", label, value);
}

std::string channelName(const FloatImage& a, const FloatImage& b, int channel)
{
    if (channel < a.channelCount()) return a.channelNames()[channel];
    if (channel < b.channelCount()) return b.channelNames()[channel];
    return "channel " + std::to_string(channel);
}

/// idiff's report (printed by idiff for a warning or failure; here always).
void printIdiffReport(const FloatImage& a, const FloatImage& b, const IdiffResult& r,
                      const IdiffThresholds& t)
{
    printIdiffNumber("  Mean error = ", r.meanError);
    printIdiffNumber("  RMS error = ", r.rmsError);
    printIdiffNumber("  Peak SNR = ", r.psnr);
    std::printf("  Max error  = %g", r.maxError);
    if (r.maxError != 0.0)
    {
        std::printf(" @ (%d, %d, %s)  values are ", r.maxX, r.maxY,
                    channelName(a, b, r.maxChannel).c_str());
        for (int c = 0; c < a.channelCount(); ++c)
            std::printf("%s%s", c ? ", " : "", shortest(a.at(r.maxX, r.maxY, c)).c_str());
        std::printf(" vs ");
        for (int c = 0; c < b.channelCount(); ++c)
            std::printf("%s%s", c ? ", " : "", shortest(b.at(r.maxX, r.maxY, c)).c_str());
    }
    std::printf("\n");
    const double pixels = double(std::max<std::size_t>(r.pixels, 1));
    // the thresholds are floats, printed as fmt's "{}" prints them
    std::printf("  %zu pixels (%1.3g%%) over %s\n", r.warnPixels, 100.0 * r.warnPixels / pixels,
                shortest(t.warn).c_str());
    std::printf("  %zu pixels (%1.3g%%) over %s\n", r.failPixels, 100.0 * r.failPixels / pixels,
                shortest(t.fail).c_str());
}

NonFiniteSamples findNonFinite(const FloatImage& image, const std::vector<bool>& mask)
{
    NonFiniteSamples found;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
        {
            if (!mask.empty() && !mask[std::size_t(y) * image.width() + x]) continue;
            for (int c = 0; c < image.channelCount(); ++c)
                if (!std::isfinite(image.at(x, y, c)))
                {
                    if (found.pixels++ == 0)
                        found.x = x, found.y = y, found.channel = image.channelNames()[c];
                    break;
                }
        }
    return found;
}

void printMetrics(const char* name, const ErrorMetrics& m)
{
    std::printf("%s: pixels %zu, rmse %.6g, mean-abs %.6g, p99-abs %.6g, max-abs %.6g, "
                "bad %zu (fraction %.6g, threshold %.6g), non-finite %zu\n",
                name, m.pixels, m.rmse, m.meanAbs, m.p99Abs, m.maxAbs, m.badPixels, m.badFraction,
                m.badThreshold, m.nonFinitePixels);
}

/// Prints one --max-* check and records it; true when within.
bool within(const char* what, double value, const std::optional<double>& limit,
            std::vector<ToleranceCheck>& checks)
{
    if (!limit) return true;
    const bool ok = value <= *limit; // false for NaN
    std::printf("%s %s %.6g <= %.6g\n", ok ? "ok:  " : "FAIL:", what, value, *limit);
    checks.push_back({what, value, *limit, ok});
    return ok;
}

/// |a - b| x scale in every channel of both images, 0 outside the mask.
FloatImage absoluteDifference(const FloatImage& a, const FloatImage& b,
                              const std::vector<bool>& mask, double scale)
{
    const FloatImage& wider = a.channelCount() >= b.channelCount() ? a : b;
    FloatImage diff(a.width(), a.height(), wider.channelNames(), 0.0f);
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
        {
            if (!mask.empty() && !mask[std::size_t(y) * a.width() + x]) continue;
            for (int c = 0; c < diff.channelCount(); ++c)
            {
                const float va = c < a.channelCount() ? a.at(x, y, c) : 0.0f;
                const float vb = c < b.channelCount() ? b.at(x, y, c) : 0.0f;
                diff.at(x, y, c) = float(std::abs(va - vb) * scale);
            }
        }
    return diff;
}

/// FLIP of NEW against BASELINE (LDR-FLIP for two files of integer samples, HDR-FLIP otherwise),
/// its statistics over the compared pixels into `record`, printed. False with `error` set when
/// FLIP cannot compare them (no R, G, B channels; an all-black HDR baseline).
bool measureFlip(const FloatImage& baseline, const FloatImage& candidate,
                 const std::vector<bool>& mask, bool ldr, DiffRecord& record, FlipResult& flip,
                 std::string& error)
{
    try
    {
        flip = ldr ? evaluateLdrFlip(baseline, candidate) : evaluateHdrFlip(baseline, candidate);
    }
    catch (const std::invalid_argument& problem)
    {
        error = "cannot compute FLIP of '" + record.options->candidate + "' against '" +
                record.options->baseline + "': " + problem.what();
        return false;
    }
    std::vector<float> compared;
    compared.reserve(flip.errorMap.size());
    for (std::size_t i = 0; i < flip.errorMap.size(); ++i)
        if (mask.empty() || mask[i]) compared.push_back(flip.errorMap[i]);
    record.flipKind = ldr ? "LDR" : "HDR";
    record.flip = flipStatistics(compared);
    const FlipStatistics& s = *record.flip;
    std::printf("  %s-FLIP over the %s: mean %.6g, weighted median %.6g, quartiles %.6g %.6g, "
                "max %.6g\n",
                record.flipKind.c_str(), mask.empty() ? "image" : "compared pixels", s.mean,
                s.weightedMedian, s.firstWeightedQuartile, s.thirdWeightedQuartile, s.max);
    return true;
}

/// --png-dir: baseline.png, new.png, diff.png and (when FLIP could compare) flip.png.
bool writePreviews(const DiffOptions& options, const FloatImage& a, bool aIntegers,
                   const FloatImage& b, bool bIntegers, const std::vector<bool>& mask,
                   const FlipResult* flip, std::string& error)
{
    std::error_code made;
    std::filesystem::create_directories(options.pngDir, made);
    if (made)
    {
        error = "cannot create the directory '" + options.pngDir + "': " + made.message();
        return false;
    }
    const std::string dir = options.pngDir + "/";
    const int w = a.width(), h = a.height();
    if (!writeRgbPng(dir + "baseline.png", w, h, displayPreview(a, aIntegers), error) ||
        !writeRgbPng(dir + "new.png", w, h, displayPreview(b, bIntegers), error) ||
        !writeRgbPng(dir + "diff.png", w, h, differencePreview(a, b, mask, options.pngDiffScale),
                     error))
        return false;
    std::filesystem::remove(dir + "flip.png", made); // a stale map must not pass for this pair's
    if (flip && !writeRgbPng(dir + "flip.png", w, h, flipPreview(flip->errorMap), error))
        return false;
    std::printf("wrote %s: baseline.png, new.png, diff.png (|BASELINE - NEW| x %g)%s\n",
                options.pngDir.c_str(), options.pngDiffScale,
                flip ? ", flip.png" : " (no flip.png: FLIP cannot compare these images)");
    return true;
}

int fileError(const std::string& error)
{
    std::cerr << program << ": " << error << std::endl;
    return EXIT_FILE;
}

int run(const DiffOptions& options)
{
    std::printf("Comparing \"%s\" and \"%s\"\n", options.baseline.c_str(),
                options.candidate.c_str());
    std::fflush(stdout);
    FloatImage a, b;
    std::string error;
    bool baselineIntegers = false, candidateIntegers = false;
    if (!readImageFile(options.baseline, a, error, &baselineIntegers) ||
        !readImageFile(options.candidate, b, error, &candidateIntegers))
        return fileError(error);
    if (a.width() != b.width() || a.height() != b.height())
    {
        std::cerr << program << ": sizes differ: " << options.baseline << " is " << a.width() << "x"
                  << a.height() << ", " << options.candidate << " is " << b.width() << "x"
                  << b.height() << std::endl;
        return EXIT_SIZE;
    }
    // idiff's documented status 3 covers channel counts too (idiff 2.4.7 itself compares a
    // missing channel as 0): an RGB file against an RGBA one is a mismatch of files, not a
    // difference of pictures, and a thresholded verdict on a made-up alpha would hide it.
    if (a.channelCount() != b.channelCount())
    {
        std::cerr << program << ": channel counts differ: " << options.baseline << " has "
                  << a.channelCount() << ", " << options.candidate << " has " << b.channelCount()
                  << std::endl;
        return EXIT_SIZE;
    }

    std::vector<bool> mask;
    const char* regionName = "image";
    if (!options.maskFile.empty())
    {
        FloatImage maskImage;
        if (!readImageFile(options.maskFile, maskImage, error)) return fileError(error);
        if (maskImage.width() != a.width() || maskImage.height() != a.height())
        {
            std::cerr << program << ": sizes differ: the mask " << options.maskFile << " is "
                      << maskImage.width() << "x" << maskImage.height() << ", the images "
                      << a.width() << "x" << a.height() << std::endl;
            return EXIT_SIZE;
        }
        mask = maskFromImage(maskImage, options.invertMask);
        regionName = options.invertMask ? "outside mask" : "mask";
        if (std::find(mask.begin(), mask.end(), true) == mask.end())
            return fileError("no pixel to compare in the " + std::string(regionName) + " of '" +
                             options.maskFile + "'");
    }

    DiffRecord record;
    record.options = &options;
    record.width = a.width(), record.height = a.height();
    record.idiff = compareLikeIdiff(a, b, mask, options.thresholds);
    printIdiffReport(a, b, record.idiff, options.thresholds);
    record.maxChannelName = channelName(a, b, record.idiff.maxChannel);
    record.idiffVerdict = idiffVerdict(record.idiff, options.thresholds);

    record.nonFinite = findNonFinite(b, mask);
    if (record.nonFinite.pixels)
        std::printf("  %zu pixels of NEW not finite, the first @ (%d, %d, %s)\n",
                    record.nonFinite.pixels, record.nonFinite.x, record.nonFinite.y,
                    record.nonFinite.channel.c_str());

    // The project's per-pixel metrics over R, G, B (and A), those the images both have.
    ComparisonRegion whole;
    const int shared = std::min(a.channelCount(), b.channelCount());
    whole.channels.clear();
    for (int c = 0; c < std::min(shared, options.includeAlpha ? 4 : 3); ++c)
        whole.channels.push_back(c);
    record.whole = measureDifference(a, b, whole, options.badThreshold);
    printMetrics("image", record.whole);
    record.region = record.whole;
    if (!mask.empty())
    {
        ComparisonRegion masked = whole;
        masked.pixelMask = mask;
        record.region = measureDifference(a, b, masked, options.badThreshold);
        printMetrics(regionName, record.region);
    }
    record.regionName = regionName;

    bool withinTolerances = true;
    withinTolerances &= within("rmse", record.region.rmse, options.maxRmse, record.checks);
    withinTolerances &= within("p99-abs", record.region.p99Abs, options.maxAbsP99, record.checks);
    withinTolerances &= within("max-abs", record.region.maxAbs, options.maxAbs, record.checks);
    withinTolerances &=
        within("bad-fraction", record.region.badFraction, options.maxBadFraction, record.checks);

    const bool ldr = baselineIntegers && candidateIntegers;
    FlipResult flip;
    bool haveFlip = false;
    if (options.maxFlipMean)
    {
        if (!measureFlip(a, b, mask, ldr, record, flip, error)) return fileError(error);
        haveFlip = true;
        withinTolerances &=
            within("flip-mean", record.flip->mean, options.maxFlipMean, record.checks);
    }
    else if (!options.pngDir.empty())
    {
        // for flip.png only: a pair FLIP cannot compare still gets its other previews
        std::string flipProblem;
        haveFlip = measureFlip(a, b, mask, ldr, record, flip, flipProblem);
        if (!haveFlip) std::printf("  no FLIP map: %s\n", flipProblem.c_str());
    }

    Verdict verdict = options.idiffDecides() ? record.idiffVerdict : Verdict::Pass;
    if (!withinTolerances || record.nonFinite.pixels) verdict = Verdict::Fail;
    record.verdict = verdict;

    if (!options.diffFile.empty())
    {
        if (!writeExr(absoluteDifference(a, b, mask, options.diffScale), options.diffFile, error))
            return fileError(error);
        std::printf("wrote %s (|BASELINE - NEW| x %g)\n", options.diffFile.c_str(),
                    options.diffScale);
    }
    if (!options.pngDir.empty() &&
        !writePreviews(options, a, baselineIntegers, b, candidateIntegers, mask,
                       haveFlip ? &flip : nullptr, error))
        return fileError(error);
    if (!options.jsonFile.empty() && !writeDiffJson(record, options.jsonFile, error))
        return fileError(error);
    if (!options.reportDir.empty() &&
        !writeReportPage(record, options.reportDir, haveFlip, options.pngDiffScale, error))
        return fileError(error);

    std::printf("%s\n", verdictWord(verdict));
    return int(verdict);
}

} // namespace

int main(int argc, char** argv)
{
    DiffOptions options;
    std::string error;
    switch (parseDiffOptions(argc, argv, options, error))
    {
    case DiffParse::ShowHelp:
        std::cout << diffUsage();
        return EXIT_PASS;
    case DiffParse::ShowVersion:
        std::cout << osgrt::cli::versionText(program);
        return EXIT_PASS;
    case DiffParse::Invalid:
        osgrt::cli::reportUsageError(program, error);
        return EXIT_USAGE;
    case DiffParse::Run:
        break;
    }
    try
    {
        return run(options);
    }
    catch (const std::exception& exception)
    {
        // e.g. an allocation for a huge image: one message, not a crash
        return fileError(std::string("cannot compare: ") + exception.what());
    }
}
