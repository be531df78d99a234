#pragma once
/// The `seekbench` verbs. Each returns the process exit code: 0 success, 1 runtime failure,
/// 2 bad input (the message names file, line and key).

#include <string>
#include <vector>

namespace seekbench::eval {

struct RunArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string seeds, policies, out_dir, models{"models/object_models.yaml"};
  int workers{1};
  bool json{false};
  bool no_pictures{false};
};
int RunVerb(const RunArgs& a);

struct RenderArgs {
  std::string scenario;
  std::vector<std::string> overrides;
  long long seed{0};
  std::string camera{"overview"};
  std::string out, video, policy{"tsp"}, models{"models/object_models.yaml"};
  double seconds{10.0};
  double fps{10.0};
  int width{640}, height{480};
  std::string backend;  // default: the scenario's
};
int RenderVerb(const RenderArgs& a);

struct TrainArgs {
  std::string out{"models/object_models.yaml"};
  int instances{3}, views{3};
  unsigned long long seed{12345};
  int width{640}, height{480};
  std::string backend{"osmesa"};
  bool json{false};
};
int TrainObjectsVerb(const TrainArgs& a);

struct BenchSimArgs {
  std::string scenario{"scenarios/thesis/ch9_policies.yaml"};
  std::string models{"models/object_models.yaml"};
  long long seed{0};
  int steps{20000};
  int frames{60};
  bool episode{true};
  bool json{false};
  std::string json_out;
};
int BenchSimVerb(const BenchSimArgs& a);

}  // namespace seekbench::eval
