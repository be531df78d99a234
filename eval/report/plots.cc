#include "eval/report/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"

namespace seekbench::eval {
namespace {

constexpr const char* kTerminal = "set terminal pngcairo size 820,460 font 'sans,10'\n";

// A label inside a gnuplot double-quoted string.
std::string Label(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string Number(double v) {
  if (!std::isfinite(v)) return "NaN";
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

bool GnuplotInstalled() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

namespace {

// Runs `body` (datablocks and plot commands) into `png`.
bool Run(const std::string& body, const std::string& title, const std::string& png,
         std::string* why) {
  if (!GnuplotInstalled()) {
    *why = kNoGnuplot;
    return false;
  }
  const std::string script = png + ".gp";
  AtomicFile file(png);
  {
    std::ofstream g(script);
    g << kTerminal << "set output " << Label(file.temp_path()) << "\nset title " << Label(title)
      << " noenhanced\nset grid\nset key noenhanced\n"
      << body;
  }
  const int rc = std::system(("gnuplot '" + script + "' 2>/dev/null").c_str());
  std::filesystem::remove(script);
  if (rc != 0 || !std::filesystem::exists(file.temp_path())) {
    *why = "gnuplot failed";
    return false;
  }
  file.Commit();
  return true;
}

}  // namespace

bool PlotBars(const std::vector<Bar>& bars, const std::string& title, const std::string& ylabel,
              bool unit_range, const std::string& png, std::string* why) {
  std::ostringstream g;
  g << "$d << EOD\n";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    g << i << " " << Label(bars[i].label) << " " << Number(bars[i].value) << " "
      << Number(bars[i].lo) << " " << Number(bars[i].hi) << "\n";
  }
  g << "EOD\nset ylabel " << Label(ylabel) << " noenhanced\nset style fill solid 0.45 border -1\n"
    << "set boxwidth 0.6\nset xtics rotate by -25 noenhanced\nset key off\n"
    << "set xrange [-0.6:" << bars.size() - 0.4 << "]\n"
    << (unit_range ? "set yrange [0:1.05]\n" : "set yrange [0:*]\n")
    << "plot $d using 1:3:4:5:(0.6):xtic(2) with boxerrorbars lc rgb '#4a7ab5'\n";
  return Run(g.str(), title, png, why);
}

bool PlotBarPairs(const std::vector<std::string>& labels, const std::string& name_a,
                  const std::vector<double>& a, const std::string& name_b,
                  const std::vector<Bar>& b, const std::string& title, const std::string& ylabel,
                  const std::string& png, std::string* why) {
  std::ostringstream g;
  g << "$d << EOD\n";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    g << i << " " << Label(labels[i]) << " " << Number(a[i]) << " " << Number(b[i].value) << " "
      << Number(b[i].lo) << " " << Number(b[i].hi) << "\n";
  }
  g << "EOD\nset ylabel " << Label(ylabel) << " noenhanced\nset style fill solid 0.45 border -1\n"
    << "set boxwidth 0.36\nset xtics noenhanced\nset key top left\n"
    << "set xrange [-0.6:" << labels.size() - 0.4 << "]\nset yrange [0:*]\n"
    << "plot $d using ($1-0.19):3:xtic(2) with boxes lc rgb '#b0b0b0' title " << Label(name_a)
    << ", \\\n     $d using ($1+0.19):4:5:6:(0.36) with boxerrorbars lc rgb '#4a7ab5' title "
    << Label(name_b) << "\n";
  return Run(g.str(), title, png, why);
}

bool PlotGroupedBars(const std::vector<std::string>& labels,
                     const std::vector<std::pair<std::string, std::vector<Bar>>>& series,
                     const std::string& title, const std::string& ylabel, const std::string& png,
                     std::string* why) {
  if (series.empty() || labels.empty()) {
    *why = "no bars";
    return false;
  }
  const double group = 0.8, width = group / series.size();
  std::ostringstream g, plot;
  for (std::size_t k = 0; k < series.size(); ++k) {
    g << "$s" << k << " << EOD\n";
    for (std::size_t i = 0; i < labels.size(); ++i) {
      const Bar& b = series[k].second[i];
      g << Number(i - 0.5 * group + (k + 0.5) * width) << " " << Label(labels[i]) << " "
        << Number(b.value) << " " << Number(b.lo) << " " << Number(b.hi) << "\n";
    }
    g << "EOD\n";
    plot << (k ? ", \\\n     " : "plot ") << "$s" << k << " using 1:3:4:5:(" << Number(width)
         << ") with boxerrorbars title " << Label(series[k].first);
  }
  g << "set ylabel " << Label(ylabel) << " noenhanced\nset style fill solid 0.45 border -1\n"
    << "set xtics (";
  for (std::size_t i = 0; i < labels.size(); ++i)
    g << (i ? ", " : "") << Label(labels[i]) << " " << i;
  g << ") noenhanced\nset key outside right noenhanced\n"
    << "set xrange [-0.6:" << labels.size() - 0.4 << "]\nset yrange [0:1.05]\n"
    << plot.str() << "\n";
  return Run(g.str(), title, png, why);
}

bool PlotEcdf(const std::map<std::string, std::vector<double>>& series, const std::string& title,
              const std::string& xlabel, const std::string& png, std::string* why) {
  std::ostringstream g, plot;
  int k = 0;
  for (const auto& [name, values] : series) {
    if (values.empty()) continue;
    std::vector<double> v = values;
    std::sort(v.begin(), v.end());
    g << "$s" << k << " << EOD\n0 0\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      g << Number(v[i]) << " " << Number(static_cast<double>(i + 1) / v.size()) << "\n";
    }
    g << "EOD\n";
    plot << (k ? ", \\\n     " : "plot ") << "$s" << k << " using 1:2 with steps lw 2 title "
         << Label(name + " (n " + std::to_string(v.size()) + ")");
    ++k;
  }
  if (k == 0) {
    *why = "no values";
    return false;
  }
  g << "set xlabel " << Label(xlabel)
    << " noenhanced\nset ylabel 'share of queries'\nset yrange [0:1.02]\n"
    << "set xrange [0:*]\nset key bottom right\n"
    << plot.str() << "\n";
  return Run(g.str(), title, png, why);
}

bool PlotDifferences(const std::vector<Bar>& differences, const std::string& title,
                     const std::string& xlabel, const std::string& png, std::string* why) {
  if (differences.empty()) {
    *why = "no comparisons";
    return false;
  }
  std::ostringstream g;
  g << "$d << EOD\n";
  for (std::size_t i = 0; i < differences.size(); ++i) {
    const Bar& b = differences[i];
    g << Number(b.value) << " " << differences.size() - 1 - i << " " << Number(b.lo) << " "
      << Number(b.hi) << " " << Label(b.label) << "\n";
  }
  double lo = 0.0, hi = 0.0;
  for (const Bar& b : differences) {
    if (std::isfinite(b.lo)) lo = std::min(lo, b.lo);
    if (std::isfinite(b.hi)) hi = std::max(hi, b.hi);
  }
  const double pad = 0.08 * std::max(hi - lo, 1e-6);
  g << "EOD\nset xlabel " << Label(xlabel) << " noenhanced\nset ytics noenhanced\nset key off\n"
    << "set yrange [-0.7:" << differences.size() - 0.3 << "]\n"
    << "set xrange [" << Number(lo - pad) << ":" << Number(hi + pad) << "]\n"
    << "set arrow from 0, graph 0 to 0, graph 1 nohead dt 2 lc rgb '#808080'\n"
    << "plot $d using 1:2:3:4:ytic(5) with xerrorbars pt 7 ps 1.2 lc rgb '#b5524a'\n";
  return Run(g.str(), title, png, why);
}

bool PlotLines(const std::map<std::string, std::vector<SeriesPoint>>& series,
               const std::string& title, const std::string& xlabel, const std::string& ylabel,
               const std::string& png, std::string* why) {
  std::ostringstream g, plot;
  int k = 0;
  for (const auto& [name, points] : series) {
    if (points.empty()) continue;
    g << "$s" << k << " << EOD\n";
    for (const auto& p : points) {
      g << Number(p.x) << " " << Number(p.value) << " " << Number(p.lo) << " " << Number(p.hi)
        << "\n";
    }
    g << "EOD\n";
    plot << (k ? ", \\\n     " : "plot ") << "$s" << k
         << " using 1:2:3:4 with yerrorlines lw 2 title " << Label(name);
    ++k;
  }
  if (k == 0) {
    *why = "no points";
    return false;
  }
  g << "set xlabel " << Label(xlabel) << " noenhanced\nset ylabel " << Label(ylabel)
    << "\nset key outside right\nset offsets graph 0.05, graph 0.05, 0, 0\n"
    << plot.str() << "\n";
  return Run(g.str(), title, png, why);
}

}  // namespace seekbench::eval
