#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "core/error.h"

namespace seekbench::scenarios {
namespace {

LoadOptions Known() {
  return {{"random", "tsp", "frontier", "plsa", "plsa_direct", "expected_time", "ground_truth"}};
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    LoadScenario(path, overrides, Known());
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioTest, LoadsTheDefaultSuite) {
  const Scenario s =
      LoadScenario(std::string(SEEKBENCH_SCENARIOS_DIR) + "/thesis/ch9_policies.yaml", {}, Known());
  EXPECT_EQ(s.name, "thesis_ch9_policies");
  EXPECT_EQ(s.policies.size(), 5u);
  EXPECT_EQ(s.passive_learning.wander_s, 240);
  EXPECT_EQ(s.seeds.count(), 10);
  EXPECT_EQ(s.queries.count, 5);
}

TEST(ScenarioTest, OverridesApplyOnTop) {
  const std::string p = Write("ov.yaml", "name: x\nseeds: 0..9\n");
  const Scenario s =
      LoadScenario(p, {"seeds=3..4", "queries.count=2", "policies=tsp,random"}, Known());
  EXPECT_EQ(s.seeds.first, 3);
  EXPECT_EQ(s.seeds.last, 4);
  EXPECT_EQ(s.queries.count, 2);
  ASSERT_EQ(s.policies.size(), 2u);
  EXPECT_EQ(s.policies[1], "random");
}

TEST(ScenarioTest, ErrorsNameFileLineAndKey) {
  const std::string unknown =
      Write("unknown.yaml", "name: x\nscene:\n  generator: thesis_two_rooms\n  roooms: 3\n");
  EXPECT_NE(ErrorOf(unknown).find("unknown.yaml:4: key 'scene.roooms': unknown key"),
            std::string::npos)
      << ErrorOf(unknown);
  const std::string range = Write("range.yaml", "name: x\nqueries: {count: 99}\n");
  EXPECT_NE(ErrorOf(range).find("range.yaml:2: key 'queries.count': expected a value in [1, 20]"),
            std::string::npos)
      << ErrorOf(range);
  const std::string policy = Write("policy.yaml", "name: x\npolicies: [random, psychic]\n");
  EXPECT_NE(ErrorOf(policy).find("policy.yaml:2: key 'policies'"), std::string::npos);
  EXPECT_NE(ErrorOf(policy).find("psychic"), std::string::npos);
  const std::string type = Write("type.yaml", "name: x\nsim: {timestep_s: fast}\n");
  EXPECT_NE(ErrorOf(type).find("key 'sim.timestep_s': expected a number, got 'fast'"),
            std::string::npos)
      << ErrorOf(type);
  const std::string seeds = Write("seeds.yaml", "name: x\nseeds: 9..2\n");
  EXPECT_NE(ErrorOf(seeds).find("seeds.yaml:2: key 'seeds'"), std::string::npos) << ErrorOf(seeds);
  const std::string syntax = Write("syntax.yaml", "name: [x\n");
  EXPECT_NE(ErrorOf(syntax).find("syntax.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf("/no/such/file.yaml").find("no such file"), std::string::npos);
  EXPECT_NE(ErrorOf(Write("ok.yaml", "name: x\n"), {"queries.count=0"}).find("queries.count"),
            std::string::npos);
  // A name becomes a folder and a heading of the report: markup or a path in it is refused.
  for (const char* name : {"'<script>alert(1)</script>'", "../../etc", "'a b'"}) {
    const std::string hostile = Write("hostile.yaml", std::string("name: ") + name + "\n");
    EXPECT_NE(ErrorOf(hostile).find("hostile.yaml:1: key 'name': expected letters, digits"),
              std::string::npos)
        << name << ": " << ErrorOf(hostile);
  }
}

TEST(ScenarioTest, PerceptionKeysAreStrict) {
  const Scenario s = LoadScenario(
      Write("perc.yaml",
            "name: x\nperception: {attention: false, cloud_stride: 1, recognizer: {top_k: 5}}\n"
            "agent: {approach_distance_m: 0.9, grid: {inflation_margin_m: 0.05}}\n"),
      {}, Known());
  EXPECT_FALSE(s.agent.inspect.use_attention);
  EXPECT_EQ(s.agent.inspect.cloud_stride, 1);
  EXPECT_EQ(s.agent.inspect.recognizer.top_k, 5);
  EXPECT_EQ(s.agent.approach_distance_m, 0.9);
  EXPECT_EQ(s.agent.grid.inflation_margin_m, 0.05);
  // A key the agent does not have, and one the scenario sets elsewhere, are unknown.
  EXPECT_NE(ErrorOf(Write("agent_unknown.yaml", "name: x\nagent:\n  warp_speed: 9\n"))
                .find("agent_unknown.yaml:3: key 'agent.warp_speed': unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("agent_twice.yaml", "name: x\nagent: {deliver: true}\n"))
                .find("key 'agent.deliver': unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("agent_range.yaml", "name: x\nagent: {grid: {resolution_m: 0}}\n"))
                .find("agent_range.yaml:2: key 'agent.grid.resolution_m': expected a value in"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("perc_unknown.yaml", "name: x\nperception:\n  atention: false\n"))
                .find("perc_unknown.yaml:3: key 'perception.atention': unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("perc_range.yaml", "name: x\nperception: {min_confidence: 1.5}\n"))
                .find("key 'perception.min_confidence': expected a value in [0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Write("perc_zero.yaml",
                          "name: x\nperception: {recognizer: {geometry_weight: 0, "
                          "appearance_weight: 0}}\n"))
                .find("key 'perception.recognizer': expected geometry_weight + appearance_weight"),
            std::string::npos);
}

TEST(ScenarioTest, OlderFlatPerceptionKeysAreReadWhereTheyLiveNow) {
  // As stored results from before the perception section nested its parts name them.
  const Scenario s = LoadScenario(
      Write("flat.yaml",
            "name: x\nperception: {plane_inlier_m: 0.02, cluster_tolerance_m: 0.02, "
            "min_cluster_points: 30, geometry_weight: 2, appearance_weight: 0.5, top_k: 4}\n"),
      {}, Known());
  EXPECT_EQ(s.agent.inspect.tabletop.plane_inlier_m, 0.02);
  EXPECT_EQ(s.agent.inspect.tabletop.cluster_tolerance_m, 0.02);
  EXPECT_EQ(s.agent.inspect.tabletop.min_cluster_points, 30);
  EXPECT_EQ(s.agent.inspect.recognizer.geometry_weight, 2.0);
  EXPECT_EQ(s.agent.inspect.recognizer.appearance_weight, 0.5);
  EXPECT_EQ(s.agent.inspect.recognizer.top_k, 4);
  const std::string yaml = ResolvedYaml(s);
  EXPECT_EQ(yaml.find("\n  top_k"), std::string::npos) << "written nested only";
  EXPECT_NE(ErrorOf(Write("flat_range.yaml", "name: x\nperception:\n  top_k: 99\n"))
                .find("flat_range.yaml:3: key 'perception.recognizer.top_k': expected a value in"),
            std::string::npos)
      << "the line the older key stands on";
}

TEST(ScenarioTest, PriorMapWithoutTablesTakesNoGroundTruth) {
  const std::string p = Write("prior.yaml", "name: x\npolicies: [frontier, tsp]\n");
  EXPECT_EQ(LoadScenario(p, {"prior_map=rooms"}, Known()).prior_map, PriorMapKind::kRooms);
  EXPECT_EQ(LoadScenario(p, {"prior_map=none"}, Known()).prior_map, PriorMapKind::kNone);
  EXPECT_NE(ErrorOf(p, {"prior_map=floorplan"}).find("key 'prior_map'"), std::string::npos);
  // ground_truth names a table of the prior map: with none on it, the loader says so.
  const std::string gt =
      Write("prior_gt.yaml", "name: x\nprior_map: rooms\npolicies: [frontier, ground_truth]\n");
  EXPECT_NE(ErrorOf(gt).find("prior_gt.yaml:3: key 'policies'"), std::string::npos) << ErrorOf(gt);
  EXPECT_NE(ErrorOf(gt).find("no ground_truth policy with prior_map: rooms"), std::string::npos);
  // The default policies include ground_truth: the error names the prior_map key.
  const std::string dflt = Write("prior_default.yaml", "name: x\nprior_map: none\n");
  EXPECT_NE(ErrorOf(dflt).find("prior_default.yaml:2: key 'prior_map'"), std::string::npos)
      << ErrorOf(dflt);
}

TEST(ScenarioTest, PassiveLearningSemanticsAndWordingKeysAreStrict) {
  const std::string p =
      Write("plsa.yaml",
            "name: x\npassive_learning: {wander_s: 120, buffer_images: 20, keep_learning: false}\n"
            "semantics: {fallback: random, temperature: 0.03}\n"
            "queries: {wording: synonym, task: rank, distinct_objects: true}\n");
  const Scenario s = LoadScenario(p, {}, Known());
  EXPECT_EQ(s.passive_learning.wander_s, 120);
  EXPECT_EQ(s.passive_learning.buffer_images, 20);
  EXPECT_FALSE(s.passive_learning.keep_learning);
  EXPECT_EQ(s.semantics.fallback, "random");
  EXPECT_DOUBLE_EQ(s.semantics.temperature, 0.03);
  EXPECT_EQ(s.queries.wording, Wording::kSynonym);
  EXPECT_EQ(s.queries.task, Task::kRank);
  EXPECT_TRUE(s.queries.distinct_objects);
  EXPECT_NE(ErrorOf(p, {"semantics.fallback=plsa"}).find("key 'semantics.fallback'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(p, {"semantics.temperature=0"}).find("key 'semantics.temperature'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(p, {"queries.wording=poetry"}).find("key 'queries.wording'"),
            std::string::npos);
  EXPECT_EQ(s.queries.targets, Targets::kAny);
  EXPECT_EQ(LoadScenario(p, {"queries.targets=graspable"}, Known()).queries.targets,
            Targets::kGraspable);
  EXPECT_NE(ErrorOf(p, {"queries.targets=heavy"}).find("key 'queries.targets'"), std::string::npos);
  EXPECT_NE(
      ErrorOf(p, {"passive_learning.buffer_images=0"}).find("key 'passive_learning.buffer_images'"),
      std::string::npos);
  const std::string typo = Write("plsa_typo.yaml", "name: x\npassive_learning: {wander: 5}\n");
  EXPECT_NE(ErrorOf(typo).find("plsa_typo.yaml:2"), std::string::npos) << ErrorOf(typo);
  EXPECT_NE(ErrorOf(typo).find("wander"), std::string::npos) << ErrorOf(typo);
  // The resolved file carries the new sections and loads back to the same scenario.
  const std::string back = Write("plsa_back.yaml", ResolvedYaml(s));
  EXPECT_EQ(ResolvedYaml(LoadScenario(back, {}, Known())), ResolvedYaml(s));
}

TEST(ScenarioTest, ResolvedYamlLoadsBackToTheSameScenario) {
  const std::string p =
      Write("procedural.yaml",
            "name: homes\nscene: {generator: thesis_two_rooms, rooms: 4, tables_per_room: [1, 2],"
            " misplaced_rate: 0.2}\n");
  const Scenario a = LoadScenario(p, {}, Known());
  EXPECT_EQ(a.scene.rooms, 4);
  EXPECT_EQ(a.scene.max_tables_per_room, 2);
  const std::string back = Write("resolved.yaml", ResolvedYaml(a));
  const Scenario b = LoadScenario(back, {}, Known());
  EXPECT_EQ(ResolvedYaml(a), ResolvedYaml(b));
  EXPECT_NE(ErrorOf(Write("types.yaml", "name: x\nscene: {rooms: 2, room_types: [kitchen]}\n"))
                .find("key 'scene.room_types': expected one type per room"),
            std::string::npos);
}

TEST(ScenarioTest, HashIgnoresSeedsButNotPhysics) {
  const std::string p = Write("h.yaml", "name: x\n");
  const Scenario a = LoadScenario(p, {}, Known());
  const Scenario b = LoadScenario(p, {"seeds=5..6"}, Known());
  const Scenario c = LoadScenario(p, {"sim.timestep_s=0.001"}, Known());
  EXPECT_EQ(ScenarioHash(a), ScenarioHash(b));
  EXPECT_NE(ScenarioHash(a), ScenarioHash(c));
  EXPECT_NE(ResolvedYaml(a).find("timestep_s: 0.002"), std::string::npos);
}

// Every leaf key of a resolved scenario, dotted ("scene.hazards.floor_boxes"), with its node.
void LeafKeys(const YAML::Node& map, const std::string& prefix,
              std::vector<std::pair<std::string, YAML::Node>>* out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.Scalar();
    if (kv.second.IsMap()) {
      LeafKeys(kv.second, key + ".", out);
    } else {
      out->emplace_back(key, kv.second);
    }
  }
}

TEST(ScenarioParamsTest, EveryFieldRoundTripsAndMovesTheHash) {
  // One honest policy: prior maps without tables refuse ground_truth.
  const std::string p = Write("fields.yaml", "name: x\npolicies: [tsp]\n");
  const Scenario base = LoadScenario(p, {}, Known());
  const std::string yaml = ResolvedYaml(base);
  // Read back from its own resolved YAML: the same scenario (every emitted key is a known one).
  EXPECT_EQ(ResolvedYaml(LoadScenario(Write("fields_back.yaml", yaml), {}, Known())), yaml);
  std::vector<std::pair<std::string, YAML::Node>> leaves;
  LeafKeys(YAML::Load(yaml), "", &leaves);
  EXPECT_GT(leaves.size(), 60u);
  // Values to try for each key until one loads: numbers nudged, bools flipped, the names of
  // every mode, lists of the right shape.
  const std::string prior =
      std::string(SEEKBENCH_SCENARIOS_DIR) + "/../scenes/data/home_prior.yaml";
  const std::vector<std::string> names = {
      "procedural",   "none",    "rooms",    "home",
      "continue",     "deliver", "rank",     "mixed",
      "synonym",      "random",  "frontier", "egl",
      prior,          "[1, 2]",  "[door_1]", "[kitchen, kitchen, kitchen, kitchen, kitchen]",
      "[perception]", "BiTRRT",  "7dof",     "graspable"};
  std::vector<std::string> unmoved;
  for (const auto& [key, node] : leaves) {
    if (key == "name" || key == "policies" || key == "seeds" || key == "training_seeds")
      continue;  // not hashed
    std::vector<std::string> tries;
    const std::string v = node.IsScalar() ? node.Scalar() : "";
    if (v == "true" || v == "false") {
      tries.push_back(v == "true" ? "false" : "true");
    } else if (node.IsScalar()) {
      try {
        const double x = std::stod(v);
        for (double f : {1.1, 0.9, 0.5, 2.0}) {
          const double y = x * f + (x == 0 ? 0.01 : 0);
          tries.push_back(std::to_string(y));  // "0" may be a double or an integer
          tries.push_back(std::to_string(std::llround(y == x ? x + 1 : y + (y > x))));
        }
      } catch (const std::invalid_argument&) {
      }
    }
    for (const auto& n : names) tries.push_back(n);
    bool moved = false;
    for (const auto& t : tries) {
      try {
        const Scenario changed = LoadScenario(p, {key + "=" + t}, Known());
        if (ResolvedYaml(changed) == yaml) continue;  // the same value again
        EXPECT_NE(ScenarioHash(changed), ScenarioHash(base)) << key << "=" << t;
        // And the changed value survives its own round trip.
        const std::string again = ResolvedYaml(changed);
        EXPECT_EQ(ResolvedYaml(LoadScenario(Write("fields_changed.yaml", again), {}, Known())),
                  again)
            << key;
        moved = true;
        break;
      } catch (const ConfigError&) {
      }
    }
    if (!moved) unmoved.push_back(key);
  }
  EXPECT_TRUE(unmoved.empty()) << "no value moved: " << ::testing::PrintToString(unmoved);
}

TEST(ScenarioParamsTest, EveryTunableIsStrictAndRangeChecked) {
  const std::string p = Write("clearance.yaml", "name: x\nscene:\n  robot_clearance_m: 5\n");
  EXPECT_NE(ErrorOf(p).find("clearance.yaml:3: key 'scene.robot_clearance_m': expected a value in"),
            std::string::npos)
      << ErrorOf(p);
  EXPECT_NE(ErrorOf(p, {"scene.robot_clearance_m=0.5", "queries.start=teleport"})
                .find("key 'queries.start': expected one of {random, home, continue}"),
            std::string::npos);
  EXPECT_NE(ErrorOf(p, {"scene.robot_clearance_m=0.5", "robot.camera.depth_noise=gaussian"})
                .find("key 'robot.camera.depth_noise': expected one of {kinect, none}"),
            std::string::npos);
  const std::string arm = Write("arm.yaml", "name: x\nrobot:\n  arm: 6dof\n");
  EXPECT_NE(ErrorOf(arm).find("arm.yaml:3: key 'robot.arm': expected one of {4dof, 5dof, 7dof}"),
            std::string::npos)
      << ErrorOf(arm);
  EXPECT_NE(ErrorOf(p, {"scene.robot_clearance_m=0.5", "agent.arm_plan.planner=Dijkstra"})
                .find("key 'agent.arm_plan.planner': expected one of {RRTConnect, RRT,"),
            std::string::npos)
      << ErrorOf(p, {"scene.robot_clearance_m=0.5", "agent.arm_plan.planner=Dijkstra"});
  for (const char* bad : {"privileges=[magic]", "privileges=[perception, perception]"}) {
    EXPECT_NE(ErrorOf(p, {"scene.robot_clearance_m=0.5", bad})
                  .find("key 'privileges': expected a list of distinct values from "
                        "{target_table, perception, localization, grasp}"),
              std::string::npos)
        << bad << ": " << ErrorOf(p, {"scene.robot_clearance_m=0.5", bad});
  }
}

TEST(ScenarioParamsTest, TrainingSeedsAreApartFromEvaluatedOnes) {
  // Every shipped scenario names training seeds of 100 and up, apart from the seeds it reports.
  for (const char* file :
       {"thesis/ch4_plsa.yaml", "thesis/ch8_apartment.yaml", "thesis/ch8_explore.yaml",
        "thesis/ch9_policies.yaml", "procedural/homes.yaml", "procedural/plsa_misplaced.yaml"}) {
    const std::string path = std::string(SEEKBENCH_SCENARIOS_DIR) + "/" + file;
    const Scenario s = LoadScenario(path, {}, Known());
    EXPECT_GE(s.training_seeds.first, 100) << file;
    EXPECT_TRUE(s.seeds.last < s.training_seeds.first || s.seeds.first > s.training_seeds.last)
        << file;
    // A training run over its training seeds loads; one straddling them does not.
    EXPECT_NO_THROW(LoadScenario(path, {"seeds=100..119"}, Known())) << file;
    EXPECT_NE(ErrorOf(path, {"seeds=90..105"}).find("all inside the training seeds 100..119"),
              std::string::npos)
        << file;
  }
  const std::string p = Write("train.yaml", "name: x\nseeds: 0..9\ntraining_seeds: 50..60\n");
  EXPECT_NE(ErrorOf(p).find("train.yaml:3: key 'training_seeds': expected seeds of 100 and up"),
            std::string::npos)
      << ErrorOf(p);
  // Training seeds do not change an episode: not part of the hash, but in the resolved YAML.
  const Scenario a = LoadScenario(p, {"training_seeds=200..210"}, Known());
  const Scenario b = LoadScenario(p, {"training_seeds=300..310"}, Known());
  EXPECT_EQ(ScenarioHash(a), ScenarioHash(b));
  EXPECT_NE(ResolvedYaml(a).find("training_seeds: 200..210"), std::string::npos);
}

}  // namespace
}  // namespace seekbench::scenarios
