#pragma once
/// The report's plots, drawn by gnuplot (pngcairo): axes, ticks, legends and error bars are
/// gnuplot's. Each function writes one PNG and returns false (with why) when gnuplot is
/// missing or fails, so a report is still written without the picture.

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace seekbench::eval {

/// A value with its interval, e.g. a rate with its Wilson interval.
struct Bar {
  std::string label;
  double value, lo, hi;
};

/// Whether gnuplot, which draws every plot, is on the PATH.
bool GnuplotInstalled();
/// What a plot's `why` says when it is not.
inline constexpr const char* kNoGnuplot =
    "gnuplot is not installed (scripts/setup.sh installs gnuplot-nox)";

/// Bars with interval whiskers, in order; values in [0, 1] when `unit_range`.
bool PlotBars(const std::vector<Bar>& bars, const std::string& title, const std::string& ylabel,
              bool unit_range, const std::string& png, std::string* why);

/// Two bar series side by side per label (e.g. the thesis beside ours); a missing value is NaN.
bool PlotBarPairs(const std::vector<std::string>& labels, const std::string& name_a,
                  const std::vector<double>& a, const std::string& name_b,
                  const std::vector<Bar>& b, const std::string& title, const std::string& ylabel,
                  const std::string& png, std::string* why);

/// Bar groups: one group per label, one bar with its interval per series in each group (e.g.
/// the stages of a fetch per policy); values in [0, 1].
bool PlotGroupedBars(const std::vector<std::string>& labels,
                     const std::vector<std::pair<std::string, std::vector<Bar>>>& series,
                     const std::string& title, const std::string& ylabel, const std::string& png,
                     std::string* why);

/// Empirical CDFs, one step line per series.
bool PlotEcdf(const std::map<std::string, std::vector<double>>& series, const std::string& title,
              const std::string& xlabel, const std::string& png, std::string* why);

/// Horizontal interval bars around a mean difference per comparison, with the zero line.
bool PlotDifferences(const std::vector<Bar>& differences, const std::string& title,
                     const std::string& xlabel, const std::string& png, std::string* why);

/// A point per x value with its interval, one line per series, x numeric.
struct SeriesPoint {
  double x, value, lo, hi;
};
bool PlotLines(const std::map<std::string, std::vector<SeriesPoint>>& series,
               const std::string& title, const std::string& xlabel, const std::string& ylabel,
               const std::string& png, std::string* why);

}  // namespace seekbench::eval
