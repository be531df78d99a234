#include "perception/recognizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/rng.h"
#include "perception/calibration.h"

namespace seekbench::perception {
namespace {

// Synthetic features around one prototype per label (distinct VFH mass, extent, colour).
ObjectFeatures Sample(int label, Rng* rng) {
  ObjectFeatures f;
  f.vfh.assign(kVfhBins, 0.0f);
  for (int i = 0; i < kVfhBins; ++i) {
    const bool peak = (i / 20) % 3 == label;
    f.vfh[i] = static_cast<float>((peak ? 1.0 : 0.2) + rng->Uniform(0, 0.3));
  }
  f.extent_m = Eigen::Vector3d(0.08 + 0.1 * label, 0.08, 0.1 + 0.05 * label) *
               (1 + rng->Uniform(-0.05, 0.05));
  f.appearance.assign(AppearanceLength(FeatureParams{}), 0.0f);
  for (std::size_t i = 0; i < f.appearance.size(); ++i)
    f.appearance[i] = static_cast<float>((i % 3 == static_cast<std::size_t>(label) ? 0.5 : 0.1) +
                                         rng->Uniform(0, 0.2));
  return f;
}

std::vector<LabelledView> Views(Rng* rng) {
  const char* names[] = {"cup", "bowl", "box"};
  std::vector<LabelledView> v;
  for (int l = 0; l < 3; ++l)
    for (int i = 0; i < 8; ++i) v.push_back({names[l], Sample(l, rng)});
  return v;
}

TEST(RecognizerTest, CombinesBothCuesAndKeepsTopK) {
  Rng rng(7);
  const Recognizer rec = Recognizer::Train(Views(&rng), FeatureParams{}, {20, 10, 3}, "test");
  EXPECT_EQ(rec.labels(), (std::vector<std::string>{"bowl", "box", "cup"}));
  EXPECT_EQ(rec.views(), 24);
  const char* names[] = {"cup", "bowl", "box"};
  for (int l = 0; l < 3; ++l) {
    const Recognition r = rec.Recognize(Sample(l, &rng), RecognizerParams{});
    EXPECT_EQ(r.label, names[l]);
    EXPECT_EQ(r.geometry_label, names[l]);
    EXPECT_EQ(r.appearance_label, names[l]);
    EXPECT_GT(r.confidence, 0.5);
    ASSERT_EQ(r.top_k.size(), 3u);
    EXPECT_GE(r.top_k[0].second, r.top_k[1].second);
  }
  // Appearance alone still works; no usable cue at all is unknown.
  ObjectFeatures no_vfh = Sample(2, &rng);
  no_vfh.vfh.clear();
  EXPECT_EQ(rec.Recognize(no_vfh, RecognizerParams{}).label, "box");
  // Without a crop, the kd-tree's distances score the geometry: the nearest label scores 0.
  ObjectFeatures no_crop = Sample(1, &rng);
  no_crop.appearance.clear();
  const Recognition g = rec.Recognize(no_crop, RecognizerParams{});
  EXPECT_EQ(g.label, "bowl");
  EXPECT_TRUE(g.appearance_score.empty());
  ASSERT_EQ(g.geometry_score.size(), 3u);
  EXPECT_EQ(*std::max_element(g.geometry_score.begin(), g.geometry_score.end()), 0.0f);
  EXPECT_EQ(rec.Recognize(ObjectFeatures{}, RecognizerParams{}).label, kUnknownLabel);
  // Far from every view in size: unknown.
  ObjectFeatures huge = Sample(0, &rng);
  huge.extent_m *= 20;
  EXPECT_EQ(rec.Recognize(huge, RecognizerParams{}).label, kUnknownLabel);
  RecognizerParams bad;
  bad.top_k = 0;
  EXPECT_THROW(rec.Recognize(huge, bad), std::invalid_argument);
  EXPECT_THROW(Recognizer().Recognize(huge, RecognizerParams{}), std::logic_error);
}

TEST(RecognizerTest, ItsCalibrationScalesEachCueOfThePosterior) {
  Rng rng(7);
  Recognizer rec = Recognizer::Train(Views(&rng), FeatureParams{}, {20, 10, 3}, "test");
  const ObjectFeatures f = Sample(1, &rng);
  const Recognition raw = rec.Recognize(f, RecognizerParams{});
  ASSERT_EQ(raw.geometry_score.size(), 3u);
  ASSERT_EQ(raw.appearance_score.size(), 3u);
  // The posterior is the softmax of the cue scores the recognition reports.
  const auto labels = rec.labels();
  auto index = [&](const std::string& l) {
    return std::find(labels.begin(), labels.end(), l) - labels.begin();
  };
  const std::vector<double> p = CalibratedPosterior(raw.geometry_score, raw.appearance_score, {});
  for (const auto& [label, posterior] : raw.top_k) EXPECT_NEAR(p[index(label)], posterior, 1e-6);
  // Sharper temperatures keep the ranking and raise the confidence, as their softmax says.
  rec.set_calibration({3.0, 2.0, {}});
  const Recognition sharp = rec.Recognize(f, RecognizerParams{});
  EXPECT_EQ(sharp.label, raw.label);
  EXPECT_GT(sharp.confidence, raw.confidence);
  const std::vector<double> q =
      CalibratedPosterior(raw.geometry_score, raw.appearance_score, {3.0, 2.0, {}});
  EXPECT_NEAR(sharp.confidence, q[index(sharp.label)], 1e-6);
  EXPECT_EQ(sharp.geometry_score, raw.geometry_score);  // scores are before calibration
}

TEST(RecognizerTest, TrainingIsDeterministicAndSurvivesSaveAndLoad) {
  Rng a(9), b(9);
  const auto views = Views(&a);
  const Recognizer r1 =
      Recognizer::Train(views, FeatureParams{}, {20, 10, 3}, "p", {"flat 120", "flat 121"});
  const Recognizer r2 = Recognizer::Train(Views(&b), FeatureParams{}, {20, 10, 3}, "p");
  const auto dir = std::filesystem::temp_directory_path() / "seekbench_recognizer_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "rec.yml.gz").string();
  r1.Save(path);
  const Recognizer back = Recognizer::Load(path);
  EXPECT_EQ(back.provenance(), "p");
  EXPECT_EQ(back.training_homes(), (std::vector<std::string>{"flat 120", "flat 121"}));
  EXPECT_EQ(back.labels(), r1.labels());
  Rng q(11);
  for (int i = 0; i < 6; ++i) {
    const ObjectFeatures f = Sample(i % 3, &q);
    const Recognition x = r1.Recognize(f, {}), y = r2.Recognize(f, {}), z = back.Recognize(f, {});
    EXPECT_EQ(x.label, y.label);
    EXPECT_DOUBLE_EQ(x.confidence, y.confidence);
    EXPECT_EQ(x.label, z.label);
    EXPECT_NEAR(x.confidence, z.confidence, 1e-6);
  }
  const std::string bad = (dir / "bad.yml").string();
  std::ofstream(bad) << "%YAML:1.0\nlabels: [a]\n";
  EXPECT_THROW(Recognizer::Load(bad), std::runtime_error);
  EXPECT_THROW(Recognizer::Load((dir / "missing.yml").string()), std::runtime_error);
  EXPECT_THROW(Recognizer::Train({}, FeatureParams{}, {}, ""), std::invalid_argument);
}

TEST(ObjectFeaturesTest, VfhAndAppearanceOfASyntheticBox) {
  // A 0.1 m cube's two visible faces seen from (0, -1, 1.2), with its image pixels.
  PointCloud c;
  c.width = 100;
  RgbImage img;
  img.width = 100;
  img.height = 100;
  img.data.assign(100 * 100 * 3, 200);
  ObjectCandidate o;
  int px = 0;
  for (double x = -0.05; x <= 0.05; x += 0.004)
    for (double z = 0.75; z <= 0.85; z += 0.004) {
      c.points.emplace_back(x, -0.05, z);
      c.pixels.push_back(px);
      o.point_indices.push_back(static_cast<int>(c.points.size()) - 1);
      o.pixels.push_back(px);
      img.data[3 * px] = 220, img.data[3 * px + 1] = 30, img.data[3 * px + 2] = 30;
      px = (px + 1) % 10000;
    }
  for (double x = -0.05; x <= 0.05; x += 0.004)
    for (double y = -0.05; y <= 0.05; y += 0.004) {
      c.points.emplace_back(x, y, 0.85);
      o.point_indices.push_back(static_cast<int>(c.points.size()) - 1);
    }
  o.extent_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  o.image_roi = {0, 0, 100, 7};
  const ObjectFeatures f = ComputeFeatures(c, o, {0, -1, 1.2}, img, FeatureParams{});
  ASSERT_EQ(static_cast<int>(f.vfh.size()), kVfhBins);
  double sum = 0;
  for (float v : f.vfh) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-4);
  ASSERT_EQ(static_cast<int>(f.appearance.size()), AppearanceLength(FeatureParams{}));
  // Saturated red: the first hue bins hold the colour mass.
  double red = 0;
  for (int i = 0; i < 4; ++i) red += f.appearance[i];
  EXPECT_GT(red, 0.9);
  // No image: no appearance; too few points: no VFH.
  ObjectCandidate tiny = o;
  tiny.point_indices.resize(3);
  EXPECT_TRUE(ComputeFeatures(c, tiny, {0, -1, 1.2}, RgbImage{}, {}).appearance.empty());
  EXPECT_TRUE(ComputeFeatures(c, tiny, {0, -1, 1.2}, RgbImage{}, {}).vfh.empty());
}

}  // namespace
}  // namespace seekbench::perception
