// `seekbench slurm`: an sbatch job array whose tasks each run one shard of a suite, and a
// merge job to run after them.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "eval/cli/verbs.h"
#include "eval/episode/load.h"
#include "eval/run/suite_runner.h"

namespace seekbench::eval {
namespace fs = std::filesystem;

namespace {

// Single-quoted for bash.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SelfPath() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("seekbench") : p.string();
}

void WriteScript(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

}  // namespace

int SlurmVerb(const SlurmArgs& a) {
  if (a.array < 1)
    throw std::invalid_argument("--array " + std::to_string(a.array) + ": expected N >= 1");
  std::vector<std::string> overrides = a.overrides;
  if (!a.seeds.empty()) overrides.push_back("seeds=" + a.seeds);
  if (!a.policies.empty()) overrides.push_back("policies=" + a.policies);
  // Bad input fails here, before anything is submitted.
  const scenarios::Suite suite = LoadSuiteFile(a.suite, overrides);
  const std::string out = fs::absolute(a.out.empty() ? "out/" + suite.name : a.out).string();
  const std::string exe = SelfPath();
  const std::string models = fs::absolute(a.models).string();
  fs::create_directories(out + "/slurm");
  std::ostringstream run;
  run << Quote(exe) << " suite run " << Quote(fs::absolute(a.suite).string());
  for (const auto& o : overrides) run << " " << Quote(o);
  run << " --models " << Quote(models) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << a.array
      << "\" --workers \"${SLURM_CPUS_PER_TASK:-1}\" --out " << Quote(out)
      << "/shard_\"${SLURM_ARRAY_TASK_ID}\"";
  if (a.no_pictures) run << " --no-pictures";
  if (a.log_sensors) run << " --log-sensors";
  std::ostringstream header;
  header << "#!/bin/bash\n"
         << "# seekbench suite '" << suite.name << "' as a Slurm job array: task i runs shard i/"
         << a.array << ".\n"
         << "# A requeued or preempted task resumes from its shard's store (finished episodes "
            "are kept).\n";
  std::ostringstream array;
  array << header.str() << "#SBATCH --job-name=seekbench-" << suite.name << "\n"
        << "#SBATCH --array=0-" << a.array - 1 << "\n"
        << "#SBATCH --cpus-per-task=" << a.cpus_per_task << "\n";
  if (!a.partition.empty()) array << "#SBATCH --partition=" << a.partition << "\n";
  if (!a.time.empty()) array << "#SBATCH --time=" << a.time << "\n";
  if (a.mem_mb > 0) array << "#SBATCH --mem=" << a.mem_mb << "M\n";
  array << "#SBATCH --output=" << out << "/slurm/%A_%a.log\n"
        << "#SBATCH --open-mode=append\n"
        << "#SBATCH --requeue\n"
        << "set -euo pipefail\n"
        << "cd " << Quote(fs::current_path().string()) << "\n"
        << "exec " << run.str() << "\n";
  std::ostringstream merge;
  merge << "#!/bin/bash\n# Merges the shards of seekbench suite '" << suite.name
        << "' once the array is done.\n"
        << "#SBATCH --job-name=seekbench-" << suite.name << "-merge\n"
        << "#SBATCH --cpus-per-task=1\n";
  if (!a.partition.empty()) merge << "#SBATCH --partition=" << a.partition << "\n";
  merge << "#SBATCH --output=" << out << "/slurm/merge_%j.log\n"
        << "set -euo pipefail\n"
        << "cd " << Quote(fs::current_path().string()) << "\n"
        << "exec " << Quote(exe) << " merge";
  for (int i = 0; i < a.array; ++i) merge << " " << Quote(out + "/shard_" + std::to_string(i));
  merge << " --out " << Quote(out + "/merged") << "\n";
  const std::string array_path = out + "/slurm/array.sbatch";
  const std::string merge_path = out + "/slurm/merge.sbatch";
  WriteScript(array_path, array.str());
  WriteScript(merge_path, merge.str());
  std::cout << "jid=$(sbatch --parsable " << array_path
            << ") && sbatch --dependency=afterok:${jid%%;*} " << merge_path << "\n";
  std::cerr << "seekbench: wrote " << array_path << " (" << a.array << " tasks over the suite's "
            << suite.variants.size() << " variants) and " << merge_path
            << "; submit both with the line above; the merged results land in " << out
            << "/merged\n";
  return 0;
}

}  // namespace seekbench::eval
