// What the bench and evaluation verbs share: seed lists, progress lines, fixed-point figures.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "eval/bench/bench.h"
#include "scenarios/scenario.h"

namespace seekbench::eval {

std::vector<long long> SeedList(const std::string& text, const std::string& key) {
  const scenarios::SeedRange r = scenarios::ParseSeedRange(text, key);
  std::vector<long long> seeds;
  for (long long s = r.first; s <= r.last; ++s) seeds.push_back(s);
  return seeds;
}

std::vector<std::string> CommaList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::function<void(int, int)> Progress(const std::string& what) {
  using Clock = std::chrono::steady_clock;
  const bool tty = isatty(fileno(stderr));
  const auto start = Clock::now();
  return [=](int done, int total) {
    const double el = std::chrono::duration<double>(Clock::now() - start).count();
    const int eta = done > 0 ? static_cast<int>(el * (total - done) / done) : 0;
    if (tty) {
      std::cerr << "\r\033[K" << what << ": " << done << "/" << total << ", ETA " << eta << " s"
                << (done == total ? "\n" : "") << std::flush;
    } else {
      std::cerr << what << ": " << done << "/" << total << "\n";
    }
  };
}

std::string Num(double v, int digits) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

}  // namespace seekbench::eval
