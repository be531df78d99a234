#include "eval/report/buffer_curve.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "eval/report/plots.h"
#include "perception/semantic_memory.h"

namespace seekbench::eval {

std::vector<BufferPoint> BufferCurve(const EpisodeTrace& trace,
                                     const perception::WordVectors& words, int max_images) {
  const auto& spec = trace.spec;
  std::vector<BufferPoint> out;
  for (int t = 0; t < static_cast<int>(spec.tables.size()); ++t) {
    std::set<std::string> present, absent;
    for (const auto& o : spec.objects) {
      if (o.table == t) present.insert(o.category);
    }
    for (const auto& o : spec.objects) {
      if (o.table >= 0 && !present.count(o.category)) absent.insert(o.category);
    }
    perception::SemanticMemory memory(&words, 1, max_images);
    int n = 0;
    for (const auto& [table, image] : trace.learned_images) {
      if (table != t || n >= max_images) continue;
      memory.Add(0, image);
      ++n;
      auto mean = [&](const std::set<std::string>& labels) {
        double sum = 0;
        int k = 0;
        for (const auto& l : labels) {
          if (const auto s = memory.Similarity(memory.LabelVector(l), 0)) sum += *s, ++k;
        }
        return k ? sum / k : 0.0;
      };
      out.push_back({t, n, mean(present), mean(absent)});
    }
  }
  return out;
}

void WriteBufferCsv(const std::vector<BufferPoint>& points, const scenes::SceneSpec& spec,
                    const std::string& path) {
  std::ostringstream os;
  os << "table,images,present,absent\n";
  for (const auto& p : points) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%s,%d,%.6f,%.6f\n", spec.tables[p.table].name.c_str(),
                  p.images, p.present, p.absent);
    os << buf;
  }
  WriteFileAtomically(path, os.str());
}

std::vector<MeanBufferPoint> MeanBufferCurve(const std::vector<std::string>& csv_paths,
                                             const std::string& table) {
  std::map<int, MeanBufferPoint> by_n;
  for (const auto& path : csv_paths) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string name, images, present, absent;
      if (!std::getline(ls, name, ',') || !std::getline(ls, images, ',') ||
          !std::getline(ls, present, ',') || !std::getline(ls, absent, ','))
        continue;
      if (name != table) continue;
      MeanBufferPoint& p = by_n[std::atoi(images.c_str())];
      p.images = std::atoi(images.c_str());
      p.present += std::atof(present.c_str());
      p.absent += std::atof(absent.c_str());
      ++p.episodes;
    }
  }
  std::vector<MeanBufferPoint> out;
  for (auto& [n, p] : by_n) {
    p.present /= p.episodes;
    p.absent /= p.episodes;
    out.push_back(p);
  }
  return out;
}

bool PlotBufferCurve(const std::vector<MeanBufferPoint>& curve, const std::string& title,
                     const std::string& png, std::string* why) {
  if (!GnuplotInstalled()) {
    *why = kNoGnuplot;
    return false;
  }
  const std::string data = png + ".dat", script = png + ".gp";
  AtomicFile file(png);
  {
    std::ostringstream d;
    for (const auto& p : curve)
      d << p.images << " " << p.present << " " << p.absent << " " << p.episodes << "\n";
    WriteFileAtomically(data, d.str());
    std::ofstream g(script);
    g << "set terminal pngcairo size 800,480 font 'sans,11'\n"
      << "set output '" << file.temp_path() << "'\n"
      << "set title \"" << title << "\" noenhanced\n"
      << "set xlabel 'pictures of the table in the buffer'\n"
      << "set ylabel 'semantic similarity to the table (SS)'\n"
      << "set key outside below\nset grid\nset yrange [0:1]\nset xrange [0:*]\n"
      << "plot '" << data << "' using 1:2 with linespoints title 'objects on the table', \\\n"
      << "     '" << data << "' using 1:3 with linespoints title 'objects on other tables'\n";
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

}  // namespace seekbench::eval
