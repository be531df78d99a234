#include "perception/verification.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace seekbench::perception {
namespace {

ClusterEvidence At(double x, std::vector<double> posterior) {
  ClusterEvidence e;
  e.centroid_W = Eigen::Vector3d(x, 0, 0.8);
  e.posterior = std::move(posterior);
  return e;
}

TEST(TableEvidenceTest, FusesTheViewsOfOneObjectByBayes) {
  TableEvidence e(3, 0.1);
  const std::vector<int> first = e.AddView({At(0.0, {0.5, 0.3, 0.2})});
  const std::vector<int> second = e.AddView({At(0.04, {0.6, 0.2, 0.2})});
  ASSERT_EQ(e.tracks().size(), 1u);
  EXPECT_EQ(first, std::vector<int>{0});
  EXPECT_EQ(second, std::vector<int>{0});
  EXPECT_EQ(e.tracks()[0].views, 2);
  const double z = 0.5 * 0.6 + 0.3 * 0.2 + 0.2 * 0.2;
  EXPECT_NEAR(e.TargetProbability(0, 0), 0.30 / z, 1e-12);
  EXPECT_NEAR(e.TargetProbability(0, 1), 0.06 / z, 1e-12);
  // Two objects: P(on table) = 1 - (1 - p1)(1 - p2).
  e.AddView({At(0.5, {0.1, 0.1, 0.8})});
  ASSERT_EQ(e.tracks().size(), 2u);
  EXPECT_NEAR(e.OnTableProbability(2),
              1.0 - (1.0 - e.TargetProbability(0, 2)) * (1.0 - e.TargetProbability(1, 2)), 1e-12);
  EXPECT_EQ(e.BestTrack(2), 1);
  EXPECT_EQ(e.BestTrack(0), 0);
}

TEST(TableEvidenceTest, AssociatesNearestFirstAndOneToOne) {
  TableEvidence e(2, 0.1);
  e.AddView({At(0.0, {0.9, 0.1}), At(0.12, {0.1, 0.9})});
  // 0.07 is within reach of both tracks, nearer the second; 0.03 nearer the first.
  const std::vector<int> track_of = e.AddView({At(0.07, {0.1, 0.9}), At(0.03, {0.9, 0.1})});
  EXPECT_EQ(track_of, (std::vector<int>{1, 0}));
  // Two clusters never share a track: the farther one, out of the other track's reach, starts
  // its own.
  const std::vector<int> again = e.AddView({At(0.16, {0.5, 0.5}), At(0.165, {0.5, 0.5})});
  EXPECT_EQ(again, (std::vector<int>{1, 2}));
  EXPECT_EQ(e.tracks().size(), 3u);
}

TEST(TableEvidenceTest, LabelsThatArgueForTwoObjectsKeepTheirTracksApart) {
  TableEvidence e(4, 0.1);
  e.AddView({At(0.0, {0.97, 0.01, 0.01, 0.01})});
  // 5 cm away, but sure it is another label: 4 x (0.97 x 0.02 + 3 x 0.01 x 0.327) < 1.
  const std::vector<int> other = e.AddView({At(0.05, {0.02, 0.76, 0.11, 0.11})});
  EXPECT_EQ(other, std::vector<int>{1});
  // Unsure, or agreeing, it is the same object: 4 x (0.97 x 0.4 + ...) >= 1.
  const std::vector<int> same = e.AddView({At(0.01, {0.4, 0.2, 0.2, 0.2})});
  EXPECT_EQ(same, std::vector<int>{0});
  EXPECT_EQ(e.tracks()[0].views, 2);
}

TEST(TableEvidenceTest, OnlyACloseViewFinds) {
  const VerificationThresholds t{0.9, 0.05, 0.1, 1.0};
  TableEvidence e(2, 0.1);
  e.AddView({At(0.0, {0.95, 0.05})}, /*close=*/false);  // a glimpse in passing
  EXPECT_NEAR(e.OnTableProbability(0), 0.95, 1e-12);
  EXPECT_EQ(e.BestTrack(0), -1);
  EXPECT_EQ(e.Decide(0, t), Verdict::kUndecided);
  e.AddView({At(0.02, {0.9, 0.1})});
  EXPECT_EQ(e.BestTrack(0), 0);
  EXPECT_EQ(e.tracks()[0].close_views, 1);
  EXPECT_EQ(e.Decide(0, t), Verdict::kFound);
}

TEST(TableEvidenceTest, DecidesFoundAbsentOrUndecided) {
  const VerificationThresholds t{0.9, 0.05, 0.1, 1.0};
  TableEvidence e(3, 0.1);
  EXPECT_EQ(e.Decide(0, t), Verdict::kUndecided);  // nothing seen yet
  e.AddView({At(0.0, {0.8, 0.15, 0.05}), At(0.4, {0.02, 0.96, 0.02})});
  EXPECT_EQ(e.Decide(0, t), Verdict::kUndecided);  // 0.8: likely, not sure
  EXPECT_EQ(e.Decide(1, t), Verdict::kFound);
  e.AddView({At(0.01, {0.8, 0.15, 0.05})});
  EXPECT_EQ(e.Decide(0, t), Verdict::kFound);  // two views agree: 0.64 / 0.665
  EXPECT_EQ(e.Decide(2, t), Verdict::kAbsent);
  // An object the recognizer could not score might be the target: not absent.
  e.AddView({At(0.8, {})});
  EXPECT_EQ(e.tracks().size(), 3u);
  EXPECT_EQ(e.TargetProbability(2, 2), 0.0);
  EXPECT_EQ(e.Decide(2, t), Verdict::kUndecided);
  EXPECT_THROW(e.AddView({At(0.0, {0.5, 0.5})}), std::invalid_argument);
}

// Visits of tables with two objects each, target label 0 or 1 or 2; each view's posterior puts
// `right` on the true label, the rest spread evenly; sometimes (1 in 20) a look-alike view puts
// it on the next label instead.
std::vector<VisitSample> Visits(int n, Rng* rng) {
  std::vector<VisitSample> out;
  for (int i = 0; i < n; ++i) {
    VisitSample s;
    s.home = i;
    const int a = static_cast<int>(rng->UniformInt(0, 3)), b = (a + 1 + i % 3) % 4;
    s.targets = {0, 1, 2, 3};
    for (int v = 0; v < 3; ++v) {
      std::vector<ClusterEvidence> view;
      std::vector<int> truth;
      for (const auto& [label, x] : {std::pair{a, 0.0}, std::pair{b, 0.5}}) {
        const bool lookalike = rng->Uniform(0, 1) < 0.05;
        const double right = rng->Uniform(0.5, 0.9);
        std::vector<double> p(4, (1.0 - right) / 3);
        p[lookalike ? (label + 1) % 4 : label] = right;
        view.push_back(At(x + rng->Uniform(-0.02, 0.02), p));
        truth.push_back(label);
      }
      s.views.push_back(view);
      s.truth.push_back(truth);
    }
    out.push_back(s);
  }
  return out;
}

TEST(VerificationFitTest, ReachesTheStatedPrecisionOnItsVisits) {
  Rng rng(7);
  const std::vector<VisitSample> visits = Visits(300, &rng);
  const VerificationFit fit = FitVerification(visits, 0.98, 0.02, 0.1);
  EXPECT_EQ(fit.decisions, 300 * 4);
  EXPECT_EQ(fit.present, 300 * 2);
  EXPECT_GE(fit.precision(), 0.98);
  EXPECT_LE(fit.absent_wrong, 0.02 * fit.present);
  EXPECT_EQ(fit.found + fit.absent + fit.undecided, fit.decisions);
  EXPECT_GT(fit.recall(), 0.5);
  EXPECT_LT(fit.thresholds.reject, fit.thresholds.accept);
  // Homes of one table each (every visit its own home): what no visit found is decided by
  // elimination, at the stated precision too.
  EXPECT_GT(fit.elimination_pairs, 0);
  EXPECT_GE(fit.eliminated_right, 0.98 * fit.eliminated);
  EXPECT_LE(fit.thresholds.eliminate, 1.0);
  // A laxer precision accepts sooner, and finds more.
  const VerificationFit lax = FitVerification(visits, 0.8, 0.02, 0.1);
  EXPECT_LE(lax.thresholds.accept, fit.thresholds.accept);
  EXPECT_GE(lax.recall(), fit.recall());
  // The figures are those EvaluateVerification gives the fitted thresholds.
  const VerificationFit again = EvaluateVerification(visits, fit.thresholds);
  EXPECT_EQ(again.found_right, fit.found_right);
  EXPECT_EQ(again.absent, fit.absent);
  EXPECT_THROW(FitVerification(visits, 1.0, 0.02, 0.1), std::invalid_argument);
  EXPECT_THROW(FitVerification(visits, 0.9, 1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(FitVerification({}, 0.9, 0.02, 0.1), std::invalid_argument);
  // A looser miss rate rejects tables sooner.
  EXPECT_GE(FitVerification(visits, 0.98, 0.2, 0.1).thresholds.reject, fit.thresholds.reject);
}

}  // namespace
}  // namespace seekbench::perception
