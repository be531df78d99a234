#include "eval/store/row_io.h"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>

namespace seekbench::eval {

std::string RowsToYaml(const std::vector<ResultRow>& rows, const std::string& episode_failure,
                       const EpisodeTiming& timing) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap << YAML::Key << "episode_failure" << YAML::Value << episode_failure;
  e << YAML::Key << "episode_s" << YAML::Value << timing.episode_s;
  e << YAML::Key << "outputs_s" << YAML::Value << timing.outputs_s;
  e << YAML::Key << "rows" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : rows) {
    e << YAML::BeginMap;
    e << YAML::Key << "query_index" << YAML::Value << r.query_index;
    e << YAML::Key << "query" << YAML::Value << r.query;
    e << YAML::Key << "request" << YAML::Value << r.request;
    e << YAML::Key << "target_table" << YAML::Value << r.target_table;
    e << YAML::Key << "semantic_scores" << YAML::Value << r.semantic_scores;
    e << YAML::Key << "fallback" << YAML::Value << r.fallback;
    e << YAML::Key << "privileges" << YAML::Value << r.privileges;
    e << YAML::Key << "status" << YAML::Value << RowStatusName(r.status);
    e << YAML::Key << "failure_reason" << YAML::Value << r.failure_reason;
    e << YAML::Key << "first_correct" << YAML::Value << r.first_correct;
    e << YAML::Key << "time_to_container_s" << YAML::Value;
    if (r.time_to_container_s)
      e << *r.time_to_container_s;
    else
      e << YAML::Null;
    e << YAML::Key << "path_length_m" << YAML::Value << r.path_length_m;
    e << YAML::Key << "containers_visited" << YAML::Value << r.containers_visited;
    auto optional = [&](const char* key, const std::optional<double>& v) {
      e << YAML::Key << key << YAML::Value;
      if (v)
        e << *v;
      else
        e << YAML::Null;
    };
    optional("spl", r.spl);
    e << YAML::Key << "collisions" << YAML::Value << r.collisions;
    optional("localization_error_m", r.localization_error_m);
    optional("localization_error_max_m", r.localization_error_max_m);
    e << YAML::Key << "replans" << YAML::Value << r.replans;
    e << YAML::Key << "sim_time_s" << YAML::Value << r.sim_time_s;
    e << YAML::Key << "wall_time_s" << YAML::Value << r.wall_time_s;
    e << YAML::Key << "trajectory_hash" << YAML::Value << r.trajectory_hash;
    e << YAML::Key << "reported_object" << YAML::Value << r.reported_object;
    optional("reported_distance_m", r.reported_distance_m);
    optional("target_offset_m", r.target_offset_m);
    e << YAML::Key << "uncarried_objects" << YAML::Value << r.uncarried_objects;
    e << YAML::Key << "uncarried_s" << YAML::Value << r.uncarried_s;
    optional("found_s", r.found_s);
    optional("picked_s", r.picked_s);
    optional("carried_s", r.carried_s);
    optional("delivered_s", r.delivered_s);
    e << YAML::Key << "grasp_attempts" << YAML::Value << r.grasp_attempts;
    e << YAML::Key << "drops" << YAML::Value << r.drops;
    e << YAML::Key << "arm_collisions" << YAML::Value << r.arm_collisions;
    e << YAML::Key << "views_taken" << YAML::Value << r.views_taken;
    e << YAML::Key << "verification_s" << YAML::Value << r.verification_s;
    e << YAML::Key << "decision" << YAML::Value << r.decision;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return e.c_str();
}

std::vector<ResultRow> RowsFromYaml(const std::string& yaml, std::string* episode_failure,
                                    EpisodeTiming* timing) {
  std::vector<ResultRow> rows;
  try {
    const YAML::Node root = YAML::Load(yaml);
    *episode_failure = root["episode_failure"].as<std::string>("");
    if (timing) {
      timing->episode_s = root["episode_s"].as<double>(0.0);
      timing->outputs_s = root["outputs_s"].as<double>(0.0);
    }
    for (const auto& n : root["rows"]) {
      ResultRow r;
      r.query_index = n["query_index"].as<int>();
      r.query = n["query"].as<std::string>();
      r.request = n["request"].as<std::string>("");
      r.target_table = n["target_table"].as<int>(-1);
      r.semantic_scores = n["semantic_scores"].as<std::string>("");
      r.fallback = n["fallback"].as<std::string>("");
      r.privileges = n["privileges"].as<std::string>("");
      r.status = ParseRowStatus(n["status"].as<std::string>());
      r.failure_reason = n["failure_reason"].as<std::string>("");
      r.first_correct = n["first_correct"].as<bool>();
      if (n["time_to_container_s"] && !n["time_to_container_s"].IsNull()) {
        r.time_to_container_s = n["time_to_container_s"].as<double>();
      }
      r.path_length_m = n["path_length_m"].as<double>();
      r.containers_visited = n["containers_visited"].as<int>();
      auto optional = [&](const char* key) -> std::optional<double> {
        if (n[key] && !n[key].IsNull()) return n[key].as<double>();
        return std::nullopt;
      };
      r.spl = optional("spl");
      r.collisions = n["collisions"].as<int>(0);
      r.localization_error_m = optional("localization_error_m");
      r.localization_error_max_m = optional("localization_error_max_m");
      r.replans = n["replans"].as<int>(0);
      r.sim_time_s = n["sim_time_s"].as<double>();
      r.wall_time_s = n["wall_time_s"].as<double>();
      r.trajectory_hash = n["trajectory_hash"].as<std::string>();
      r.reported_object = n["reported_object"].as<std::string>("");
      r.reported_distance_m = optional("reported_distance_m");
      r.target_offset_m = optional("target_offset_m");
      r.uncarried_objects = n["uncarried_objects"].as<int>(0);
      r.uncarried_s = n["uncarried_s"].as<double>(0.0);
      r.found_s = optional("found_s");
      r.picked_s = optional("picked_s");
      r.carried_s = optional("carried_s");
      r.delivered_s = optional("delivered_s");
      r.grasp_attempts = n["grasp_attempts"].as<int>(0);
      r.drops = n["drops"].as<int>(0);
      r.arm_collisions = n["arm_collisions"].as<int>(0);
      r.views_taken = n["views_taken"].as<int>(0);
      r.verification_s = n["verification_s"].as<double>(0.0);
      r.decision = n["decision"].as<std::string>("");
      rows.push_back(r);
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("malformed episode result: ") + e.what());
  }
  return rows;
}

}  // namespace seekbench::eval
